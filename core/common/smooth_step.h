#pragma once
// The smooth steps from 0 to 1 on the unit interval that the planner, the IK, the foot
// trajectories and the contact split blend with (one statement of each; derivations of where
// each is used in docs/whole_body_ik.md and docs/eipm.md).
//
// Quintic: s(x) = x^3 (10 - 15 x + 6 x^2), s' = 30 x^2 (1 - x)^2, s'' = 60 x (1 - x)(1 - 2 x):
// s(0) = 0, s(1) = 1, and s' and s'' vanish at both ends, so a blend made with it keeps the
// blended quantity's rate and acceleration continuous. Cubic: x^2 (3 - 2 x), C1 only.
// Callers map their interval [t0, t0 + T] onto x = (t - t0) / T and divide the derivatives by
// T and T^2. The functions do not clamp x; the *Clamped forms hold it to [0, 1] first.
#include <algorithm>

namespace gaitapp {

inline double quinticStep(double x) { return x * x * x * (10 - 15 * x + 6 * x * x); }
/// ds/dx of quinticStep.
inline double quinticStepRate(double x) { return 30 * x * x * (1 - x) * (1 - x); }
/// d^2s/dx^2 of quinticStep.
inline double quinticStepCurvature(double x) { return 60 * x * (1 - x) * (1 - 2 * x); }

/// Cubic smoothstep clamped to [0, 1]: 0 for x <= 0, 1 for x >= 1, C1.
inline double cubicStepClamped(double x) {
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  return x * x * (3 - 2 * x);
}

/// y from y0 (at x0) to y1 (at x1) along the quintic step, x clamped to [x0, x1], with dy/dx and
/// d^2y/dx^2.
inline void quinticStepBetween(double x0, double y0, double x1, double y1, double x, double& y, double& yd,
                               double& ydd) {
  const double L = x1 - x0, s = std::clamp((x - x0) / L, 0.0, 1.0), d = y1 - y0;
  y = y0 + d * quinticStep(s);
  yd = d * quinticStepRate(s) / L;
  ydd = d * quinticStepCurvature(s) / (L * L);
}

/// The value alone of quinticStepBetween.
inline double quinticStepBetween(double x0, double y0, double x1, double y1, double x) {
  double y, yd, ydd;
  quinticStepBetween(x0, y0, x1, y1, x, y, yd, ydd);
  return y;
}

}  // namespace gaitapp
