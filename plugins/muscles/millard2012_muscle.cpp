#include "plugins/muscles/millard2012_muscle.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace gaitapp {

namespace {
constexpr double kSignificantReal = 1.4901161193847656e-08;  // SimTK::SignificantReal
constexpr double kSqrtEps = 1.4901161193847656e-08;          // SimTK::SqrtEps
constexpr double kMinDamping = 0.001;  // below this OpenSim switches to the undamped model
}  // namespace

Millard2012Muscle::Millard2012Muscle(const ForceSpec& spec) {
  const PropertyMap& p = spec.properties;
  const PropertyReader r{p};
  const double inf = std::numeric_limits<double>::infinity();
  // Activation dynamics and the Muscle base properties.
  activation_.activationTimeConstant = r.positive("activation_time_constant", 0.010);
  activation_.deactivationTimeConstant = r.positive("deactivation_time_constant", 0.040);
  activation_.minActivation = r.inRange("minimum_activation", 0.01, 0, false, 1, true);
  useActivationDynamics_ = !p.getBool("ignore_activation_dynamics", false);
  const bool rigidTendon = p.getBool("ignore_tendon_compliance", false);
  rigidTendon_ = rigidTendon;
  hill_ = readHillParameters(spec, activation_.minActivation);
  damping_ = r.nonNegative("fiber_damping", 0.1);
  if (damping_ < kMinDamping) damping_ = 0;
  const double maxPen = r.inRange("maximum_pennation_angle", std::acos(0.1), 0, false,
                                  M_PI / 2, false);
  pennation_ = FixedWidthPennation(hill_.optimalFiberLength, hill_.pennationAngleAtOptimal,
                                   maxPen);

  // Curve parameters (OpenSim 4.6 defaults).
  const std::string A = "ActiveForceLengthCurve.", V = "ForceVelocityCurve.";
  const std::string P = "FiberForceLengthCurve.", T = "TendonForceLengthCurve.";
  const double lMin = r.nonNegative(A + "min_norm_active_fiber_length", 0.4441);
  const double lTrans = r.inRange(A + "transition_norm_fiber_length", 0.73, lMin, true, 1, true);
  const double lMax = r.inRange(A + "max_norm_active_fiber_length", 1.8123, 1, true, inf, false);
  const double shallow = r.nonNegative(A + "shallow_ascending_slope", 0.8616);
  double falMin = r.inRange(A + "minimum_value", 0.1, 0, false, 1, true);
  double conAt = r.inRange(V + "concentric_slope_at_vmax", 0, 0, false, 1, true);
  const double conNear = r.inRange(V + "concentric_slope_near_vmax", 0.25, kSqrtEps, false, 1, false);
  const double iso = r.inRange(V + "isometric_slope", 5, 1, true, inf, false);
  double eccAt = r.nonNegative(V + "eccentric_slope_at_vmax", 0);
  const double eccNear = r.inRange(V + "eccentric_slope_near_vmax", 0.15, kSqrtEps, false, inf, false);
  const double fmaxE = r.inRange(V + "max_eccentric_velocity_force_multiplier", 1.4, 1, true, inf, false);
  const double conCurv = r.inRange(V + "concentric_curviness", 0.6, 0, false, 1, false);
  const double eccCurv = r.inRange(V + "eccentric_curviness", 0.9, 0, false, 1, false);
  if (eccNear >= fmaxE - 1)
    throw InputError(p.locOf(V + "eccentric_slope_near_vmax"),
                     "eccentric_slope_near_vmax must be below max_eccentric_velocity_force_multiplier - 1");

  // OpenSim's adjustments: the undamped elastic-tendon model needs fal >= 0.1 and finite
  // end slopes of fv; otherwise the damped form sets fal_min = 0 and the end slopes to 0.
  if (!rigidTendon && damping_ == 0) {
    falMin = std::max(falMin, 0.1);
    conAt = std::max(conAt, 0.5 * conNear);
    eccAt = std::max(eccAt, 0.5 * eccNear);
  } else {
    falMin = 0;
    conAt = 0;
    eccAt = 0;
  }
  fal_ = makeActiveForceLengthCurve(lMin, lTrans, lMax, shallow, falMin);
  fv_ = makeForceVelocityCurve(conAt, conNear, iso, eccAt, eccNear, fmaxE, conCurv, eccCurv);
  fvInv_ = makeForceVelocityCurve(0.5 * conNear, conNear, iso, 0.5 * eccNear, eccNear, fmaxE,
                                  conCurv, eccCurv)
               .inverse();

  // Passive fiber curve; the optional properties are all given or all defaulted.
  const double e0 = r.inRange(P + "strain_at_zero_force", 0, -1, true, inf, false);
  const double e1 = r.inRange(P + "strain_at_one_norm_force", 0.7, e0, true, inf, false);
  const int fpeGiven = p.has(P + "stiffness_at_low_force") + p.has(P + "stiffness_at_one_norm_force") +
                       p.has(P + "curviness");
  if (fpeGiven != 0 && fpeGiven != 3)
    throw InputError(p.loc, "FiberForceLengthCurve: stiffness_at_low_force, "
                            "stiffness_at_one_norm_force and curviness must all be given or all be absent");
  const double kIsoP = r.inRange(P + "stiffness_at_one_norm_force", 2 / (e1 - e0), 1 / (e1 - e0), true, inf, false);
  const double kLowP = r.inRange(P + "stiffness_at_low_force", 0.2, 0, true, 1 / (e1 - e0), true);
  const double cP = r.inRange(P + "curviness", 0.75, 0, false, 1, false);
  fpe_ = makeFiberForceLengthCurve(e0, e1, kLowP, kIsoP, cP);

  // Tendon curve; same all-or-none rule for its optional properties.
  const double eT = r.positive(T + "strain_at_one_norm_force", 0.049);
  const int fseGiven = p.has(T + "stiffness_at_one_norm_force") + p.has(T + "norm_force_at_toe_end") +
                       p.has(T + "curviness");
  if (fseGiven != 0 && fseGiven != 3)
    throw InputError(p.loc, "TendonForceLengthCurve: stiffness_at_one_norm_force, "
                            "norm_force_at_toe_end and curviness must all be given or all be absent");
  const double kT = r.inRange(T + "stiffness_at_one_norm_force", 1.375 / eT, 1 / eT, true, inf, false);
  const double fToe = r.inRange(T + "norm_force_at_toe_end", 2.0 / 3.0, 0, true, 1, true);
  const double cT = r.inRange(T + "curviness", 0.5, 0, false, 1, false);
  fse_ = makeTendonForceLengthCurve(eT, kT, fToe, cT);

  minFiberLength_ = std::max(kSignificantReal,
                             std::max(lMin * hill_.optimalFiberLength, pennation_.minFiberLength));
}

