#include "core/gait/gait_feasibility.h"

#include <algorithm>
#include <cstdio>

namespace gaitapp {

Feasibility assessFeasibility(const Model& model, const GaitResult& r, const FeasibilityLimits& limits) {
  Feasibility f;
  // Reserves relative to each driven joint's peak torque (as summary.json's
  // max_reserve_fraction_of_peak_torque).
  for (size_t k = 0; k < r.drivenCoordinates.size() && r.nframe() > 0; ++k) {
    const int c = model.coordinateIndex(r.drivenCoordinates[k]);
    if (c < 0) continue;
    const double peak = r.tau.col(c).cwiseAbs().maxCoeff();
    const double reserve = r.reserve.col(static_cast<Eigen::Index>(k)).cwiseAbs().maxCoeff();
    if (peak > 1e-6 && reserve / peak > limits.reserveFraction)
      f.violations.push_back({"reserve_fraction", r.drivenCoordinates[k], reserve / peak, limits.reserveFraction, "-", peak});
  }
  std::stable_sort(f.violations.begin(), f.violations.end(),
                   [](const FeasibilityViolation& a, const FeasibilityViolation& b) { return a.amount > b.amount; });
  if (r.maxPelvisResidualMoment > limits.residualMoment)
    f.violations.push_back({"pelvis_residual_moment", "pelvis", r.maxPelvisResidualMoment, limits.residualMoment, "N m"});
  if (r.maxPelvisResidualForce > limits.residualForce)
    f.violations.push_back({"pelvis_residual_force", "pelvis", r.maxPelvisResidualForce, limits.residualForce, "N"});
  f.feasible = f.violations.empty();
  return f;
}

std::string describeViolation(const FeasibilityViolation& v) {
  char b[200];
  if (v.quantity == "reserve_fraction")
    std::snprintf(b, sizeof b, "%s: reserves %.1f %% of its peak torque %.1f N m (limit %.0f %%)", v.joint.c_str(),
                  100 * v.amount, v.peakTorque, 100 * v.limit);
  else
    std::snprintf(b, sizeof b, "%s residual %s %.2f %s (limit %.1f %s)", v.joint.c_str(),
                  v.quantity == "pelvis_residual_moment" ? "moment" : "force", v.amount, v.unit.c_str(), v.limit,
                  v.unit.c_str());
  return b;
}

}  // namespace gaitapp
