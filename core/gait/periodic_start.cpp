#include "core/gait/periodic_start.h"

#include <algorithm>
#include <cmath>

#include <Eigen/QR>

#include "core/common/error.h"

namespace gaitapp {

double cycleClosure(const CycleEnds& ends, const Eigen::VectorXd& scale) {
  const Eigen::Index n = scale.size();
  return (ends.end.head(n) - ends.start.head(n)).cwiseProduct(scale).cwiseAbs().maxCoeff();
}

PeriodicStart solvePeriodicStart(const CycleFunction& cycle, const Eigen::VectorXd& p0, const Eigen::VectorXd& z0,
                                 const Eigen::VectorXd& scale, const std::vector<int>& inert,
                                 const PeriodicStartOptions& o) {
  const Eigen::Index N = z0.size(), n2 = N - 1;
  PeriodicStart out;
  const CycleEnds base = cycle(p0, z0);
  ++out.cycles;
  // A = [I - dF/ds, -dF/dc]: forward differences of the end state.
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n2, N);
  A.leftCols(n2).setIdentity();
  for (Eigen::Index j = 0; j < N; ++j) {
    if (std::find(inert.begin(), inert.end(), static_cast<int>(j)) != inert.end()) continue;
    Eigen::VectorXd z = z0;
    z[j] += o.stateStep;
    A.col(j) -= (cycle(p0, z).end - base.end) / o.stateStep;
    ++out.cycles;
  }
  const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(A);
  out.z = z0;
  out.closure0 = out.closure = cycleClosure(base, scale);
  CycleEnds at = base, best = base;
  Eigen::VectorXd z = z0;
  for (int it = 0; it < o.iterations && out.closure > o.tolerance; ++it) {
    z += cod.solve(at.end - z.head(n2));
    try {
      at = cycle(p0, z);
    } catch (const NumericalError&) {
      ++out.cycles;
      break;  // keep the best z met
    }
    ++out.cycles;
    ++out.iterations;
    const double closure = cycleClosure(at, scale);
    if (closure < out.closure) out.z = z, out.closure = closure, best = at;
  }
  // dz*/dp: R(z*(p), p) = 0, so A dz = dF/dp (the same chord Jacobian).
  if (o.parameterStep > 0) {
    out.dzdp = Eigen::MatrixXd::Zero(N, p0.size());
    for (Eigen::Index j = 0; j < p0.size(); ++j) {
      for (double h : {o.parameterStep, -o.parameterStep}) {
        Eigen::VectorXd p = p0;
        p[j] += h;
        try {
          const CycleEnds e = cycle(p, out.z);
          ++out.cycles;
          out.dzdp.col(j) = cod.solve((e.end - best.end) / h);
          break;
        } catch (const InputError&) {
          ++out.cycles;
        } catch (const NumericalError&) {
          ++out.cycles;  // no plan or no motion on this side: try the other
        }
      }
    }
  }
  return out;
}

}  // namespace gaitapp