// OpenSim's calcInextensibleTendonActiveFiberForce + calcActiveFiberForceAlongTendon.
// OpenSim 4.6 evaluates the pennation angle there at the *normalized* fiber length
// (calcPennationAngle(lceN)); we do the same so that activeMax matches OpenSim.
RigidTendonForce Millard2012Muscle::rigidTendonForce(double lMT, double vMT) const {
  RigidTendonForce out;
  const double l0 = hill_.optimalFiberLength, f0 = hill_.maxIsometricForce;
  const double lce = pennation_.fiberLength(lMT, hill_.tendonSlackLength);
  const double phi = pennation_.angle(lce);
  out.cosPennation = std::cos(phi);
  out.fiberVelocity = vMT * out.cosPennation;
  out.fiberLength = std::max(lce, minFiberLength_);
  // Passive elastic force at the (clamped) rigid-tendon fiber length.
  out.passive = f0 * fpe_.value(out.fiberLength / l0) * out.cosPennation;
  if (lce <= minFiberLength_) return out;
  const double lceN = lce / l0;
  const double dlceN = out.fiberVelocity / (l0 * hill_.maxContractionVelocity);
  const double a = activation_.clamp(1.0);
  const double cosPhiN = std::cos(pennation_.angle(lceN));
  out.activeMax = f0 * a * fal_.value(lceN) * fv_.value(dlceN) * cosPhiN;
  return out;
}

double Millard2012Muscle::activationRate(double excitation, double activation) const {
  if (!useActivationDynamics_) return 0;
  return activation_.rate(excitation, activation);
}

double Millard2012Muscle::tendonForce(double lMT, double fiberLength) const {
  const double lce = std::max(fiberLength, minFiberLength_);
  const double lT = lMT - lce * std::cos(pennation_.angle(lce));
  return hill_.maxIsometricForce * fse_.value(lT / hill_.tendonSlackLength);
}

double Millard2012Muscle::fiberVelocity(double lMT, double /*vMT*/, double activation,
                                        double fiberLength) const {
  const double l0 = hill_.optimalFiberLength, f0 = hill_.maxIsometricForce;
  const double lce = std::max(fiberLength, minFiberLength_);
  const double lceN = lce / l0;
  const double cosPhi = std::cos(pennation_.angle(lce));
  const double fse = fse_.value((lMT - lce * cosPhi) / hill_.tendonSlackLength);
  const double fal = fal_.value(lceN), fpe = fpe_.value(lceN);
  const double a = activation_.clamp(activation);
  double dlceN;
  if (damping_ == 0) {
    // Undamped: fv from the equilibrium, then the inverse force-velocity curve (eq. 6).
    dlceN = fvInv_.value((fse / cosPhi - fpe) / (a * fal));
  } else {
    // Damped (eq. 8): Newton on F0 (a fal fv(v) + fpe + beta v) cos(phi) = F0 fse.
    const double tol = std::max(1e-10 * f0, 100 * kSignificantReal);
    double fvGuess = (fse / std::max(cosPhi, 0.01) - fpe) / (std::max(a, 0.01) * std::max(fal, 0.01));
    dlceN = std::min(1.0, std::max(-1.0, fvInv_.value(fvGuess)));
    double err = 1e10;
    for (int iter = 0; std::abs(err) > tol && iter < 20; ++iter) {
      err = f0 * (a * fal * fv_.value(dlceN) + fpe + damping_ * dlceN) * cosPhi - fse * f0;
      const double derr = f0 * (a * fal * fv_.derivative(dlceN) + damping_) * cosPhi;
      if (std::abs(err) > tol && std::abs(derr) > kSignificantReal) dlceN -= err / derr;
    }
    if (!(std::abs(err) <= tol))
      throw NumericalError("muscle dynamics", 0, "Millard2012 fiber velocity",
                           "damped equilibrium Newton solve did not converge");
  }
  const double dlce = dlceN * hill_.maxContractionVelocity * l0;
  // A fiber at its lower bound may not shorten.
  if ((fiberLength <= minFiberLength_ && dlce <= 0) || fiberLength < minFiberLength_) return 0;
  return dlce;
}

