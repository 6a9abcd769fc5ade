#pragma once
// One evaluation of the paper's pipeline f_m(p, t) (eq. 8): plan (planner plugin) ->
// whole-body motion (IK, CVODE) -> ground reaction split between the feet -> inverse
// dynamics -> static optimization of the driven coordinates (muscles + reserves), producing
// a GaitResult. The pipeline is immutable; each thread evaluates with its own workspace.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/dynamics/contact_split.h"
#include "core/gait/gait_result.h"
#include "core/gait/leg_height.h"
#include "core/gait/plan_targets.h"
#include "core/kinematics/foot_trajectory.h"
#include "core/kinematics/whole_body_ik.h"
#include "core/plan/planner.h"
#include "core/so/static_optimization.h"

namespace gaitapp {

/// The state every evaluation starts from (PipelineSettings::steadyStart), or why there is none.
struct SteadyStart {
  Eigen::VectorXd q, u;       // ncoord each: seedQ, seedU of the IK
  double sagittalOffset = 0;  // the sagittal momentum constant at that state
  std::string warning;        // "" when the run-in succeeded; else the seeds are the settings' own
  // With PipelineSettings::periodicStart (docs/whole_body_ik.md, "Periodic start"): (q, u,
  // sagittalOffset) is the periodic state at p0 and an evaluation at p starts from it plus
  // dzdp (p - p0) (z = (q, u, c); empty dzdp: from it as it is).
  Eigen::VectorXd p0;
  Eigen::MatrixXd dzdp;       // (2 ncoord + 1) x np
  double closureRunIn = 0, closure = 0;  // deg or mm: the cycle from the run-in's state, from (q, u, c)
  int cycles = 0;             // IK cycles the periodic solve integrated
};

struct PipelineSettings {
  double sampleRate = 100;               // Hz
  int cycles = 1;                        // gait cycles evaluated (the last one is reported)
  // Re-estimate the sagittal angular momentum constant every half cycle so that the motion
  // settles on a periodic one (docs/whole_body_ik.md, "Periodic motion"); false: the EIPM's.
  bool adaptSagittalMomentum = true;
  // Dynamics (split, ID, SO) from the speeds and accelerations of the motion as written: the
  // spline through the reported samples (docs/gait_pipeline.md); false: the whole-body IK's own.
  bool dynamicsAsWritten = true;
  // Every evaluation starts from a stored steady state (docs/whole_body_ik.md, "Steady
  // start"): the state two cycles after rest of the planner's initial p, computed once when
  // the pipeline is built; false: from rest (the squat of wholeBodyInitialState).
  bool steadyStart = true;
  // With steadyStart: a steady start already computed (compileStudy gives the weakened
  // pipeline the healthy one's: the run-in is kinematics only, the same for both) instead of
  // computing it again.
  std::shared_ptr<const SteadyStart> storedSteadyStart;
  // With steadyStart: the stored state is the periodic one at p0 (Newton on the cycle map,
  // core/gait/periodic_start.h), and with linearStart each evaluation starts from its
  // first-order change with p; false: the run-in's state for every p (session 6).
  bool periodicStart = true;
  bool linearStart = true;
  // The COG height from the legs (docs/eipm.md, "Height from the legs"): measured once when
  // the pipeline is built, on a run-in at the planner's initial p in which the carrying leg's
  // knee follows `knee` and the legs set the height; every evaluation then plans with that
  // height (PhaseHeight over the half cycle). Unset: the planner's own height profile.
  std::optional<StanceKnee> heightFromLegs;
  // With heightFromLegs: a height already measured (a variant of a built pipeline reuses its
  // base's, core/study/setting_variables.cpp) instead of measuring it again.
  std::shared_ptr<const PhaseHeight> measuredHeight;
  FootMotionParams foot;                 // swing and heel/toe rocker shape
  WholeBodyIkSettings ik;
  ContactSplitSettings contact;
  double footHalfWidth = 0.04;           // contact corners at +-halfWidth, m (the one default:
                                         // compileStudy gives it to the planner too)
  std::optional<FootMeasures> footMeasures;  // the model's foot; measured by the pipeline if unset
  std::vector<std::string> drivenCoordinates = {"hip_flexion_r", "hip_adduction_r", "hip_rotation_r",
                                                "knee_angle_r",  "ankle_angle_r",   "hip_flexion_l",
                                                "hip_adduction_l", "hip_rotation_l", "knee_angle_l",
                                                "ankle_angle_l"};  // paper: n_dof = 10
  std::string pelvisBody = "pelvis";     // roles (core/gait/gait_roles.h): its coordinates' residuals
  std::string torsoBody = "torso";       // the trunk tilt's body ("" or absent: tilt 0)
  double reserveOptimalForce = 1;        // N m per unit control (a reserve costs control^2)
  bool includePassive = true;            // the paper's F_min..F_max force bounds
  bool compliantTendons = false;         // SO with compliant tendons (SoTendon::Compliant)
  std::vector<double> muscleForceScale;  // nmuscle factors on F0 (weakness; empty: 1), -
};

class GaitPipeline;

/// Per-thread scratch for GaitPipeline::evaluate.
struct PipelineWorkspace {
  explicit PipelineWorkspace(const GaitPipeline& pipeline);
  ContactSplitter splitter;
  StaticOptimizer so;
};

class GaitPipeline {
 public:
  /// Throws InputError when the model lacks a body the pipeline needs (pelvis, calcn/toes/talus).
  GaitPipeline(const Model& model, const Planner& planner, PipelineSettings settings);

