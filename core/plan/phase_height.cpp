#include "core/plan/phase_height.h"

#include <algorithm>
#include <cmath>

#include "core/common/error.h"

namespace gaitapp {

HeightSample PhaseHeight::at(double tau, double halfCycle) const {
  const double w = 2 * M_PI / halfCycle;
  HeightSample h;
  h.z = mean;
  for (size_t k = 0; k < cosines.size(); ++k) {
    const double wk = w * static_cast<double>(k + 1), c = std::cos(wk * tau), s = std::sin(wk * tau);
    h.z += cosines[k] * c + sines[k] * s;
    h.zd += wk * (sines[k] * c - cosines[k] * s);
    h.zdd -= wk * wk * (cosines[k] * c + sines[k] * s);
  }
  return h;
}

void PhaseHeight::relaxTowards(const PhaseHeight& other, double w) {
  const size_t n = std::max(cosines.size(), other.cosines.size());
  cosines.resize(n, 0.0);
  sines.resize(n, 0.0);
  mean += w * (other.mean - mean);
  for (size_t k = 0; k < n; ++k) {
    cosines[k] += w * ((k < other.cosines.size() ? other.cosines[k] : 0.0) - cosines[k]);
    sines[k] += w * ((k < other.sines.size() ? other.sines[k] : 0.0) - sines[k]);
  }
}

PhaseHeight PhaseHeight::fit(const std::vector<double>& z, int harmonics) {
  const int n = static_cast<int>(z.size());
  GAITAPP_DEMAND(harmonics >= 0 && n >= 2 * harmonics + 1, "PhaseHeight::fit needs N >= 2K + 1 samples");
  PhaseHeight h;
  for (double v : z) h.mean += v;
  h.mean /= n;
  // Uniform samples: the normal equations are diagonal (orthogonality of the DFT basis).
  for (int k = 1; k <= harmonics; ++k) {
    double a = 0, b = 0;
    for (int i = 0; i < n; ++i) {
      const double ph = 2 * M_PI * k * i / n;
      a += z[i] * std::cos(ph);
      b += z[i] * std::sin(ph);
    }
    // 2K + 1 = N exactly with N even puts harmonic N/2 on the Nyquist line (weight 1/N).
    const double scale = (2 * k == n) ? 1.0 / n : 2.0 / n;
    h.cosines.push_back(a * scale);
    h.sines.push_back(b * scale);
  }
  return h;
}

}  // namespace gaitapp