void registerMillard2012Muscle(Registry& registry) {
  const double inf = 1e300;
  PluginInfo info;
  info.name = "Millard2012EquilibriumMuscle";
  info.summary = "Millard et al. (2013) equilibrium muscle as implemented in OpenSim 4.6";
  info.params = hillParamDocs("minimum_activation");
  const std::vector<ParamDoc> own = {
      {"fiber_damping", "fiber damping beta (below 0.001: undamped model)", "-", "0.1", 0, inf},
      {"ignore_tendon_compliance", "rigid tendon (affects the curve adjustments)", "bool", "false", 0, 1},
      {"ignore_activation_dynamics", "activation equals excitation", "bool", "false", 0, 1},
      {"maximum_pennation_angle", "pennation angle at the minimum fiber length", "rad", "acos(0.1)", 0, M_PI / 2},
      {"activation_time_constant", "activation time constant tA", "s", "0.01", 0, inf},
      {"deactivation_time_constant", "deactivation time constant tD", "s", "0.04", 0, inf},
      {"minimum_activation", "lower bound of activation", "-", "0.01", 0, 1},
      {"ActiveForceLengthCurve.min_norm_active_fiber_length", "fiber length where active force vanishes", "l0", "0.4441", 0, inf},
      {"ActiveForceLengthCurve.transition_norm_fiber_length", "end of the steep ascending limb", "l0", "0.73", 0, 1},
      {"ActiveForceLengthCurve.max_norm_active_fiber_length", "end of the descending limb", "l0", "1.8123", 1, inf},
      {"ActiveForceLengthCurve.shallow_ascending_slope", "slope of the shallow ascending limb", "-", "0.8616", 0, inf},
      {"ActiveForceLengthCurve.minimum_value", "floor of the curve (0 in the damped model)", "-", "0.1", 0, 1},
      {"ForceVelocityCurve.concentric_slope_at_vmax", "slope at v = -vmax (0 in the damped model)", "-", "0", 0, 1},
      {"ForceVelocityCurve.concentric_slope_near_vmax", "slope at v = -0.9 vmax", "-", "0.25", 0, 1},
      {"ForceVelocityCurve.isometric_slope", "slope at v = 0", "-", "5", 1, inf},
      {"ForceVelocityCurve.eccentric_slope_at_vmax", "slope at v = vmax (0 in the damped model)", "-", "0", 0, inf},
      {"ForceVelocityCurve.eccentric_slope_near_vmax", "slope at v = 0.9 vmax", "-", "0.15", 0, inf},
      {"ForceVelocityCurve.max_eccentric_velocity_force_multiplier", "fv at v = vmax", "-", "1.4", 1, inf},
      {"ForceVelocityCurve.concentric_curviness", "shape of the concentric corners", "-", "0.6", 0, 1},
      {"ForceVelocityCurve.eccentric_curviness", "shape of the eccentric corners", "-", "0.9", 0, 1},
      {"FiberForceLengthCurve.strain_at_zero_force", "fiber strain where passive force starts", "-", "0", -1, inf},
      {"FiberForceLengthCurve.strain_at_one_norm_force", "fiber strain at passive force F0", "-", "0.7", 0, inf},
      {"FiberForceLengthCurve.stiffness_at_low_force", "normalized stiffness near slack", "-", "0.2", 0, inf},
      {"FiberForceLengthCurve.stiffness_at_one_norm_force", "normalized stiffness at F0", "-", "2/(e1-e0)", 0, inf},
      {"FiberForceLengthCurve.curviness", "shape of the corners", "-", "0.75", 0, 1},
      {"TendonForceLengthCurve.strain_at_one_norm_force", "tendon strain at F0", "-", "0.049", 0, inf},
      {"TendonForceLengthCurve.stiffness_at_one_norm_force", "normalized stiffness at F0", "-", "1.375/strain", 0, inf},
      {"TendonForceLengthCurve.norm_force_at_toe_end", "force at the end of the toe region", "-", "2/3", 0, 1},
      {"TendonForceLengthCurve.curviness", "shape of the toe region", "-", "0.5", 0, 1},
  };
  info.params.insert(info.params.end(), own.begin(), own.end());
  registry.muscles.add(info, [](const ForceSpec& spec) -> std::unique_ptr<MuscleModel> {
    return std::make_unique<Millard2012Muscle>(spec);
  });
}

}  // namespace gaitapp
