#pragma once
// The COG height from the legs (docs/eipm.md, "Height from the legs"). Walking people keep
// the stance knee nearly straight: the COG vaults over the stance leg, and the height is
// what the legs reach, not a free plan. Given a whole-body motion (the hips' offsets from the
// COG, the ankles, the COG's horizontal path), each supporting leg bounds the COG height by
// the hip's reach at the knee flexion of its stance-knee target:
//
//   z_s(t) = y_ankle,s + sqrt(d(theta*_s)^2 - dx_s^2 - dz_s^2) - (y_hip,s - y_cog),
//   dx_s, dz_s: horizontal hip-from-ankle, d(theta): hip-centre-to-ankle-centre distance of
//   the model's leg at knee flexion theta,
//
// and the height is their smooth minimum over the legs that carry the body (each leg fades in
// over `blend` before its initial contact and out over `blend` before its toe off).
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/gait/stance_knee.h"
#include "core/kinematics/whole_body_ik.h"
#include "core/model/model.h"
#include "core/plan/phase_height.h"
#include "core/plan/planner.h"

namespace gaitapp {

/// The model's leg: hip-centre-to-ankle-centre distance as a function of knee flexion, at the
/// default pose otherwise (the knee's moving centre included).
struct LegLength {
  std::vector<double> flexion, length;  // rad (0 .. 90 deg, uniform), m
  double at(double flexionRad) const;   // linear interpolation
};
LegLength measureLegLength(const Model& model);

/// The COG height along `motion` (its last cycle [t0, t0 + T), sampled uniformly with perHalf
/// samples per half cycle, as solveWholeBodyMotion writes them) and the height the legs allow
/// there, both halves averaged, as Fourier harmonics over the half cycle (tau from
/// other-toe-off).
struct LegHeights {
  PhaseHeight realized, legs;
};
LegHeights heightFromLegs(const Model& model, const GaitPlan& plan, const WholeBodyMotion& motion, double t0,
                           int perHalf, const StanceKnee& knee, const LegLength& leg);

}  // namespace gaitapp
