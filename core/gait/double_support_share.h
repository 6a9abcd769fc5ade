#pragma once
// The leading foot's share of the ground force in each double support of a plan
// (docs/gait_pipeline.md, "Continuous split"): the planned ZMP's place on the segment from
// where it is at the leading foot's initial contact (under the trailing toes) to where it is
// at the trailing foot's toe off (under the leading heel). It rises continuously from 0 at
// the contact to 1 at the toe off, so neither foot's load jumps at a contact event.
#include <array>
#include <vector>

#include "core/dynamics/contact_split.h"
#include "core/plan/planner.h"

namespace gaitapp {

class DoubleSupportShares {
 public:
  /// The plan's stance phases over [t0, t1] (the plan must outlive this object).
  DoubleSupportShares(const GaitPlan& plan, double t0, double t1);

  /// The share at t; lead = -1 outside the plan's double supports or when `stance` (the
  /// motion's flags) does not have both feet down.
  DoubleSupportShare at(double t, const std::array<bool, 2>& stance) const;

 private:
  const GaitPlan& plan_;
  std::array<std::vector<StanceKeyframes>, 2> phases_;  // right, left
};

}  // namespace gaitapp
