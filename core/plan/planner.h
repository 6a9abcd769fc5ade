#pragma once
// The planner interface: a plugin (registered by its study name, e.g. `eipm`) that turns a
// small parameter vector p into a planned gait cycle — centre of gravity, ZMP, ground force,
// angular momentum and footstep keyframes — for the whole-body motion stage.
// Frame: OpenSim ground (x forward, y up, z to the right).
#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/common/error.h"
#include "core/plan/phase_height.h"

namespace gaitapp {

/// One optimizable parameter of a planner.
struct PlanParameter {
  std::string name;      // e.g. "x_oto"
  std::string meaning;   // one line
  std::string unit;      // SI
  double value = 0;      // initial (study) value
  double lower = -1e300, upper = 1e300;  // bounds for the outer optimization
};

/// One feasibility condition g(p) >= 0 that a planner declares for the outer optimization
/// (docs/optimization.md, "Planner constraints"). g is in the constraint's unit, already
/// minus a clearance: g(p) >= 0 keeps p that far inside the set where plan(p) succeeds and
/// the plan is realizable; margin = g + clearance <= 0 is where it is not (see `hard`).
struct PlanConstraint {
  std::string name;       // e.g. "ms_before_to"
  std::string meaning;    // one line
  std::string unit;       // SI
  double clearance = 0;   // g = margin - clearance, in the unit above
  bool hard = true;       // true: plan(p) throws where margin <= 0 (the optimizer never
                          // evaluates such p); false: plan(p) succeeds but the plan is not
                          // realizable there (e.g. the ZMP leaves the support polygon)
};

/// The planned state at one time (ground frame).
struct PlanSample {
  Eigen::Vector3d cog = Eigen::Vector3d::Zero();           // COG position, m
  Eigen::Vector3d cogVel = Eigen::Vector3d::Zero();        // m/s
  Eigen::Vector3d cogAcc = Eigen::Vector3d::Zero();        // m/s^2
  Eigen::Vector3d zmp = Eigen::Vector3d::Zero();           // on the ground, m
  Eigen::Vector3d force = Eigen::Vector3d::Zero();         // total ground reaction on the body, N
  Eigen::Vector3d angMom = Eigen::Vector3d::Zero();        // about the COG, kg m^2/s
  Eigen::Vector3d angMomRate = Eigen::Vector3d::Zero();    // N m
  std::array<bool, 2> stance{{false, false}};              // right, left foot on the ground
};

/// Keyframes of one stance phase of one foot (paper A3, Fig. 9), ground frame.
struct StanceKeyframes {
  double tIc = 0, tFf = 0, tHr = 0, tTo = 0;  // initial contact, foot flat, heel rise, toe off, s
  double x = 0, z = 0;                        // ankle position on the ground when flat, m
};

/// A planned gait cycle [0, cycleTime), repeating with a stride of 2 steps.
class GaitPlan {
 public:
  virtual ~GaitPlan() = default;
  virtual double cycleTime() const = 0;      // s
  virtual double speed() const = 0;          // mean forward speed, m/s
  virtual double stepLength() const = 0;     // m
  virtual double stepWidth() const = 0;      // lateral distance between the ankles, m
  virtual double stanceFraction() const = 0; // -
  /// Samples the plan at any t (periodic). Must not allocate.
  virtual void sample(double t, PlanSample& out) const = 0;
  /// Stance phases of foot `side` (0 right, 1 left) covering [t0, t1].
  virtual std::vector<StanceKeyframes> stancePhases(int side, double t0, double t1) const = 0;
};

class Planner {
 public:
  virtual ~Planner() = default;
  /// The parameter vector p with its initial values and bounds.
  virtual const std::vector<PlanParameter>& parameters() const = 0;
  /// Plans a cycle for p (same order as parameters()). Throws InputError naming the
  /// parameter when p has no solution.
  virtual std::unique_ptr<GaitPlan> plan(const Eigen::VectorXd& p) const = 0;
  /// The same with the COG height over the half cycle given (docs/eipm.md, "Height from the
  /// legs"): the planner keeps its horizontal plan and makes its momentum consistent with
  /// that height. nullptr when the planner plans no height it could replace.
  virtual std::unique_ptr<GaitPlan> planWithHeight(const Eigen::VectorXd& p, std::shared_ptr<const PhaseHeight> height) const {
    (void)p;
    (void)height;
    return nullptr;
  }
  /// The inequality constraints g(p) >= 0 the outer optimization keeps (default: none).
  virtual const std::vector<PlanConstraint>& constraints() const {
    static const std::vector<PlanConstraint> kNone;
    return kNone;
  }
  /// Writes g(p) (constraints().size()) for any finite p, including p where plan(p) throws:
  /// cheap (no pipeline evaluation), never throws for a p of the right size, finite.
  virtual void constraintValues(const Eigen::VectorXd& p, Eigen::VectorXd& g) const {
    (void)p;
    g.resize(0);
  }
  /// The settings (beyond p) that a study may hand to the outer optimization as variables
  /// (docs/study.md, "Variable settings"): name, meaning, unit, the current value, and the
  /// range [lower, upper] that any value must stay in. Default: none.
  virtual std::vector<PlanParameter> variableSettings() const { return {}; }
  /// A copy of this planner with some of its variableSettings() changed (names from that
  /// list, values inside their ranges); the same p, bounds and constraints otherwise. Never
  /// plans (so it does not throw for a p that has no plan with the new settings).
  virtual std::unique_ptr<Planner> withSettings(const std::vector<std::pair<std::string, double>>& values) const {
    throw InputError("planner: no variable setting '" + (values.empty() ? std::string() : values.front().first) + "'");
  }
};

/// The planner's initial p (each parameter's study value), in parameters() order.
inline Eigen::VectorXd initialParameters(const Planner& planner) {
  const auto& params = planner.parameters();
  Eigen::VectorXd p0(params.size());
  for (size_t i = 0; i < params.size(); ++i) p0[i] = params[i].value;
  return p0;
}

}  // namespace gaitapp
