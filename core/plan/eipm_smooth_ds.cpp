#include "core/plan/eipm_smooth_ds.h"

#include <algorithm>
#include <cmath>

namespace gaitapp {
namespace {

// 8-point Gauss-Legendre on [-1, 1].
constexpr double kGx[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                           0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
constexpr double kGw[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                           0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};

// Integral of dx / v over progress [ua, ub] (dx dt = dx du / v).
double timeBetween(const SmoothDoubleSupport& s, double ua, double ub) {
  const double h = 0.5 * (ub - ua), c = 0.5 * (ub + ua);
  double sum = 0;
  for (int i = 0; i < 8; ++i) sum += kGw[i] / std::sqrt(s.speedSq(c + h * kGx[i]));
  return s.dx * h * sum;
}

}  // namespace

double SmoothDoubleSupport::zmp(double u) const {
  const double w = u * (1 - u);
  return z0 + dz * u * u * (3 - 2 * u) + lambda * w * w;
}

double SmoothDoubleSupport::zmpRate(double u) const {
  return 2 * u * (1 - u) * (3 * dz + lambda * (1 - 2 * u));
}

double SmoothDoubleSupport::accel(double u) const { return kv * (x0 + dx * u - zmp(u)); }

double SmoothDoubleSupport::speedSq(double u) const {
  // F(u) = integral over [0, u] of (x - zmp) du'.
  const double u2 = u * u, u3 = u2 * u, u4 = u3 * u, u5 = u4 * u;
  const double F = (x0 - z0) * u + 0.5 * dx * u2 - dz * (u3 - 0.5 * u4) - lambda * (u3 / 3 - 0.5 * u4 + 0.2 * u5);
  return v0sq + 2 * kv * dx * F;
}

double SmoothDoubleSupport::timeTo(double u) const {
  u = std::clamp(u, 0.0, 1.0);
  const int j = std::min(kNodes - 1, static_cast<int>(u * kNodes));
  return tNode[j] + timeBetween(*this, static_cast<double>(j) / kNodes, u);
}

double SmoothDoubleSupport::progressAt(double tau) const {
  if (tau <= 0) return 0;
  if (tau >= duration()) return 1;
  const int j = static_cast<int>(std::upper_bound(tNode.begin(), tNode.end(), tau) - tNode.begin()) - 1;
  const double ua = static_cast<double>(j) / kNodes, ub = static_cast<double>(j + 1) / kNodes;
  // Newton on t(u) = tau (dt/du = dx / v > 0), started by linear interpolation, kept in [ua, ub].
  double u = ua + (ub - ua) * (tau - tNode[j]) / (tNode[j + 1] - tNode[j]);
  for (int it = 0; it < 8; ++it) {
    const double f = tNode[j] + timeBetween(*this, ua, u) - tau;
    const double step = f * std::sqrt(speedSq(u)) / dx;
    u = std::clamp(u - step, ua, ub);
    if (std::abs(step) < 1e-15) break;
  }
  return u;
}

double smoothDsLambda(double x0, double dx, double z0, double dz, double kv, double known) {
  return 30 * ((x0 - z0) + 0.5 * dx - 0.5 * dz + known / (2 * kv * dx));
}

SmoothDoubleSupport smoothDsShape(double x0, double dx, double z0, double dz, double kv, double v0sq,
                                  double known) {
  SmoothDoubleSupport s;
  s.x0 = x0;
  s.dx = dx;
  s.z0 = z0;
  s.dz = dz;
  s.kv = kv;
  s.v0sq = v0sq;
  s.lambda = smoothDsLambda(x0, dx, z0, dz, kv, known);
  return s;
}

SmoothDoubleSupport makeSmoothDs(double x0, double dx, double z0, double dz, double kv, double v0sq,
                                 double known) {
  SmoothDoubleSupport s = smoothDsShape(x0, dx, z0, dz, kv, v0sq, known);
  s.tNode[0] = 0;
  for (int j = 0; j < SmoothDoubleSupport::kNodes; ++j)
    s.tNode[j + 1] = s.tNode[j] + timeBetween(s, static_cast<double>(j) / SmoothDoubleSupport::kNodes,
                                              static_cast<double>(j + 1) / SmoothDoubleSupport::kNodes);
  return s;
}

double smoothDsMinSpeedSq(const SmoothDoubleSupport& s) {
  double m = std::min(s.speedSq(0), s.speedSq(1));
  for (int i = 1; i < 256; ++i) m = std::min(m, s.speedSq(i / 256.0));
  return m;
}

}  // namespace gaitapp
