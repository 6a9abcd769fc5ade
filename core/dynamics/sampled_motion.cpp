#include "core/dynamics/sampled_motion.h"

#include "core/common/error.h"
#include "core/signal/gcv_spline.h"

namespace gaitapp {

void differentiateAsWritten(Motion& m) {
  const int nf = m.nframe(), nc = static_cast<int>(m.q.cols());
  if (nf < 6) throw InputError("a sampled motion needs at least 6 frames to be differentiated, got " + std::to_string(nf));
  m.u.resize(nf, nc);
  m.udot.resize(nf, nc);
  for (int c = 0; c < nc; ++c) {
    const GcvSpline s = GcvSpline::fit(m.time, m.q.col(c), 0.0);
    for (int k = 0; k < nf; ++k) {
      m.u(k, c) = s.eval(m.time[k], 1);
      m.udot(k, c) = s.eval(m.time[k], 2);
    }
  }
}

}  // namespace gaitapp
