#include "plugins/muscles/thelen2003_muscle.h"

#include <SimTKcommon.h>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace gaitapp {

namespace {
const double kDefaultMaxPennation = std::acos(0.1);
}  // namespace

Thelen2003Muscle::Thelen2003Muscle(const ForceSpec& spec) {
  const PropertyReader r{spec.properties};
  const double inf = std::numeric_limits<double>::infinity();
  // Activation first: min_control defaults to minimum_activation.
  activation_.activationTimeConstant = r.positive("activation_time_constant", 0.015);
  activation_.deactivationTimeConstant = r.positive("deactivation_time_constant", 0.050);
  activation_.minActivation = r.inRange("minimum_activation", 0.01, 0.01, false, 1, true);
  hill_ = readHillParameters(spec, activation_.minActivation);
  th_.tendonStrainAtF0 = r.positive("FmaxTendonStrain", 0.04);
  th_.fiberStrainAtF0 = r.positive("FmaxMuscleStrain", 0.6);
  th_.kShapeActive = r.positive("KshapeActive", 0.45);
  th_.kShapePassive = r.positive("KshapePassive", 5.0);
  th_.af = r.positive("Af", 0.25);
  th_.flen = r.inRange("Flen", 1.4, 1, true, inf, false);
  th_.fvExtrapThreshold =
      r.inRange("fv_linear_extrap_threshold", 0.95, 1 / th_.flen, true, inf, false);
  const double maxPen =
      r.inRange("maximum_pennation_angle", kDefaultMaxPennation, 0, false, M_PI / 2, false);
  pennation_ = FixedWidthPennation(hill_.optimalFiberLength, hill_.pennationAngleAtOptimal,
                                   maxPen);
}

double Thelen2003Muscle::activeForceLength(double lceN) const {
  return std::exp(-(lceN - 1) * (lceN - 1) / th_.kShapeActive);
}

double Thelen2003Muscle::passiveForceLength(double lceN) const {
  if (!(lceN > 1)) return 0;
  const double k = th_.kShapePassive;
  return (std::exp(k * (lceN - 1) / th_.fiberStrainAtF0) - 1) / (std::exp(k) - 1);
}

double Thelen2003Muscle::tendonForceLength(double ltN) const {
  // Exponential toe up to eToe (force FToe), then linear; continuous in value and slope.
  const double x = ltN - 1, e0 = th_.tendonStrainAtF0;
  const double kToe = 3, fToe = 0.33, e3 = std::exp(3.0);
  const double eToe = 99 * e0 * e3 / (166 * e3 - 67);
  const double kLin = 0.67 / (e0 - eToe);
  if (x > eToe) return kLin * (x - eToe) + fToe;
  if (x > 0) return fToe / (std::exp(kToe) - 1) * (std::exp(kToe * x / eToe) - 1);
  return 0;
}

// Thelen 2003 eq. 6-7 (dlceN as a function of the active force a*fal*fv), with OpenSim's
// linear extrapolation below 0 and above fvExtrapThreshold * Flen * a * fal.
double Thelen2003Muscle::normFiberVelocity(double a, double fal, double fm) const {
  const double afl = a * fal, flen = th_.flen, af = th_.af;
  const double fmAsyE = afl * flen * th_.fvExtrapThreshold;
  const double scale = 0.25 + 0.75 * a;
  auto b = [&](double f) {
    return f <= afl ? afl + f / af : (2 + 2 / af) * (afl * flen - f) / (flen - 1);
  };
  if (fm > 0 && fm < fmAsyE) return scale * (fm - afl) / b(fm);
  const double fm0 = fm <= 0 ? 0 : fmAsyE;
  return scale * (fm0 - afl) / b(fm0) + dNormFiberVelocity(a, fal, fm0) * (fm - fm0);
}

double Thelen2003Muscle::dNormFiberVelocity(double a, double fal, double fm) const {
  const double afl = a * fal, flen = th_.flen, af = th_.af;
  const double fmAsyE = afl * flen * th_.fvExtrapThreshold;
  const double scale = 0.25 + 0.75 * a;
  // Outside the valid region the slope is frozen at the region's edge.
  double f = fm;
  if (!(fm > 0 && fm < fmAsyE)) f = fm <= 0 ? 0 : fmAsyE;
  double b, db;
  if (f <= afl) {
    b = afl + f / af;
    db = 1 / af;
  } else {
    b = (2 + 2 / af) * (afl * flen - f) / (flen - 1);
    db = -(2 + 2 / af) / (flen - 1);
  }
  return scale / b - scale * (f - afl) / (b * b) * db;
}

