#pragma once
// Whether a gait is a result a study can stand on (docs/study.md, "Feasibility"): the muscles
// supply each driven joint's torque (reserves at most 5 % of the joint's peak torque) and the
// ground supplies the motion's forces (pelvis residuals at most 2 N m and 7.4 N). A gait
// outside these limits is still written and reported, with the joints and amounts.
#include <string>
#include <vector>

#include "core/gait/gait_result.h"
#include "core/model/model.h"

namespace gaitapp {

struct FeasibilityLimits {
  double reserveFraction = 0.05;  // reserve / the joint's peak |torque|, -
  double residualMoment = 2.0;    // largest pelvis residual moment, N m
  double residualForce = 7.4;     // largest pelvis residual force, N
};

/// One limit a gait exceeds.
struct FeasibilityViolation {
  std::string quantity;  // "reserve_fraction", "pelvis_residual_moment" or "pelvis_residual_force"
  std::string joint;     // the driven coordinate (reserves) or "pelvis"
  double amount = 0;     // in the limit's unit
  double limit = 0;
  std::string unit;      // "-" (fraction), "N m", "N"
  double peakTorque = 0; // the joint's peak |torque| (reserves), N m
};

struct Feasibility {
  bool feasible = true;
  std::vector<FeasibilityViolation> violations;  // reserves (largest first), then residuals
};

/// Checks a gait against the limits.
Feasibility assessFeasibility(const Model& model, const GaitResult& gait, const FeasibilityLimits& limits = {});

/// One line, e.g. "knee_angle_r: reserves 17.0 % of its peak torque 62.1 N m (limit 5 %)".
std::string describeViolation(const FeasibilityViolation& v);

}  // namespace gaitapp
