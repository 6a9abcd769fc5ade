#pragma once
// Whole-body targets from a planned gait (core/plan/planner.h): the planner's COG and
// centroidal angular momentum, and foot trajectories (paper A3) whose stance phases are the
// planner's footstep keyframes, with the model's ankle placed over the planned ankle.
// The vertical angular momentum target is the planner's (0 for the EIPM).
#include <array>
#include <memory>

#include "core/gait/stance_knee.h"
#include "core/kinematics/foot_trajectory.h"
#include "core/kinematics/whole_body_ik.h"
#include "core/plan/planner.h"

namespace gaitapp {

/// The model's foot measured from its ankle (talus origin) at the default pose, in ground
/// along the walking direction: heel point, ball (ground point under the mtp joint centre),
/// toe tip and the lateral offset of the heel point from the ankle. Used to set the planner's
/// foot geometry.
struct FootMeasures {
  double heel = 0;     // heel point x - ankle x, m
  double ball = 0;     // ball (mtp line, mid-foot) x - ankle x, m
  double tip = 0;      // toe tip x - ankle x, m
  double lateral = 0;  // heel point z - ankle z (right foot), m
  double ankleHeight = 0;  // ankle above the ground, m
};
FootMeasures measureFoot(const Model& model);

class PlanTargets : public WholeBodyTargets {
 public:
  /// Foot trajectories covering [t0, t1]; `measures` is measureFoot(model) (measured once by
  /// the caller, e.g. the pipeline).
  /// With `knee`, the stance knee follows it in single support (KneeHeightTask). `trunk`:
  /// the whole-trunk posture targets (TaskTargets::trunk; used by the IK when its
  /// trunkGroundTask).
  PlanTargets(const Model& model, const GaitPlan& plan, const FootMotionParams& foot, const FootMeasures& measures,
              double t0, double t1, const StanceKnee* knee = nullptr, const TrunkPosture& trunk = {});
  /// The same, measuring the foot.
  PlanTargets(const Model& model, const GaitPlan& plan, const FootMotionParams& foot, double t0, double t1)
      : PlanTargets(model, plan, foot, measureFoot(model), t0, t1) {}
  void eval(double t, TaskTargets& out) const override;
  const FootTrajectory& foot(int side) const { return *feet_[side]; }

 private:
  void kneeTargets(double t, KneeHeightTask& out) const;

  const GaitPlan& plan_;
  std::array<std::unique_ptr<FootTrajectory>, 2> feet_;  // right, left
  std::array<std::vector<StanceKeyframes>, 2> stance_;   // right, left
  bool kneeTask_ = false;
  StanceKnee knee_;
  std::array<double, 2> kneeSign_{{-1, -1}};             // model knee angle per unit flexion
  TrunkPosture trunk_;
  double rightStanceMid_ = 0, cycle_ = 1;               // t_r and T of TrunkPosture's roll, s
};

}  // namespace gaitapp