// OpenSim's calcfvInv: Newton on the active force from fv = 1 (tolerance on dlceN,
// the last step applied after the check), so results match OpenSim's to rounding.
double Thelen2003Muscle::forceVelocity(double a, double fal, double dlceN, double tolerance) const {
  double fm = a * fal, err = 1;
  for (int iter = 0; std::abs(err) >= tolerance && iter < 100; ++iter) {
    err = normFiberVelocity(a, fal, fm) - dlceN;
    const double d = dNormFiberVelocity(a, fal, fm);
    if (std::abs(d) > SimTK::SignificantReal) fm -= err / d;
  }
  if (!(std::abs(err) < tolerance))
    throw NumericalError("muscle forces", 0, "Thelen2003Muscle force-velocity",
                         "Newton solve did not converge");
  return std::max(0.0, fm / (a * fal));
}

RigidTendonForce Thelen2003Muscle::rigidTendonForce(double lMT, double vMT) const {
  RigidTendonForce out;
  // Rigid tendon: the fiber takes up lMT - lTs along the tendon and all of vMT.
  const double lce = pennation_.fiberLength(lMT, hill_.tendonSlackLength);
  const double phi = pennation_.angle(lce);
  out.fiberLength = lce;
  out.cosPennation = std::cos(phi);
  out.fiberVelocity = vMT * out.cosPennation;
  if (!(lce > pennation_.minFiberLength)) return out;
  const double l0 = hill_.optimalFiberLength, f0 = hill_.maxIsometricForce;
  const double lceN = lce / l0;
  const double dlceN = out.fiberVelocity / (l0 * hill_.maxContractionVelocity);
  const double a = activation_.clamp(1.0);
  const double fal = activeForceLength(lceN);
  out.activeMax = f0 * a * fal * forceVelocity(a, fal, dlceN) * out.cosPennation;
  out.passive = f0 * passiveForceLength(lceN) * out.cosPennation;
  return out;
}

double Thelen2003Muscle::activationRate(double excitation, double activation) const {
  return activation_.rate(excitation, activation);
}

double Thelen2003Muscle::tendonForce(double lMT, double fiberLength) const {
  const double lce = std::max(pennation_.minFiberLength, fiberLength);
  const double lT = lMT - lce * std::cos(pennation_.angle(lce));
  return hill_.maxIsometricForce * tendonForceLength(lT / hill_.tendonSlackLength);
}

// OpenSim's calcFiberVelocityInfo: invert the force-velocity relation at the active force
// that balances the tendon, fse / cos(alpha) - fpe.
double Thelen2003Muscle::fiberVelocity(double lMT, double /*vMT*/, double activation,
                                       double fiberLength) const {
  const double lce = std::max(pennation_.minFiberLength, fiberLength);
  const double l0 = hill_.optimalFiberLength;
  const double lceN = lce / l0;
  const double cosPhi = std::cos(pennation_.angle(lce));
  const double fse = tendonForceLength((lMT - lce * cosPhi) / hill_.tendonSlackLength);
  const double a = activation_.clamp(activation);
  const double aFalFv = fse / cosPhi - passiveForceLength(lceN);
  const double dlceN = normFiberVelocity(a, activeForceLength(lceN), aFalFv);
  // A fiber held at its minimum length cannot shorten further.
  if (fiberLength <= pennation_.minFiberLength && dlceN <= 0) return 0;
  return dlceN * hill_.maxContractionVelocity * l0;
}

void registerThelen2003Muscle(Registry& registry) {
  const double inf = 1e300;
  PluginInfo info;
  info.name = "Thelen2003Muscle";
  info.summary = "Thelen (2003) Hill-type muscle as implemented in OpenSim 4.6";
  info.params = hillParamDocs("minimum_activation");
  const std::vector<ParamDoc> own = {
      {"FmaxTendonStrain", "tendon strain at F0", "-", "0.04", 0, inf},
      {"FmaxMuscleStrain", "passive fiber strain at F0", "-", "0.6", 0, inf},
      {"KshapeActive", "width of the Gaussian active force-length curve", "-", "0.45", 0, inf},
      {"KshapePassive", "exponential shape factor of the passive curve", "-", "5", 0, inf},
      {"Af", "force-velocity shape factor", "-", "0.25", 0, inf},
      {"Flen", "maximum normalized lengthening force", "-", "1.4", 1, inf},
      {"fv_linear_extrap_threshold", "fraction of Flen above which fv is extrapolated", "-",
       "0.95", 0, inf},
      {"maximum_pennation_angle", "pennation angle at the minimum fiber length", "rad",
       "acos(0.1)", 0, M_PI / 2},
      {"activation_time_constant", "activation time constant tA", "s", "0.015", 0, inf},
      {"deactivation_time_constant", "deactivation time constant tD", "s", "0.05", 0, inf},
      {"minimum_activation", "lower bound of activation", "-", "0.01", 0.01, 1},
  };
  info.params.insert(info.params.end(), own.begin(), own.end());
  registry.muscles.add(info, [](const ForceSpec& spec) -> std::unique_ptr<MuscleModel> {
    return std::make_unique<Thelen2003Muscle>(spec);
  });
}

}  // namespace gaitapp
