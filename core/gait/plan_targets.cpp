#include "core/gait/plan_targets.h"

#include <cmath>

#include "core/common/smooth_step.h"
#include "core/model/model_data.h"

namespace gaitapp {

FootMeasures measureFoot(const Model& model) {
  FootGeometry g = footGeometryFromModel(model, "r");
  const int talus = model.bodyIndex("talus_r");
  if (talus < 0) throw InputError("model '" + model.name() + "' has no body talus_r (needed for the foot tasks)");
  ModelData d(model);
  setCoordinates(model, d, model.defaultCoordinates());
  const auto& calcn = model.matter().getMobilizedBody(model.bodies()[g.body].mobod);
  const auto& tal = model.matter().getMobilizedBody(model.bodies()[talus].mobod);
  auto at = [&](const Eigen::Vector3d& p) { return calcn.findStationLocationInGround(d.state, SimTK::Vec3(p.x(), p.y(), p.z())); };
  const SimTK::Vec3 heel = at(g.heel), ball = at(g.ball), tip = at(g.tipInCalcn), ankle = tal.getBodyOriginLocation(d.state);
  FootMeasures m;
  m.heel = heel[0] - ankle[0];
  m.ball = ball[0] - ankle[0];
  m.tip = tip[0] - ankle[0];
  m.lateral = heel[2] - ankle[2];
  m.ankleHeight = ankle[1] - heel[1];
  return m;
}

PlanTargets::PlanTargets(const Model& model, const GaitPlan& plan, const FootMotionParams& foot,
                         const FootMeasures& fm, double t0, double t1, const StanceKnee* knee,
                         const TrunkPosture& trunk)
    : plan_(plan), kneeTask_(knee != nullptr), knee_(knee ? *knee : StanceKnee{}), trunk_(trunk) {
  cycle_ = plan.cycleTime();
  const char* side[2] = {"r", "l"};
  for (int s = 0; s < 2; ++s) {
    FootGeometry g = footGeometryFromModel(model, side[s]);
    std::vector<StancePhase> phases;
    stance_[s] = plan.stancePhases(s, t0, t1);
    const int ik = model.coordinateIndex(std::string("knee_angle_") + side[s]);
    if (ik >= 0) kneeSign_[s] = flexionSign(model.coordinates()[ik]);
    for (const StanceKeyframes& k : stance_[s]) {
      StancePhase p;
      p.tIc = k.tIc;
      p.tFf = k.tFf;
      p.tHr = k.tHr;
      p.tTo = k.tTo;
      // The heel lands where the planned ankle is, offset by the model's heel-from-ankle.
      p.x = k.x + fm.heel;
      p.z = k.z + (s == 0 ? fm.lateral : -fm.lateral);
      phases.push_back(p);
    }
    feet_[s] = std::make_unique<FootTrajectory>(std::move(g), foot, std::move(phases));
  }
  // The middle of a right stance phase (any: the roll target has the cycle's period).
  const std::vector<StanceKeyframes> right = plan.stancePhases(0, 0.0, cycle_);
  if (!right.empty()) rightStanceMid_ = 0.5 * (right.front().tIc + right.front().tTo);
}

void PlanTargets::eval(double t, TaskTargets& out) const {
  PlanSample s;
  plan_.sample(t, s);
  out.cog = s.cog;
  out.cogVel = s.cogVel;
  out.cogAcc = s.cogAcc;
  out.angMom = s.angMom;
  out.angMomRate = s.angMomRate;
  feet_[0]->eval(t, out.feet[0]);
  feet_[1]->eval(t, out.feet[1]);
  out.knees = KneeHeightTask{};
  if (kneeTask_) kneeTargets(t, out.knees);
  // Whole-trunk posture: a constant pitch; the roll toward the stance leg (right + in
  // the right stance, left in the left).
  const double w = 2 * M_PI / cycle_, ph = w * (t - rightStanceMid_);
  out.trunk.pitch = trunk_.pitch;
  out.trunk.pitchRate = 0;
  out.trunk.roll = trunk_.rollAmplitude * std::cos(ph);
  out.trunk.rollRate = -trunk_.rollAmplitude * w * std::sin(ph);
}

// In single support of foot s (the other foot between its toe off and its next initial
// contact), the stance knee on its target; the blend rises over `blend` after the other toe
// off and falls over `blend` before the other initial contact (quintic steps).
void PlanTargets::kneeTargets(double t, KneeHeightTask& out) const {
  const StanceKeyframes* on[2] = {nullptr, nullptr};
  for (int s = 0; s < 2; ++s)
    for (const StanceKeyframes& k : stance_[s])
      if (k.tIc <= t && t <= k.tTo) on[s] = &k;
  if ((on[0] != nullptr) == (on[1] != nullptr)) return;  // double support (or none): cog.y
  const int s = on[0] ? 0 : 1, o = 1 - s;
  double otherTo = -HUGE_VAL, otherIc = HUGE_VAL;
  for (const StanceKeyframes& k : stance_[o]) {
    if (k.tTo <= t) otherTo = std::max(otherTo, k.tTo);
    if (k.tIc >= t) otherIc = std::min(otherIc, k.tIc);
  }
  const double b = knee_.blend;
  out.blend = quinticStepBetween(otherTo, 0, otherTo + b, 1, t) * quinticStepBetween(otherIc - b, 1, otherIc, 0, t);
  const StanceKeyframes& k = *on[s];
  const double D = k.tTo - k.tIc;
  double th, thd, thdd;
  knee_.at((t - k.tIc) / D, th, thd, thdd);
  out.weight[s] = 1;
  out.angle[s] = kneeSign_[s] * th;
  out.rate[s] = kneeSign_[s] * thd / D;
  out.acc[s] = kneeSign_[s] * thdd / (D * D);
}

}  // namespace gaitapp
