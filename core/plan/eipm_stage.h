#pragma once
// One stage of the Enhanced Inverted Pendulum Model (docs/eipm.md, section 2): the COG obeys
// the linear ODE x'' = k x + e on [t0, t0 + duration], with k = g c / H of any sign
// (k > 0 hyperbolic, k < 0 oscillatory, k -> 0 constant acceleration). The stage is stored by
// its start state (x0, v0, a0) and k, so that every closed form below is smooth in k through 0.
// The ZMP is affine in x within the stage, and the angular momentum about the COG is the time
// integral of the moment of the ground force applied at the ZMP.

namespace gaitapp {

/// A stage of one plane, in that plane's frame. All closed forms take the stage-local time
/// tau = t - t0 in [0, duration].
struct EipmStage {
  double t0 = 0;         // start time within the half cycle, s
  double duration = 0;   // stage length, s
  double x0 = 0;         // COG position at the start, m
  double v0 = 0;         // COG velocity at the start, m/s
  double a0 = 0;         // COG acceleration at the start, m/s^2
  double k = 0;          // x'' = k x + e with e = a0 - k x0; k = g c / H, 1/s^2
  double c = 0;          // EIPM coefficient of paper eq. 10 (x'' = g/H (c x + d)), -
  double d = 0;          // EIPM coefficient of paper eq. 10, m
  double zmpSlope = 0;   // zmp = zmpSlope * x + zmpOffset (paper eq. 13, a_i), -
  double zmpOffset = 0;  // (paper eq. 13, b_i), m
  double sigma = 1;      // +1: sagittal moment about +y; -1: frontal moment about +x
  double L0 = 0;         // angular momentum about the COG at the start, kg m^2/s
};

/// Closed-form state of a stage at local time tau.
struct StageEval {
  double x = 0;   // position, m
  double v = 0;   // velocity, m/s
  double a = 0;   // acceleration, m/s^2
  double X = 0;   // integral of x over [0, tau], m s
  double XX = 0;  // integral of X over [0, tau], m s^2
};

/// Stumpff-type functions c_n(z) = sum_j z^j / (2j + n)!, n = 0..4, for any real z
/// (c0 = cosh sqrt z, c1 = sinh sqrt z / sqrt z, ... ; cos/sin for z < 0). Writes c[0..4].
void stumpff(double z, double c[5]);

/// Position, velocity, acceleration and the first two time integrals of x at tau.
StageEval evalStage(const EipmStage& s, double tau);

/// Time for the stage ODE with stiffness k to carry the COG over dx > 0 starting at velocity
/// v0 and arriving at v1 (both > 0): T = 2 h A(k h^2), h = dx / (v0 + v1),
/// A(z) = atanh(sqrt z)/sqrt z (atan for z < 0). Returns a negative value if the end position
/// is never reached (k h^2 >= 1).
double stageTimeToReach(double k, double dx, double v0, double v1);

/// Smallest squared velocity on the way from x0 to x0 + dx when the acceleration goes linearly
/// in x from a0 to a1 and the squared start velocity is v0sq (v^2 is quadratic in x). Any
/// v0sq (also <= 0, the continuous extension used by eipmMargins); dx <= 0: the smaller end.
double stageMinSquaredVelocity(double dx, double v0sq, double a0, double a1);

/// ZMP when the COG is at x, m.
inline double stageZmp(const EipmStage& s, double x) { return s.zmpSlope * x + s.zmpOffset; }

/// Moment about the COG of the ground force m (x'', g) applied at the ZMP, N m:
/// sigma * m (g (x - zmp) - H x'').
double stageMoment(const EipmStage& s, const StageEval& e, double mass, double gravity,
                   double height);

/// Angular momentum about the COG at tau: L0 + integral of stageMoment (closed form), kg m^2/s.
double stageAngularMomentum(const EipmStage& s, const StageEval& e, double tau, double mass,
                            double gravity, double height);

/// Integral over [0, tau] of stageAngularMomentum (closed form), kg m^2.
double stageAngularMomentumIntegral(const EipmStage& s, const StageEval& e, double tau,
                                    double mass, double gravity, double height);

}  // namespace gaitapp
