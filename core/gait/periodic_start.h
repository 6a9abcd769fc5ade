#pragma once
// The periodic start of the whole-body motion (issue 17, criterion 1; docs/whole_body_ik.md,
// "Periodic start"): the IK's initial state z = (q, u, c) -- coordinates, speeds and the sagittal
// momentum constant -- that one gait cycle maps onto itself after the stride's advance, found by
// chord-Newton steps on the cycle map with a finite-difference Jacobian, and the first-order
// change of that state with the plan's parameters p (so that an evaluation at p starts from
// z*(p0) + dz*/dp (p - p0)). A free function of a cycle map: the gait pipeline gives it the
// IK's (core/gait/gait_pipeline.cpp); the tests give it synthetic ones.
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace gaitapp {

/// The two ends of one cycle from a seed z (2n + 1: q, u, c): the state the IK starts from (the
/// seed projected onto the tasks, 2n) and the state it ends in less the stride's advance (2n).
struct CycleEnds {
  Eigen::VectorXd start, end;
};
/// One cycle at p from the seed z. May throw NumericalError (the body cannot follow the plan).
using CycleFunction = std::function<CycleEnds(const Eigen::VectorXd& p, const Eigen::VectorXd& z)>;

struct PeriodicStartOptions {
  int iterations = 3;          // chord-Newton steps at most (one cycle each)
  double tolerance = 0.05;     // stop when the closure (scaled, below) is under this
  double stateStep = 1e-4;     // finite-difference step on z (rad, m, rad/s, m/s, kg m^2/s)
  double parameterStep = 1e-3; // finite-difference step on each p (0: no dz*/dp)
};

struct PeriodicStart {
  Eigen::VectorXd z;           // 2n + 1: the periodic seed (the best one met)
  Eigen::MatrixXd dzdp;        // (2n + 1) x np: its change with p (empty without parameterStep)
  double closure0 = 0;         // closure of the cycle from the initial z (scaled)
  double closure = 0;          // closure of the cycle from z (scaled)
  int iterations = 0;          // Newton steps taken
  int cycles = 0;              // cycles integrated
};

/// Closure of a cycle: max_i |scale_i (end_i - start_i)| over the coordinates (the first n =
/// scale.size() entries: the q part; scale e.g. 180/pi per rad, 1000 per m).
double cycleClosure(const CycleEnds& ends, const Eigen::VectorXd& scale);

/// Newton on R(z) = end(z) - z[0..2n) with the Jacobian [I - d end/d s, -d end/d c] by forward
/// differences at z0 (columns listed in `inert` are known zero: seeds the projection ignores),
/// each step the minimum-norm least-squares solution (complete orthogonal decomposition; 2n
/// equations, 2n + 1 unknowns). Deterministic: a fixed sequence of cycles. Throws what the
/// cycle map throws at z0; a later failing step ends the iteration at the best z met.
PeriodicStart solvePeriodicStart(const CycleFunction& cycle, const Eigen::VectorXd& p0, const Eigen::VectorXd& z0,
                                 const Eigen::VectorXd& scale, const std::vector<int>& inert,
                                 const PeriodicStartOptions& options = {});

}  // namespace gaitapp
