#pragma once
// Whole-body motion from centroidal and foot targets (Komura et al. A3, eq. 17-22).
// At each time a QP on the accelerations udot: equality tasks for the COG acceleration, the
// rate of the centroidal angular momentum, the 6-D accelerations of both feet (the calcn, or
// in push-off the toes, which stay flat on the ground) and both mtp coordinates, with
// task-space PD feedback so that the integration does not drift; the objective keeps the
// upright posture (pelvis rotations and lumbar angles) with springs and dampers (eq. 21) and
// weakly regularises every other coordinate. Solved through the KKT system (Schur complement).
// q(t), u(t) come from integrating (q, u) with SUNDIALS CVODE. Details in docs/whole_body_ik.md.
//
// Frames: OpenSim ground (x forward, y up, z to the right). Angular momentum is about the COG.
// The EIPM's world frame (x forward, y left, z up) maps to it by (x, y, z) -> (x, z, -y)
// (a proper rotation, so positions, velocities and angular momenta map alike).
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "core/dynamics/motion.h"
#include "core/kinematics/centroidal.h"
#include "core/kinematics/foot_trajectory.h"
#include "core/model/model.h"
#include "core/model/model_data.h"

namespace gaitapp {

/// The stance knee in single support (docs/whole_body_ik.md, "The stance knee in single
/// support"). Near extension the leg's length hardly changes with the knee angle (0.8 mm from
/// 8 deg to straight on the bundled model), so a prescribed COG height leaves the knee
/// anywhere within +-10 deg; where `blend` > 0 the cog.y row becomes
///   (1 - blend) cog.y + blend * kKneeLever * sum_s weight_s knee_s
/// with the knee part on its target (PD feedback as the other rows): the knee is controlled
/// and the height follows from the leg. Knee angles in the model's coordinate sign.
struct KneeHeightTask {
  double blend = 0;                      // 0: cog.y only, 1: the knees only
  std::array<double, 2> weight{{0, 0}};  // right, left
  std::array<double, 2> angle{{0, 0}}, rate{{0, 0}}, acc{{0, 0}};  // rad, rad/s, rad/s^2
};
constexpr double kKneeLever = 0.1;  // m per rad: the knee row's scale against cog.y

/// The whole trunk's orientation in ground (docs/whole_body_ik.md, "Whole-trunk posture"):
/// pitch = pelvis_tilt + lumbar_extension (+: leaning back), roll = pelvis_list +
/// lumbar_bending (+: tilted to the right), to first order the thorax's angles from the
/// vertical. Targets and their rates at one time; used when
/// WholeBodyIkSettings::trunkGroundTask.
struct TrunkTask {
  double pitch = 0, pitchRate = 0;  // rad, rad/s
  double roll = 0, rollRate = 0;    // rad, rad/s
};

/// The whole-trunk posture a plan asks for (PlanTargets): a constant pitch, and a roll toward
/// the stance leg, rollAmplitude cos(2 pi (t - t_r) / T) with t_r the middle of the right
/// stance and T the gait cycle (+: leaning over the stance leg).
struct TrunkPosture {
  double pitch = 0;          // rad
  double rollAmplitude = 0;  // rad
};

/// Task targets at one time, ground frame.
struct TaskTargets {
  Eigen::Vector3d cog = Eigen::Vector3d::Zero();         // COG position, m
  Eigen::Vector3d cogVel = Eigen::Vector3d::Zero();      // m/s
  Eigen::Vector3d cogAcc = Eigen::Vector3d::Zero();      // m/s^2
  Eigen::Vector3d angMom = Eigen::Vector3d::Zero();      // angular momentum about the COG, kg m^2/s
  Eigen::Vector3d angMomRate = Eigen::Vector3d::Zero();  // its rate, N m
  std::array<FootState, 2> feet;                         // 0 = right, 1 = left: heel-point pose, twist, acc,
                                                         // mtp, and the toes frame in push-off
  KneeHeightTask knees;                                  // the stance knee in single support
  TrunkTask trunk;                                       // whole-trunk posture in ground
};

/// Source of the targets (the EIPM planner plus the foot trajectories, or a synthetic plan).
/// eval must not allocate; it is called at every right-hand-side evaluation.
struct WholeBodyTargets {
  virtual ~WholeBodyTargets() = default;
  virtual void eval(double t, TaskTargets& out) const = 0;
};

/// Weights, gains and integrator settings.
struct WholeBodyIkSettings {
  // Task-space feedback: xdd_des = xdd_ref + kd (v_ref - v) + kp (x_ref - x).
  double kp = 400.0;   // position gain, 1/s^2
  double kd = 40.0;    // velocity gain, 1/s (critically damped for kp = 400)
  double kh = 40.0;    // angular momentum gain: hdot_des = hdot_ref + kh (h_ref - h), 1/s
  // Upright posture (pelvis tilt/list/rotation, lumbar extension/bending/rotation), eq. 21:
  // udot_des = -k (q - q0) - d u with q0 = 0, weight 1.
  double postureK = 100.0, postureD = 20.0;  // 1/s^2, 1/s
  // Targets of the trunk in that posture: lumbar_extension = trunkPitch (+: leaning back),
  // lumbar_bending = trunkRoll; the others 0 (rad). Optimization variables (docs/study.md).
  double trunkPitch = 0.0, trunkRoll = 0.0;
  // Whole-trunk posture in ground (TaskTargets::trunk; docs/whole_body_ik.md, "Whole-trunk
  // posture"). The trunk's absolute pitch and roll are set by the hard angular momentum rows,
  // not by the posture springs (which act in their null space), so the target enters those
  // rows: h_ref += I (theta_dot* + gain (theta* - theta)), I the trunk's effective inertia
  // (1 / d(theta acceleration)/d(momentum rate), measured at the initial state). The targets
  // blend in from the initial state's trunk angles over trunkGroundBlend (quintic), so that a
  // seeded start does not jump; with gain 0 the task only turns the trunk by the blend (a
  // feed-forward), with gain > 0 it also corrects the angle (and damps the plan's own trunk
  // oscillation). The task replaces the sagittal momentum update (sagittalPeriod), which
  // would undo a commanded lean.
  bool trunkGroundTask = false;
  double trunkGroundGain = 2.0;     // 1/s
  double trunkGroundBlend = 0.3;    // s
  TrunkPosture trunkTarget;         // read by PlanTargets
  // Every other coordinate: udot_des = -k (q - q_default) - d u, with a small weight.
  double regK = 25.0, regD = 10.0, regWeight = 0.2;
  // Vertical (ground y) angular momentum: a hard task when true, otherwise a soft task of
  // this weight in the objective (the EIPM plans only the sagittal and frontal components).
  bool verticalMomentumHard = false;
  double verticalMomentumWeight = 0.15;  // (rad/s^2)^2 per (N m)^2
  // Sagittal (ground z) angular momentum constant (docs/whole_body_ik.md, "Periodic motion"):
  // only its rate enters the dynamics, so the target is L_ref + c with c free. c starts at
  // sagittalOffset; when sagittalPeriod > 0 it is re-estimated at t0 + k period so that the
  // trunk pitch (pelvis_tilt + lumbar_extension) does not drift from one period to the next,
  // blended in over sagittalBlend seconds (quintic). sagittalPeriod = 0 keeps c fixed.
  double sagittalOffset = 0;     // initial c, kg m^2/s
  double sagittalPeriod = 0;     // s: the sagittal period of the plan (half the gait cycle)
  double sagittalGain = 1.0;     // relaxation of the update, 0..1 (1: one-step estimate)
  double sagittalBlend = 0.1;    // s
  double sagittalFreeze = HUGE_VAL;  // s: no update whose blend would end after this time
  // Singularity: the task Jacobian is rank deficient when the smallest pivot of the
  // (scaled) Schur complement J H^-1 J^T falls below rankTol times the largest.
  double rankTol = 1e-10;
  // Failure: a task error above these (at an output sample) stops with NumericalError.
  double maxPositionError = 0.01;     // m
  double maxOrientationError = 0.05;  // rad
  bool checkRanges = true;            // stop when a coordinate leaves its range
  // CVODE (Adams, fixed-point iteration) and output.
  double rtol = 1e-5, atol = 1e-5;
  double sampleRate = 100.0;  // Hz
  double maxStep = 0.01;      // s
  // Initial posture (position-level IK). With a seed (docs/whole_body_ik.md, "Steady start"),
  // Gauss-Newton starts from seedQ (pelvis translated onto the COG target) instead of the
  // squat at rest, and the initial speeds are the ones nearest seedU that meet the tasks
  // (instead of the minimum-norm ones): a run-in from a stored steady state. Empty: at rest.
  Eigen::VectorXd seedQ, seedU;  // ncoord each, or empty
  int newtonIterations = 50;
  double newtonTol = 1e-10;  // m (and rad)
};

/// Task errors at one state (actual minus target), for monitoring and tests.
struct TaskErrors {
  Eigen::Vector3d cog = Eigen::Vector3d::Zero();     // m
  Eigen::Vector3d cogVel = Eigen::Vector3d::Zero();  // m/s
  Eigen::Vector3d angMom = Eigen::Vector3d::Zero();  // kg m^2/s
  std::array<Eigen::Vector3d, 2> footPos;            // m
  std::array<Eigen::Vector3d, 2> footRot;            // rotation vector, rad
  std::array<double, 2> mtp = {0, 0};                // mtp coordinate, rad
  // Toes frame at the toe tip, in push-off (FootState::toes); zero otherwise.
  std::array<Eigen::Vector3d, 2> toesPos;            // m
  std::array<Eigen::Vector3d, 2> toesRot;            // rotation vector, rad
};

/// The kinematic result (a Motion in coordinate order) with the stance flags and the
/// integrator's statistics.
struct WholeBodyMotion : Motion {
  std::vector<std::array<bool, 2>> stance;  // nsample: right, left foot in stance
  std::vector<double> sagittalOffset;       // nsample: sagittal momentum constant c (ground z), kg m^2/s
  std::vector<TaskErrors> errors;           // nsample: task errors at the sample (wholeBodyTaskErrors)
  std::vector<std::array<bool, 2>> pushOff;  // nsample: right, left toes carry the contact (FootState::toes)
  long rhsEvals = 0, steps = 0;             // CVODE statistics over [t0, t1] (all restarts)
  double wallSeconds = 0;                   // time spent in solveWholeBodyMotion, s
};

/// Per-evaluation workspace: sized once, reused by every step (no allocation per step).
struct WholeBodyIkData {
  WholeBodyIkData(const Model& model, const WholeBodyIkSettings& settings);

