// Millard2012EquilibriumMuscle in fiber-tendon equilibrium at a given activation, for static
// optimization with compliant tendons. Derivation: docs/static_optimization.md, "Compliant
// tendons". In units of F0, with lN = lM/l0, the fixed-width pennation cos(phi(lM)) and the
// tendon length lT = lMT - lM cos(phi):
//   r(lM; a) = (a fal(lN) fv(vN) + fpe(lN) + beta vN) cos(phi) - fse(lT/lTs) = 0,
// vN the rigid-tendon fiber velocity (held fixed), F = F0 fse(lT/lTs) and
// dF/da = dF/dlM * dlM/da = dF/dlM * (-(dr/da) / (dr/dlM)).
#include <cmath>

#include "core/common/error.h"
#include "plugins/muscles/millard2012_muscle.h"

namespace gaitapp {

double Millard2012Muscle::rigidTendonNormFiberVelocity(double lMT, double vMT) const {
  // OpenSim's rigid-tendon estimate (as in rigidTendonForce): vM = vMT cos(phi(lM_rigid)).
  const double lRigid = pennation_.fiberLength(lMT, hill_.tendonSlackLength);
  return vMT * std::cos(pennation_.angle(lRigid)) / (hill_.optimalFiberLength * hill_.maxContractionVelocity);
}

Millard2012Muscle::EquilibriumTerms Millard2012Muscle::equilibriumTerms(double lMT, double vN, double a,
                                                                        double lM) const {
  const double l0 = hill_.optimalFiberLength, lTs = hill_.tendonSlackLength, h = pennation_.height;
  EquilibriumTerms t;
  const double lN = lM / l0;
  const double phi = pennation_.angle(lM);
  const double cosPhi = std::cos(phi);
  // d(cos phi)/dlM = sin^2(phi) / (lM cos(phi)) and dlT/dlM = -1/cos(phi) while
  // sin(phi) = h/lM; at the pennation limit phi is held, so dlT/dlM = -cos(phi).
  const bool penLimited = !(phi < pennation_.maxPennation) && h > 0;
  const double dCos = (h > 0 && !penLimited) ? (1 - cosPhi * cosPhi) / (lM * cosPhi) : 0;
  const double dlTdl = penLimited ? -cosPhi : -1 / cosPhi;
  const double fv = fv_.value(vN);
  const double fal = fal_.value(lN), fpe = fpe_.value(lN);
  const double tN = (lMT - lM * cosPhi) / lTs;
  const double fiber = a * fal * fv + fpe + damping_ * vN;
  t.f = fse_.value(tN);
  t.dfdl = fse_.derivative(tN) * dlTdl / lTs;
  t.r = fiber * cosPhi - t.f;
  t.drdl = (a * fal_.derivative(lN) * fv + fpe_.derivative(lN)) / l0 * cosPhi + fiber * dCos - t.dfdl;
  t.drda = fal * fv * cosPhi;
  return t;
}

Millard2012Muscle::FiberTendonForces Millard2012Muscle::fiberTendonForces(double lMT, double vMT, double activation,
                                                                          double fiberLength) const {
  const EquilibriumTerms t = equilibriumTerms(lMT, rigidTendonNormFiberVelocity(lMT, vMT), activation, fiberLength);
  const double f0 = hill_.maxIsometricForce;
  return {f0 * (t.r + t.f), f0 * t.f};
}

TendonEquilibrium Millard2012Muscle::tendonEquilibrium(double lMT, double vMT, double activation,
                                                       double fiberLengthGuess) const {
  const double l0 = hill_.optimalFiberLength, f0 = hill_.maxIsometricForce, lTs = hill_.tendonSlackLength;
  const double h = pennation_.height;
  // The activation as given (not clamped to minimum_activation): SO bounds it by
  // min_control..max_control, as with rigid tendons, and F(a) stays smooth in a.
  const double a = activation;
  const double vN = rigidTendonNormFiberVelocity(lMT, vMT);
  auto terms = [&](double lM) { return equilibriumTerms(lMT, vN, a, lM); };

  TendonEquilibrium out;
  out.fiberVelocity = vN * l0 * hill_.maxContractionVelocity;
  double lo = minFiberLength_;
  EquilibriumTerms t = terms(lo);
  if (t.r >= 0) {
    // Even at its shortest the fiber pulls harder than the tendon: it sits at its bound.
    out.atMinFiberLength = true;
    out.fiberLength = lo;
    out.force = f0 * t.f;
    out.residual = f0 * t.r;
    return out;
  }
  // Upper end: the fiber length at which the tendon is slack (r >= 0 there unless the
  // damping pushes); widened until r changes sign.
  const double slackAlong = lMT - lTs;
  double hi = std::max(lo, std::sqrt(h * h + std::max(slackAlong, 0.0) * std::max(slackAlong, 0.0)));
  for (int k = 0; terms(hi).r <= 0; ++k) {
    if (k == 60)
      throw NumericalError("compliant-tendon equilibrium", 0, typeName(),
                           "no fiber length balances the tendon (lMT = " + std::to_string(lMT) + " m)");
    hi = lo + 2 * (hi - lo) + 0.1 * l0;
  }
  // Safeguarded Newton: r(lo) < 0 < r(hi) throughout; a Newton step leaving the bracket is
  // replaced by bisection.
  double l = (fiberLengthGuess > lo && fiberLengthGuess < hi) ? fiberLengthGuess : 0.5 * (lo + hi);
  constexpr double kTol = 1e-14;  // |r| in F0
  int it = 0;
  for (; it < 200; ++it) {
    t = terms(l);
    if (std::abs(t.r) <= kTol) break;
    (t.r < 0 ? lo : hi) = l;
    if (hi - lo <= 1e-15 * hi) break;
    double next = t.drdl > 0 ? l - t.r / t.drdl : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    l = next;
  }
  out.iterations = it;
  out.fiberLength = l;
  out.force = f0 * t.f;
  out.residual = f0 * t.r;
  out.dForceDa = t.drdl != 0 ? f0 * t.dfdl * (-t.drda / t.drdl) : 0;
  return out;
}

}  // namespace gaitapp
