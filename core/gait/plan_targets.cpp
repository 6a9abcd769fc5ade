#include "core/gait/plan_targets.h"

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
                         const FootMeasures& fm, double t0, double t1)
    : plan_(plan) {
  const char* side[2] = {"r", "l"};
  for (int s = 0; s < 2; ++s) {
    FootGeometry g = footGeometryFromModel(model, side[s]);
    std::vector<StancePhase> phases;
    for (const StanceKeyframes& k : plan.stancePhases(s, t0, t1)) {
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
}

}  // namespace gaitapp