  WholeBodyIkSettings settings;
  ModelData md;
  CentroidalData cd;
  std::array<FootGeometry, 2> feet;      // right, left
  std::vector<int> posture;              // coordinate indices of the upright-posture set
  std::array<int, 2> knee{{-1, -1}};      // knee_angle_r, knee_angle_l (-1: the model has none)
  Eigen::VectorXd q0;                    // ncoord: posture / regularisation targets
  Eigen::VectorXd weight;                // ncoord: objective weights
  Eigen::VectorXd kStiff, dDamp;         // ncoord: stiffness 1/s^2, damping 1/s
  int m = 0;                             // number of hard task rows
  Eigen::MatrixXd J;                     // m x ncoord: task Jacobian (rows in task order)
  Eigen::VectorXd r;                     // m: task right-hand side (desired minus bias)
  Eigen::MatrixXd Jf;                    // 6 x ncoord scratch (foot)
  // Objective Hessian H = diag(Hd) + Hw Ha Ha' (diagonal weights plus the soft vertical
  // angular-momentum row), inverted by Sherman-Morrison.
  Eigen::VectorXd Hd, Ha, HdinvA;        // ncoord each
  double Hw = 0;
  Eigen::RowVectorXd aY;                 // m: scratch Ha' Y
  Eigen::VectorXd f;                     // ncoord: objective linear term
  Eigen::MatrixXd Y;                     // ncoord x m: H^-1 J^T
  Eigen::MatrixXd S;                     // m x m: J H^-1 J^T
  Eigen::VectorXd x0, lambda, rs;        // ncoord, m, m
  Eigen::LDLT<Eigen::MatrixXd> ldltS;
  double minPivot = 0;                   // smallest pivot of the scaled Schur complement (last solve)
  TaskTargets targets;                   // last evaluated targets (without the sagittal constant)
  // Sagittal momentum constant c(t) = c0 + (c1 - c0) s((t - tBlend) / blend), s quintic.
  double sagC0 = 0, sagC1 = 0, sagBlendStart = -1e300;  // kg m^2/s, kg m^2/s, s
  Eigen::VectorXd pitchRow;              // ncoord: trunk pitch = pitchRow . q (pelvis_tilt + lumbar_extension)
  Eigen::VectorXd rollRow;               // ncoord: trunk roll = rollRow . q (pelvis_list + lumbar_bending)
  // Whole-trunk posture (settings.trunkGroundTask): effective inertias about ground x
  // (roll) and z (pitch), kg m^2, and the trunk angles at the start (rad), set by
  // solveWholeBodyMotion after the initial state; inertia 0: not yet measured (no task).
  double trunkInertiaRoll = 0, trunkInertiaPitch = 0;
  double trunkStartRoll = 0, trunkStartPitch = 0, trunkStartTime = 0;
  Eigen::VectorXd udot;                  // ncoord: last solution
};

/// The sagittal momentum constant c(t) and its rate (ground z), kg m^2/s and N m.
void sagittalOffset(const WholeBodyIkData& w, double t, double& c, double& cdot);

/// The regularisation targets and the unseeded start of the coordinates no task sets (arms,
/// elbows, wrists): the model's default pose, where a default lies on a range end (within 1 %
/// of the range; Rajagopal's knee, elbow flexion and pronation, default 0 in [0, ...]) moved
/// kRestMargin (at most a quarter of the range) inside, so that the first wobble does not
/// leave the range. Defaults inside their range (every one of the bundled model) are kept.
constexpr double kRestMargin = 0.35;  // rad (20 deg) or m
Eigen::VectorXd restingPose(const Model& model);

/// Names of the task rows, in order (for error messages): e.g. "cog.x", "foot_r.angular.z".
std::string taskRowName(const WholeBodyIkData& w, int row);

/// Accelerations udot (coordinate order) at (t, q, u) from the QP of eq. 20-21 with feedback.
/// Throws NumericalError naming the time and the task when the task Jacobian is rank
/// deficient or the result is not finite.
void wholeBodyAcceleration(const Model& model, WholeBodyIkData& w, const WholeBodyTargets& targets, double t,
                           const Eigen::VectorXd& q, const Eigen::VectorXd& u, Eigen::VectorXd& udot);

/// d(trunk pitch acceleration)/d(sagittal momentum rate) at the last wholeBodyAcceleration
/// solve, 1/(kg m^2) (the sagittal momentum update's gain; computed only where it is used, at
/// the output samples, not at every right-hand side). Uses w's scratch vectors.
double trunkPitchGain(WholeBodyIkData& w);
/// The same for any angular momentum row (3: frontal, ground x; 4: sagittal, ground z) and
/// any coordinate combination dir . q.
double momentumGain(WholeBodyIkData& w, int row, const Eigen::VectorXd& dir);

/// Task errors at the state and targets of the last wholeBodyAcceleration call (no realize).
TaskErrors wholeBodyTaskErrors(const Model& model, WholeBodyIkData& w);
/// Task errors at (t, q, u).
TaskErrors wholeBodyTaskErrors(const Model& model, WholeBodyIkData& w, const WholeBodyTargets& targets,
                               double t, const Eigen::VectorXd& q, const Eigen::VectorXd& u);

/// Initial posture: Gauss-Newton on COG and foot poses (pelvis and legs move; weighted
/// minimum-norm steps), then the initial speeds of eq. 22 (minimum-norm u with J_all u =
/// lambda_0). Throws NumericalError naming the task with the largest residual on failure.
void wholeBodyInitialState(const Model& model, WholeBodyIkData& w, const WholeBodyTargets& targets, double t0,
                           Eigen::VectorXd& q, Eigen::VectorXd& u);

/// The whole motion on [t0, t1], sampled at settings.sampleRate. Throws NumericalError
/// naming time and coordinate when a coordinate leaves its range, or time and task when a
/// task cannot be followed.
WholeBodyMotion solveWholeBodyMotion(const Model& model, const WholeBodyTargets& targets, double t0, double t1,
                            const WholeBodyIkSettings& settings = {});

}  // namespace gaitapp
