#pragma once
// The Enhanced Inverted Pendulum Model gait planner (Komura et al., sections 3-4, appendices
// A1-A2; the closed formulation actually implemented and its departures from the paper are in
// docs/eipm.md). planEipm() solves one half cycle (right stance, OTO -> HR -> OIC -> MS -> TO)
// in closed form; the second half cycle (left stance) is its mirror image shifted by one step.
// The result can be sampled at any time without allocation.
//
// World frame: x forward, y to the left, z up; origin on the ground under the right ankle at
// the start of the cycle (right-leg OTO), lateral origin midway between the feet.
#include <array>

#include <Eigen/Core>

#include "core/plan/eipm_smooth_ds.h"
#include "core/plan/eipm_stage.h"

namespace gaitapp {

/// Settings and the six optimisable parameters p of the EIPM. Sagittal positions are measured
/// forward from the stance-foot ankle. The defaults give a normal adult gait (75 kg, ~1.8 m):
/// 1.31 m/s, 1.04 s cycle, stance 59.7 % of the cycle, double support 9.7 % each
/// (docs/eipm.md, section 5).
struct EipmParams {
  // Fixed settings.
  double mass = 75.0;         // body mass, kg
  double gravity = 9.81;      // gravitational acceleration, m/s^2
  double height = 0.97;       // COG height H (constant), m
  double stepLength = 0.68;   // ankle-to-ankle distance of one step, m
  double heel = -0.07;        // heel position relative to the ankle (forward), m
  double metatarsal = 0.13;   // metatarsal heads relative to the ankle, m
  double toe = 0.19;          // tip of the toes relative to the ankle, m
  double pivotHeight = 0.15;  // r: sagittal ground force passes r above the COG, m
  // Sagittal parameters (paper A1).
  double xOto = -0.20;        // COG at other-toe-off, rel. stance ankle, m
  double xHr = 0.15;          // COG at heel rise, rel. stance ankle, m
  double xOic = 0.34;         // COG at opposite initial contact, rel. stance ankle, m
  double vOto = 1.38;         // forward COG velocity at other-toe-off, m/s
  // Frontal parameters (paper A2).
  double s = 0.065;           // lateral COG-to-stance-ZMP distance at OTO and OIC, m
  double cY = 1.0;            // frontal force-direction coefficient (1: no frontal moment), -
  // Double-support ZMP law (docs/eipm.md 3.8): false = affine in x per stage (the paper's),
  // true = the smooth law that leaves and reaches the feet with zero rate (MS = mid double support).
  bool smoothDoubleSupport = false;
};

/// Gait events of a half cycle, in time order.
enum class EipmEvent { kOTO = 0, kHR = 1, kOIC = 2, kMS = 3, kTO = 4 };

/// Which feet carry the body.
enum class EipmSupport { kRight, kLeft, kDouble };

/// The planned gait: stage coefficients of the right-stance half cycle and derived numbers.
struct EipmPlan {
  EipmParams params;
  // Sagittal stages OTO->HR, HR->OIC, OIC->MS, MS->TO; x relative to the right ankle.
  std::array<EipmStage, 4> sagittal;
  // The smooth double-support law (params.smoothDoubleSupport; stages 2-3 then hold only
  // t0, duration, x0, v0, a0 and L0, their closed-form coefficients are NaN).
  SmoothDoubleSupport smoothDs;
  // Frontal stages single support (OTO->OIC), double support (OIC->TO); world y.
  std::array<EipmStage, 2> frontal;
  std::array<double, 5> events{};        // OTO, HR, OIC, MS, TO within the half cycle, s
  std::array<double, 5> xEvents{};       // COG x at those events, rel. stance ankle, m
  std::array<double, 5> vEvents{};       // COG forward velocity at those events, m/s
  std::array<double, 5> aEvents{};       // COG forward acceleration at those events, m/s^2
  std::array<double, 5> zmpEvents{};     // ZMP x at those events, rel. stance ankle, m
  double halfCycle = 0;                  // one step, s
  double cycle = 0;                      // gait cycle (two steps), s
  double speed = 0;                      // mean forward speed, m/s
  double stanceFraction = 0;             // stance time / cycle, -
  double doubleSupportFraction = 0;      // one double-support period / cycle, -
  double beta = 0;                       // frontal: COG travel 2 beta in double support, m
  double stepWidth = 0;                  // lateral ankle distance 2 s + 2 beta, m
  double vEx = 0;                        // lateral COG speed at OTO and OIC, m/s
  double c3 = 0;                         // frontal double-support EIPM coefficient, -
};

/// The planned state at one instant. Angular momentum is about the COG: x component in the
/// frontal plane (about the anterior axis), y component in the sagittal plane (about the
/// lateral axis); z is not modelled (0).
struct EipmSample {
  double t = 0;                   // time, s
  Eigen::Vector3d cog;            // COG position (z = H), m
  Eigen::Vector3d cogVel;         // COG velocity, m/s
  Eigen::Vector3d cogAcc;         // COG acceleration, m/s^2
  Eigen::Vector2d zmp;            // ZMP on the ground (x, y), m
  Eigen::Vector3d force;          // total ground reaction force m (x'', y'', g), N
  Eigen::Vector3d angMom;         // angular momentum about the COG, kg m^2/s
  Eigen::Vector3d angMomRate;     // its rate = moment of the ground force about the COG, N m
  EipmSupport support = EipmSupport::kRight;
  int half = 0;                   // 0: right stance half cycle, 1: left stance
  double tau = 0;                 // time within the half cycle, s
  double ankle = 0;               // world x of the stance ankle of this half cycle, m
  int stage = 0;                  // sagittal stage 0..3 within the half cycle
};

/// Solves the EIPM for p. Throws InputError naming the parameter when p has no solution.
EipmPlan planEipm(const EipmParams& p);

/// The closed-form feasibility margins of the sagittal half cycle (docs/eipm.md, section 3.6):
/// finite and continuous for every finite p, never throws. They are the planner's own rules:
/// planEipm refuses p at the first of them that is not > 0 (the accel margin: > 1e-12 / k_v),
/// computed by the same function (core/plan/eipm.cpp, sagittalRules), so for settings that
/// planEipm accepts and v_oto, s, c_y > 0, planEipm(p) succeeds exactly when every margin is > 0. The two MS margins divide by k_v max(accelDrop, dropFloor): they are
/// the plan's x_MS - x_OIC and x_TO - x_MS wherever accelDrop >= dropFloor, with the same
/// sign everywhere.
struct EipmMargins {
  double hrAfterOto = 0;  // x_hr - x_oto, m
  double oicAfterHr = 0;  // x_oic - x_hr, m
  double accelDrop = 0;   // (a_OIC - a_TO) / k_v = (x_oic - toe) - (x_oto - heel), m
  double msAfterOic = 0;  // x_MS - x_OIC, m
  double msBeforeTo = 0;  // x_TO - x_MS = x_oto + L - x_MS, m
  double minSpeedSq = 0;  // smallest squared forward COG velocity over the half cycle less
                          // (1e-3 v_oto)^2 (slower counts as stopped), m^2/s^2
};
EipmMargins eipmMargins(const EipmParams& p, double dropFloor);

/// Samples the plan at any time t (periodic, advancing one stride 2 L per cycle). No allocation.
EipmSample sampleEipm(const EipmPlan& plan, double t);

/// Time of an event of half cycle `half` (0 right stance, 1 left stance) of the first cycle, s.
double eipmEventTime(const EipmPlan& plan, int half, EipmEvent event);

}  // namespace gaitapp