  const Model& model() const { return model_; }
  const Planner& planner() const { return planner_; }
  const PipelineSettings& settings() const { return settings_; }
  const std::vector<int>& drivenCoordinates() const { return driven_; }
  const std::vector<BoundActuator>& reserves() const { return reserves_; }
  /// The COG height from the legs every evaluation plans with (null: the planner's own).
  const std::shared_ptr<const PhaseHeight>& heightFromLegs() const { return height_; }
  /// The steady start every evaluation starts from (or its warning), for a pipeline of the same
  /// kinematics to reuse (PipelineSettings::storedSteadyStart).
  std::shared_ptr<const SteadyStart> steadyStart() const;

  /// The IK settings an evaluation at p starts with: the study's, seeded with the steady start
  /// (with PipelineSettings::linearStart, moved to first order in p - p0).
  WholeBodyIkSettings startSettings(const Eigen::VectorXd& p) const;

  /// Evaluates p. Throws InputError (no plan for p) or NumericalError (the body cannot
  /// follow the plan: stage, time, quantity).
  GaitResult evaluate(const Eigen::VectorXd& p, PipelineWorkspace& ws) const;

 private:
  void storeSteadyStart();  // settings_.ik.seedQ, seed_u, sagittal_offset
  void solvePeriodicStart();  // from the run-in's state: the periodic one at p0 (and dzdp_)
  Eigen::VectorXd p0_;      // with periodicStart: where periodic_ was solved
  Eigen::MatrixXd dzdp_;    // its change with p (empty: none)
  double closureRunIn_ = 0, closure_ = 0;
  int periodicCycles_ = 0;
  void measureHeightFromLegs(const Eigen::VectorXd& p0);  // height_
  std::unique_ptr<GaitPlan> planOf(const Eigen::VectorXd& p) const;  // with height_ if set
  WholeBodyIkSettings runInSettings(double T, int cycles, double rate, const Eigen::VectorXd& seedQ,
                                    const Eigen::VectorXd& seedU, double seedOffset) const;
  std::shared_ptr<const PhaseHeight> height_;  // the height from the legs, or null
  const StanceKnee* stanceKnee() const { return settings_.heightFromLegs ? &*settings_.heightFromLegs : nullptr; }
  // The IK's targets from a plan over [0, t1], with the study's foot, stance knee and trunk targets.
  PlanTargets planTargets(const GaitPlan& plan, double t1) const;
  std::string steadyStartWarning_;  // why there is no steady start ("" if there is)
  friend struct PipelineWorkspace;
  const Model& model_;
  const Planner& planner_;
  PipelineSettings settings_;
  std::vector<int> driven_;
  std::vector<BoundActuator> reserves_;
  // Model roles, looked up by body name once here.
  int pelvis_ = -1;  // body index of the pelvis (its coordinates' residuals are reported)
  int torso_ = -1;   // body index of the torso, -1 if none (trunk tilt 0)
};

}  // namespace gaitapp
