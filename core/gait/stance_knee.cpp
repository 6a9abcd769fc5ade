#include "core/gait/stance_knee.h"

#include <algorithm>
#include <cmath>

namespace gaitapp {

void smoothStep(double x0, double y0, double x1, double y1, double x, double& y, double& yd, double& ydd) {
  const double L = x1 - x0, s = std::clamp((x - x0) / L, 0.0, 1.0), d = y1 - y0;
  y = y0 + d * s * s * s * (10 - 15 * s + 6 * s * s);
  yd = d * 30 * s * s * (1 - s) * (1 - s) / L;
  ydd = d * 60 * s * (1 - s) * (1 - 2 * s) / (L * L);
}

void StanceKnee::at(double sigma, double& th, double& thd, double& thdd) const {
  const double deg = M_PI / 180;
  if (sigma <= peakAt)
    smoothStep(0, ic, peakAt, peak, sigma, th, thd, thdd);
  else if (sigma <= minAt)
    smoothStep(peakAt, peak, minAt, min, sigma, th, thd, thdd);
  else
    smoothStep(minAt, min, 1, to, sigma, th, thd, thdd);
  th *= deg, thd *= deg, thdd *= deg;
}

double smoothStep(double x0, double y0, double x1, double y1, double x) {
  double y, yd, ydd;
  smoothStep(x0, y0, x1, y1, x, y, yd, ydd);
  return y;
}

double StanceKnee::at(double sigma) const {
  double th, thd, thdd;
  at(sigma, th, thd, thdd);
  return th;
}

}  // namespace gaitapp
