#include "plugins/muscles/hill_common.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace gaitapp {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kSignificantReal = 1.4901161193847656e-08;  // SimTK::SignificantReal

std::string num(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}
}  // namespace

FixedWidthPennation::FixedWidthPennation(double l0, double alpha0, double alphaMax)
    : optimalFiberLength(l0), pennationAtOptimal(alpha0), maxPennation(alphaMax) {
  height = l0 * std::sin(alpha0);
  maxSinPennation = std::sin(alphaMax);
  minFiberLength = alphaMax > kSignificantReal ? height / maxSinPennation : 0.01 * l0;
  minFiberLengthAlongTendon = minFiberLength * std::cos(alphaMax);
}

double FixedWidthPennation::fiberLength(double lMT, double lT) const {
  // Fiber projection on the tendon plus the constant height, Pythagoras.
  const double alongTendon = lMT - lT;
  if (alongTendon < minFiberLengthAlongTendon) return minFiberLength;
  return std::sqrt(height * height + alongTendon * alongTendon);
}

double FixedWidthPennation::angle(double lM) const {
  if (!(pennationAtOptimal > kEps)) return 0;
  if (!(lM > minFiberLength)) return maxPennation;
  const double s = height / lM;
  return s < maxSinPennation ? std::asin(s) : maxPennation;
}

double FirstOrderActivation::clamp(double a) const {
  return std::min(1.0, std::max(minActivation, a));
}

double FirstOrderActivation::rate(double excitation, double activation) const {
  const double a = clamp(activation);
  const double u = std::min(1.0, std::max(0.0, excitation));
  const double tau = u > a ? activationTimeConstant * (0.5 + 1.5 * a)
                           : deactivationTimeConstant / (0.5 + 1.5 * a);
  return (u - a) / tau;
}

double PropertyReader::inRange(const std::string& key, double def, double lo, bool loOpen,
                               double hi, bool hiOpen) const {
  const double v = props.getDouble(key, def);
  const bool okLo = loOpen ? v > lo : v >= lo;
  const bool okHi = hiOpen ? v < hi : v <= hi;
  if (!okLo || !okHi)
    throw InputError(props.locOf(key), key + " must be in " + (loOpen ? "(" : "[") + num(lo) +
                                           ", " + num(hi) + (hiOpen ? ")" : "]") + ", got " +
                                           num(v));
  return v;
}

double PropertyReader::positive(const std::string& key, double def) const {
  return inRange(key, def, 0, true, std::numeric_limits<double>::infinity(), false);
}

double PropertyReader::nonNegative(const std::string& key, double def) const {
  return inRange(key, def, 0, false, std::numeric_limits<double>::infinity(), false);
}

HillParameters readHillParameters(const ForceSpec& spec, double minControlDefault) {
  const PropertyReader r{spec.properties};
  HillParameters p;
  p.maxIsometricForce = r.positive("max_isometric_force", 1000);
  p.optimalFiberLength = r.positive("optimal_fiber_length", 0.1);
  p.tendonSlackLength = r.positive("tendon_slack_length", 0.2);
  p.pennationAngleAtOptimal = r.inRange("pennation_angle_at_optimal", 0, 0, false,
                                        kPi / 2 - kSignificantReal, false);
  p.maxContractionVelocity = r.positive("max_contraction_velocity", 10);
  p.defaultActivation = spec.properties.getDouble("default_activation", 0.05);
  p.defaultFiberLength = r.positive("default_fiber_length", 0.1);
  p.minControl = spec.properties.getDouble("min_control", minControlDefault);
  p.maxControl = spec.properties.getDouble("max_control", 1);
  if (p.maxControl < p.minControl)
    throw InputError(spec.properties.locOf("max_control"),
                     "max_control " + num(p.maxControl) + " is below min_control " +
                         num(p.minControl));
  return p;
}

std::vector<ParamDoc> hillParamDocs(const std::string& minControlDefault) {
  const double inf = 1e300;
  return {
      {"max_isometric_force", "maximum isometric fiber force F0", "N", "1000", 0, inf},
      {"optimal_fiber_length", "fiber length l0 at which active force peaks", "m", "0.1", 0, inf},
      {"tendon_slack_length", "tendon length lTs at which tendon force starts", "m", "0.2", 0,
       inf},
      {"pennation_angle_at_optimal", "pennation angle alpha0 at l0 (fixed-width model)", "rad",
       "0", 0, kPi / 2},
      {"max_contraction_velocity", "maximum shortening speed vmax", "l0/s", "10", 0, inf},
      {"min_control", "lower bound of the excitation/activation", "-", minControlDefault, -inf,
       inf},
      {"max_control", "upper bound of the excitation/activation", "-", "1", -inf, inf},
      {"default_activation", "activation state at rest (MuscleAnalysis without a states file)", "-", "0.05", -inf, inf},
      {"default_fiber_length", "fiber length state at rest (MuscleAnalysis without equilibrium)", "m", "0.1", 0, inf},
  };
}

}  // namespace gaitapp
