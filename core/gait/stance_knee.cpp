#include "core/gait/stance_knee.h"

#include <cmath>

#include "core/common/smooth_step.h"

namespace gaitapp {

void StanceKnee::at(double sigma, double& th, double& thd, double& thdd) const {
  const double deg = M_PI / 180;
  if (sigma <= peakAt)
    quinticStepBetween(0, ic, peakAt, peak, sigma, th, thd, thdd);
  else if (sigma <= minAt)
    quinticStepBetween(peakAt, peak, minAt, min, sigma, th, thd, thdd);
  else
    quinticStepBetween(minAt, min, 1, to, sigma, th, thd, thdd);
  th *= deg, thd *= deg, thdd *= deg;
}

double StanceKnee::at(double sigma) const {
  double th, thd, thdd;
  at(sigma, th, thd, thdd);
  return th;
}

}  // namespace gaitapp
