// Thelen2003Muscle's compliant-tendon state as OpenSim 4.6 computes it for MuscleAnalysis:
// the equilibrium fiber length of computeInitialFiberEquilibrium (initMuscleState: Newton on
// the fiber length, the fiber velocity shared between fiber and tendon by their stiffnesses)
// and the quantities of calcMuscleLengthInfo, calcFiberVelocityInfo and calcMuscleDynamicsInfo
// at a given fiber length. docs/muscles.md, "Fiber state".
#include <SimTKcommon.h>
#include <algorithm>
#include <cmath>
#include <limits>

#include "plugins/muscles/thelen2003_muscle.h"

namespace gaitapp {

namespace {
constexpr double kSqrtEps = 1.4901161193847656e-08;          // SimTK::SqrtEps
double signOf(double x) { return x > 0 ? 1 : x < 0 ? -1 : 0; }
}  // namespace

double Thelen2003Muscle::dActiveForceLength(double lceN) const {
  const double t1 = lceN - 1, t2 = 1 / th_.kShapeActive;
  return -2 * t1 * t2 * std::exp(-t1 * t1 * t2);
}

double Thelen2003Muscle::dPassiveForceLength(double lceN) const {
  if (!(lceN > 1)) return 0;
  const double k = th_.kShapePassive, t1 = 1 / th_.fiberStrainAtF0;
  return k * t1 * std::exp(k * (lceN - 1) * t1) / (std::exp(k) - 1);
}

double Thelen2003Muscle::dTendonForceLength(double ltN) const {
  const double x = ltN - 1, e0 = th_.tendonStrainAtF0;
  const double kToe = 3, fToe = 0.33, e3 = std::exp(3.0);
  const double eToe = 99 * e0 * e3 / (166 * e3 - 67);
  if (x > eToe) return 0.67 / (e0 - eToe);
  if (x > 0) return fToe / (std::exp(kToe) - 1) * (kToe / eToe) * std::exp(kToe * x / eToe);
  return 0;
}

double Thelen2003Muscle::equilibriumFiberLength(double ml, double dml, double activation) const {
  const double ma = activation;
  const double tsl = hill_.tendonSlackLength, ofl = hill_.optimalFiberLength, fiso = hill_.maxIsometricForce;
  const double vmax = hill_.maxContractionVelocity, vol = ofl * std::sin(hill_.pennationAngleAtOptimal);
  const double tol = std::max(1e-8 * fiso, SimTK::SignificantReal * 10);  // N, as OpenSim
  const int maxIter = 20;
  double tl = tsl * 1.01, lce = pennation_.fiberLength(ml, tl), phi = 0, cosphi = 1;
  double tlN = tl / tsl, lceN = lce / ofl, fse = 0, fal = 0, fpe = 0, fv = 0;
  double Fm = 0, ferr = std::numeric_limits<double>::max();
  double dFmAT_dlce = 0, dFmAT_dlceAT = 0, dFt_d_lce = 0, dFt_d_tl = 0;
  auto position = [&] {
    phi = pennation_.angle(lce);
    cosphi = std::cos(phi);
    tl = ml - lce * cosphi;
    lceN = lce / ofl;
    tlN = tl / tsl;
  };
  auto multipliers = [&] {
    fse = tendonForceLength(tlN);
    fal = activeForceLength(lceN);
    fpe = passiveForceLength(lceN);
  };
  auto forceError = [&] {
    Fm = (ma * fal * fv + fpe) * fiso;
    ferr = Fm * cosphi - fse * fiso;
  };
  // Partial derivatives of the fiber force along the tendon and of the tendon force.
  auto partials = [&] {
    const double dFm_dlce = ((ma * fv) * dActiveForceLength(lceN) + dPassiveForceLength(lceN)) * fiso / ofl;
    const double h2 = vol * vol, l2 = lce * lce;
    const double dcosphi_dlce = h2 / (l2 * lce * std::pow(1 - h2 / l2, 0.5));
    dFmAT_dlce = dFm_dlce * cosphi + Fm * dcosphi_dlce;
    dFmAT_dlceAT = dFmAT_dlce * cosphi;
    dFt_d_tl = dTendonForceLength(tl / tsl) * fiso / tsl;
    const double s = vol / lce;
    const double dphi_dlce = -vol / (lce * lce * std::pow(1 - s * s, 0.5));
    const double dtl_dlce = -std::cos(phi) + lce * std::sin(phi) * dphi_dlce;
    dFt_d_lce = dTendonForceLength(tlN) * dtl_dlce * fiso / tsl;
  };
  // The musculotendon speed shared by fiber and tendon as their stiffnesses in series.
  auto velocity = [&] {
    double dtl = dml;
    if (std::abs(dFmAT_dlceAT + dFt_d_tl) > SimTK::SignificantReal && tl > tsl)
      dtl = dFmAT_dlceAT / (dFmAT_dlceAT + dFt_d_tl) * dml;
    const double dlceN = (dml - dtl) * cosphi / (vmax * ofl);
    fv = forceVelocity(ma, fal, dlceN, tol);
  };
  try {
    position();
    multipliers();
    fv = 1;
    partials();
    velocity();
    forceError();
    partials();
    double ferrPrev = ferr, lcePrev = lce;
    for (int iter = 0; std::abs(ferr) > tol && iter < maxIter; ++iter) {
      const double dferr_dlce = dFmAT_dlce - dFt_d_lce;
      // Newton step on the fiber length, halved until the error decreases.
      for (double h = 1; std::abs(ferr) >= std::abs(ferrPrev);) {
        const double step = -h * ferrPrev / dferr_dlce;
        if (std::abs(step) > SimTK::SignificantReal) {
          lce = lcePrev + step;
        } else {
          lce = lcePrev - signOf(step) * kSqrtEps;
          h = 0;
        }
        lce = std::max(lce, pennation_.minFiberLength);
        position();
        multipliers();
        forceError();
        if (h <= kSqrtEps) break;
        h *= 0.5;
      }
      ferrPrev = ferr;
      lcePrev = lce;
      partials();
      velocity();
    }
  } catch (const NumericalError&) {
    return std::numeric_limits<double>::quiet_NaN();  // OpenSim: MuscleCannotEquilibrate
  }
  if (std::abs(ferr) < tol) return lce;
  if (lce <= pennation_.minFiberLength) return pennation_.minFiberLength;
  return std::numeric_limits<double>::quiet_NaN();
}

FiberState Thelen2003Muscle::fiberState(double ml, double dml, double activation, double fiberLength) const {
  FiberState s;
  const double ofl = hill_.optimalFiberLength, fiso = hill_.maxIsometricForce, tsl = hill_.tendonSlackLength;
  // Length info.
  const double lce = std::max(fiberLength, pennation_.minFiberLength);
  const double phi = pennation_.angle(lce), cosphi = std::cos(phi), sinphi = std::sin(phi);
  s.fiberLength = lce;
  s.normFiberLength = lce / ofl;
  s.pennationAngle = phi;
  s.tendonLength = ml - lce * cosphi;
  const double fal = activeForceLength(s.normFiberLength), fpe = passiveForceLength(s.normFiberLength);
  // Velocity info: the fiber velocity that balances the tendon force.
  const double a = activation_.clamp(activation);
  const double fse = tendonForceLength(s.tendonLength / tsl);
  const double afalfv = fse / cosphi - fpe;
  double fv = afalfv / (a * fal);
  double dlceN = normFiberVelocity(a, fal, afalfv);
  double dlce = dlceN * hill_.maxContractionVelocity * ofl;
  double dphidt = -(dlce / lce) * std::tan(phi);
  double dlceAT = dlce * cosphi - lce * sinphi * dphidt;
  double dtl = dml - dlceAT;
  const bool clamped = fiberLength <= pennation_.minFiberLength && dlceN <= 0;
  if (clamped) dlce = dlceAT = dlceN = dphidt = 0, dtl = dml, fv = 1;
  s.fiberVelocity = dlce;
  s.normFiberVelocity = dlceN;
  s.pennationAngularVelocity = dphidt;
  // Dynamics info.
  if (!clamped) {
    s.activeFiberForce = a * fal * fv * fiso;
    s.fiberForce = (a * fal * fv + fpe) * fiso;
  }
  s.passiveFiberForce = fpe * fiso;
  s.tendonForce = fse * fiso;
  s.activeFiberForceAlongTendon = s.activeFiberForce * cosphi;
  s.passiveFiberForceAlongTendon = s.passiveFiberForce * cosphi;
  s.fiberActivePower = -s.activeFiberForce * dlce;
  s.fiberPassivePower = -s.passiveFiberForce * dlce;
  s.tendonPower = -s.tendonForce * dtl;
  s.musclePower = -s.tendonForce * dml;
  return s;
}

}  // namespace gaitapp
