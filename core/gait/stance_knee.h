#pragma once
// The stance-knee target of the height from the legs (docs/eipm.md, "Height from the legs";
// docs/whole_body_ik.md, "The stance knee in single support").
#include "core/model/model.h"

namespace gaitapp {

/// The stance-knee target: knee flexion over a stance phase, sigma = (t - IC) / (TO - IC),
/// through (0, ic), (peakAt, peak) (loading response), (minAt, min) (mid/terminal stance) and
/// (1, to), quintic steps between the knots (C2, zero rate at each knot); ic before IC.
struct StanceKnee {
  double ic = 7, peak = 16, min = 8, to = 35;  // flexion, deg
  double peakAt = 0.2, minAt = 0.6;            // sigma
  double blend = 0.05;                         // s: a leg's fade in/out before IC / TO, and the
                                               // switch between the knee and the COG height rows
  double softness = 0.003;                     // m: the smooth minimum's scale
  int iterations = 4;                          // measure -> plan -> measure passes
  double relaxation = 0.6;                     // each pass moves the height this far to the legs' one
  int harmonics = 2;                           // Fourier harmonics of the result (more: vertical force spikes)
  /// Flexion (rad) at sigma, and with its first two derivatives in sigma.
  double at(double sigma) const;
  void at(double sigma, double& th, double& thd, double& thdd) const;
};

}  // namespace gaitapp
