#include "core/gait/leg_height.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/error.h"
#include "core/common/smooth_step.h"
#include "core/model/model_data.h"

namespace gaitapp {

namespace {

int requireBody(const Model& model, const std::string& name) {
  const int b = model.bodyIndex(name);
  if (b < 0)
    throw InputError(SourceLoc{model.spec().file, 0, "BodySet"},
                     "height from the legs needs the body '" + name + "' (hip: femur origin, ankle: talus origin)");
  return b;
}

SimTK::Vec3 origin(const Model& model, const ModelData& d, int body) {
  return model.matter().getMobilizedBody(model.bodies()[body].mobod).getBodyOriginLocation(d.state);
}

}  // namespace

double LegLength::at(double th) const {
  const double h = flexion[1] - flexion[0];
  const double f = std::clamp(th / h, 0.0, static_cast<double>(flexion.size() - 1));
  const size_t k = std::min(static_cast<size_t>(f), flexion.size() - 2);
  return length[k] + (f - k) * (length[k + 1] - length[k]);
}

LegLength measureLegLength(const Model& model) {
  const int femur = requireBody(model, "femur_r"), talus = requireBody(model, "talus_r");
  const int knee = model.coordinateIndex("knee_angle_r");
  if (knee < 0)
    throw InputError(SourceLoc{model.spec().file, 0, "CoordinateSet"}, "height from the legs needs the coordinate knee_angle_r");
  const double sign = flexionSign(model.coordinates()[knee]);
  ModelData d(model);
  Eigen::VectorXd q = model.defaultCoordinates();
  LegLength leg;
  constexpr int kN = 91;
  for (int i = 0; i < kN; ++i) {
    const double th = (M_PI / 2) * i / (kN - 1);
    q[knee] = sign * th;
    setCoordinates(model, d, q);
    leg.flexion.push_back(th);
    leg.length.push_back((origin(model, d, femur) - origin(model, d, talus)).norm());
  }
  return leg;
}

LegHeights heightFromLegs(const Model& model, const GaitPlan& plan, const WholeBodyMotion& motion, double t0,
                           int perHalf, const StanceKnee& knee, const LegLength& leg) {
  const int hip[2] = {requireBody(model, "femur_r"), requireBody(model, "femur_l")};
  const int ankle[2] = {requireBody(model, "talus_r"), requireBody(model, "talus_l")};
  const double T = plan.cycleTime();
  std::array<std::vector<StanceKeyframes>, 2> stance = {plan.stancePhases(0, t0, t0 + T), plan.stancePhases(1, t0, t0 + T)};
  int first = 0;
  while (first < motion.nframe() && motion.time[first] < t0 - 1e-9) ++first;
  GAITAPP_DEMAND(first + 2 * perHalf <= motion.nframe(), "heightFromLegs: the motion covers the cycle");
  ModelData d(model);
  const double b = knee.blend, eps = knee.softness;
  std::vector<double> z(perHalf, 0.0), realized(perHalf, 0.0);
  for (int k = 0; k < 2 * perHalf; ++k) {
    const double t = motion.time[first + k];
    setCoordinates(model, d, motion.q.row(first + k).transpose());
    const SimTK::Vec3 cog = model.matter().calcSystemMassCenterLocationInGround(d.state);
    realized[k % perHalf] += 0.5 * cog[1];
    // Smooth minimum over the carrying legs: -eps log sum_s w_s exp(-(z_s - zref) / eps).
    double zref = HUGE_VAL;
    double zs[2] = {0, 0}, ws[2] = {0, 0};
    for (int s = 0; s < 2; ++s) {
      for (const StanceKeyframes& ph : stance[s]) {
        if (t < ph.tIc - b || t > ph.tTo) continue;
        ws[s] = quinticStepBetween(ph.tIc - b, 0, ph.tIc, 1, t) * quinticStepBetween(ph.tTo - b, 1, ph.tTo, 0, t);
        const double len = leg.at(knee.at((t - ph.tIc) / (ph.tTo - ph.tIc)));
        const SimTK::Vec3 h = origin(model, d, hip[s]), a = origin(model, d, ankle[s]);
        const double dx = h[0] - a[0], dz = h[2] - a[2];
        zs[s] = a[1] + std::sqrt(std::max(len * len - dx * dx - dz * dz, 1e-4)) - (h[1] - cog[1]);
        if (ws[s] > 0) zref = std::min(zref, zs[s]);
      }
    }
    GAITAPP_DEMAND(zref < HUGE_VAL, "heightFromLegs: some leg carries the body at every time");
    double sum = 0;
    for (int s = 0; s < 2; ++s)
      if (ws[s] > 0) sum += ws[s] * std::exp(-(zs[s] - zref) / eps);
    z[k % perHalf] += 0.5 * (zref - eps * std::log(sum));
  }
  return {PhaseHeight::fit(realized, knee.harmonics), PhaseHeight::fit(z, knee.harmonics)};
}

}  // namespace gaitapp
