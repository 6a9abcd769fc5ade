#pragma once
// The EIPM's smooth double-support ZMP law (docs/eipm.md, section 3.8; opt-in,
// <planner><double_support_zmp>smooth</double_support_zmp>). In double support (OIC -> TO) the
// sagittal ZMP is a function of the COG's progress u = (x - x_OIC) / (x_TO - x_OIC):
//
//   zmp(u) = z0 + D (3 u^2 - 2 u^3) + lambda u^2 (1 - u)^2,    z0 = toe, D = L + heel - toe,
//
// which leaves the trailing toe and reaches the leading heel with zero rate (dzmp/du = 0 at
// u = 0 and 1), so neither foot's load kinks at contact or toe off. The VPP rule of 3.2 holds
// throughout, x'' = k_v (x - zmp(x)), so x, v, a stay continuous with the single-support
// stages; v^2 is a polynomial in u (energy), lambda follows in closed form from the velocity
// periodicity, and the time is the quadrature of dx / v (tabulated, then inverted by Newton).
#include <array>

namespace gaitapp {

struct SmoothDoubleSupport {
  static constexpr int kNodes = 32;  // tabulated time nodes at u = j / kNodes
  double x0 = 0, dx = 0;             // COG x at OIC (rel. stance ankle), x_TO - x_OIC, m
  double z0 = 0, dz = 0;             // ZMP at OIC (toe), L + heel - toe, m
  double lambda = 0;                 // bump amplitude (periodicity), m
  double kv = 0;                     // g / (H + r), 1/s^2
  double v0sq = 0;                   // v_OIC^2, m^2/s^2
  std::array<double, kNodes + 1> tNode{};  // time from OIC at the nodes, s

  double zmp(double u) const;      // m, rel. stance ankle
  double zmpRate(double u) const;  // dzmp/du, m
  double accel(double u) const;    // k_v (x - zmp), m/s^2
  double speedSq(double u) const;  // v^2 = v0^2 + 2 k_v dx F(u), m^2/s^2
  double duration() const { return tNode[kNodes]; }
  // Time from OIC to progress u (quadrature of dx / v), s.
  double timeTo(double u) const;
  // Progress u at time tau from OIC (clamped to [0, duration]).
  double progressAt(double tau) const;
};

// lambda from v(TO) = v(OTO): with K = v_OIC^2 - v_OTO^2 (the single support's trapezoid sum),
// lambda = 30 [(x0 - z0) + dx/2 - dz/2 + K / (2 k_v dx)]. dx must be > 0.
double smoothDsLambda(double x0, double dx, double z0, double dz, double kv, double known);

// The law without its time table (for margins): v^2 at progress u needs no time.
SmoothDoubleSupport smoothDsShape(double x0, double dx, double z0, double dz, double kv, double v0sq,
                                  double known);

// The law with its time table; v^2 must stay > 0 on [0, 1].
SmoothDoubleSupport makeSmoothDs(double x0, double dx, double z0, double dz, double kv, double v0sq,
                                 double known);

// Smallest v^2 over u in [0, 1] (the polynomial sampled at 257 points and both ends), m^2/s^2.
double smoothDsMinSpeedSq(const SmoothDoubleSupport& s);

}  // namespace gaitapp
