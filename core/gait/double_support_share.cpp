#include "core/gait/double_support_share.h"

#include <algorithm>

namespace gaitapp {

DoubleSupportShares::DoubleSupportShares(const GaitPlan& plan, double t0, double t1) : plan_(plan) {
  for (int s = 0; s < 2; ++s) phases_[s] = plan.stancePhases(s, t0, t1);
}

DoubleSupportShare DoubleSupportShares::at(double t, const std::array<bool, 2>& stance) const {
  DoubleSupportShare out;
  if (!stance[0] || !stance[1]) return out;
  // The stance phase of each foot that holds t.
  std::array<const StanceKeyframes*, 2> ph = {nullptr, nullptr};
  for (int s = 0; s < 2; ++s)
    for (const StanceKeyframes& k : phases_[s])
      if (k.tIc <= t && t <= k.tTo) ph[s] = &k;
  if (!ph[0] || !ph[1]) return out;
  const int lead = ph[0]->tIc > ph[1]->tIc ? 0 : 1;
  const double ta = ph[lead]->tIc, tb = ph[1 - lead]->tTo;
  if (!(tb > ta)) return out;
  // The ZMP's progress from its place at the contact to its place at the toe off.
  PlanSample a, b, now;
  plan_.sample(ta, a);
  plan_.sample(tb, b);
  plan_.sample(t, now);
  const Eigen::Vector3d d = b.zmp - a.zmp;
  const double dd = d.squaredNorm();
  const double s = dd > 1e-12 ? (now.zmp - a.zmp).dot(d) / dd : (t - ta) / (tb - ta);
  out.lead = lead;
  out.share = std::clamp(s, 0.0, 1.0);
  return out;
}

}  // namespace gaitapp
