#pragma once
// Static optimization (paper eq. 1, 6, 7; OpenSim's StaticOptimization): per frame,
//   minimize   sum_m a_m^p + sum_k c_k^p
//   subject to sum_m r_mj F_m(a_m) + sum_k G_jk c_k = tau_j   for each driven coordinate j
//              a_min <= a_m <= a_max,  c_min <= c_k <= c_max
// with F_m(a) = a * activeMax_m (OpenSim's rigid-tendon convention) or, with the paper's
// force bounds, F_m(a) = passive_m + a * activeMax_m. Derivation in docs/static_optimization.md.
#include <algorithm>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/dynamics/inverse_dynamics.h"
#include "core/dynamics/motion.h"
#include "core/muscle/muscle_paths.h"
#include "core/so/actuators.h"
#include "core/so/qp_solver.h"

namespace gaitapp {

/// How muscle force depends on activation in SO (docs/static_optimization.md).
enum class SoTendon {
  Rigid,      // OpenSim's StaticOptimization: F = a activeMax (+ passive with includePassive)
  Compliant,  // each compliant-tendon muscle in fiber-tendon equilibrium, F(a) nonlinear,
              // passive fiber force included; muscles the file makes rigid: passive + a activeMax
};

struct SoOptions {
  double activationExponent = 2;  // p: 2 is the QP; other p by iteratively reweighted QPs
  bool includePassive = false;    // true: F = passive + a*activeMax (paper's F_min..F_max)
  std::vector<int> drivenCoordinates;  // rows; empty = every unlocked independent coordinate
  int maxReweightIterations = 50;      // p != 2 only
  std::vector<double> muscleForceScale;  // nmuscle force scale (weakness: F0 x k); empty = 1
  SoTendon tendon = SoTendon::Rigid;
  int maxTendonIterations = 50;       // compliant: sequential linearizations of F(a) per frame
  double tendonTolerance = 1e-10;     // compliant: stop when max |da| and the true torque
                                      // residual / (1 + |tau|_inf) are below this
};

/// One frame's solution.
struct SoFrame {
  double time = 0;                 // s
  Eigen::VectorXd activation;      // nmuscle, -
  Eigen::VectorXd muscleForce;     // nmuscle, force along the tendon, N
  Eigen::VectorXd control;         // nact, -
  Eigen::VectorXd actuatorForce;   // nact, control * optimal force, N or N m
  Eigen::VectorXd tau;             // ncoord, inverse-dynamics generalized forces, N m or N
  Eigen::VectorXd fiberLength;     // nmuscle, m: equilibrium (compliant) or rigid-tendon fiber length
  Eigen::VectorXd equilibriumResidual;  // nmuscle, N: fiber force along tendon - tendon force (compliant only, else 0)
  int tendonIterations = 0;        // compliant: linearizations (QP solves) this frame
  bool tendonConverged = true;     // compliant: the linearizations met tendonTolerance
  QpStatus status;
};

/// A frame the muscles and actuators cannot meet: the worst coordinate and its shortfall.
struct SoIssue {
  double time = 0;
  std::string coordinate;
  double shortfall = 0;  // N m or N: tau - what the actuators can supply
  std::string note;      // set instead of coordinate/shortfall for other failures
  std::string describe() const;
};

/// Per-evaluation solver: owns every buffer; solveFrame allocates nothing for p = 2.
class StaticOptimizer {
 public:
  StaticOptimizer(const Model& model, std::vector<BoundActuator> actuators, SoOptions options);

  /// Solves the frame at data.state (set with setCoordinatesAndSpeeds) for udot and loads.
  const SoFrame& solveFrame(double time, const Eigen::VectorXd& udot, const std::vector<BodyLoad>& loads);

  /// Forgets the previous frame's solution (each frame is otherwise warm-started from the
  /// last); call at the start of an independent evaluation so that results do not depend on
  /// what the workspace solved before.
  void resetWarmStart();

  ModelData& data() { return data_; }
  const PathData& paths() const { return paths_; }
  const std::vector<BoundActuator>& actuators() const { return actuators_; }
  const std::vector<int>& rows() const { return rows_; }
  /// Muscles solved in fiber-tendon equilibrium (SoTendon::Compliant and a compliant tendon).
  int compliantMuscleCount() const { return static_cast<int>(std::count(compliant_.begin(), compliant_.end(), 1)); }
  /// Sum over muscles and actuators of the generalized force on each coordinate at the
  /// last solution (ncoord) — equals tau on the driven rows when feasible.
  Eigen::VectorXd suppliedGeneralizedForce() const;

 private:
  const Model& model_;
  std::vector<BoundActuator> actuators_;
  SoOptions options_;
  std::vector<int> rows_;
  ModelData data_;
  PathData paths_;
  IdData id_;
  ActuatorData actData_;
  BoxEqualityQp qp_;
  Eigen::MatrixXd G_;           // ncoord x nact actuator generalized forces per unit control
  Eigen::MatrixXd A_;           // nrow x (nmuscle + nact)
  Eigen::VectorXd b_, w_, c_, lb_, ub_, x_, x0_, fopt_, passive_;
  std::vector<char> compliant_;       // nmuscle: in fiber-tendon equilibrium this run
  Eigen::VectorXd force_, guess_;     // nmuscle: F at x_, N; last equilibrium fiber length, m
  Eigen::VectorXd slope_, prevSlope_, prevX_, curvature_;  // nmuscle: dF/da now and at the last
                                      // linearization, its activation, secant d2F/da2 (compliant)
  Eigen::VectorXd hessW_, hessC_;     // n: the QP's w and c (compliant, p = 2: Newton-SQP curvature)
  void solveQp(double time);          // fills A_, b_ from fopt_, passive_ and solves (p != 2: reweighted)
  void evaluateCompliant();
  void updateCurvature(const Eigen::VectorXd& prevX);  // hessW_, hessC_ after a linearization           // F(x_), dF/da at x_ for compliant muscles -> fopt_, passive_, force_
  SoFrame frame_;
};

struct SoResult {
  std::vector<std::string> muscleNames, actuatorNames;
  Eigen::VectorXd time;         // nframe
  Eigen::MatrixXd activation;   // nframe x (nmuscle + nact): activations, then controls
  Eigen::MatrixXd force;        // nframe x (nmuscle + nact): N (muscles), N or N m (actuators)
  Eigen::MatrixXd tau;          // nframe x ncoord
  Eigen::MatrixXd fiberLength;  // nframe x nmuscle, m
  std::vector<SoIssue> issues;  // infeasible frames (and, compliant, frames whose linearizations did not converge)
  double maxEqualityResidual = 0;  // over feasible frames, N m or N
  double maxEquilibriumResidual = 0;  // compliant: max |fiber force along tendon - tendon force| / F0
  int compliantMuscles = 0;           // muscles in fiber-tendon equilibrium
  int tendonIterations = 0;           // compliant: QP solves over all frames
};

/// Runs static optimization over a motion (loads may be null).
SoResult runStaticOptimization(const Model& model, const Motion& motion, const BoundExternalLoads* loads,
                               const std::vector<BoundActuator>& actuators, const SoOptions& options);

}  // namespace gaitapp
