#pragma once
// A periodic COG height over the half cycle, z(s) with s = tau / T_half (tau from other-toe-off),
// as a truncated Fourier series. The gait pipeline measures it on the legs (docs/eipm.md,
// "Height from the legs") and hands it to the planner, which plans the momentum that keeps the
// ground force at its ZMP under that height (core/plan/vertical_motion.h).
#include <vector>

namespace gaitapp {

/// The planned height and its rates at one time.
struct HeightSample {
  double z = 0, zd = 0, zdd = 0;  // m, m/s, m/s^2
};

struct PhaseHeight {
  double mean = 0;                     // m
  std::vector<double> cosines, sines;  // harmonics 1..K of the half cycle, m

  /// Height at time tau of a half cycle of duration `halfCycle` (any tau: periodic), with its
  /// time derivatives.
  HeightSample at(double tau, double halfCycle) const;

  /// this <- (1 - w) this + w other (harmonic by harmonic; the shorter series padded by 0).
  void relaxTowards(const PhaseHeight& other, double w);

  /// Least-squares fit of K harmonics to N >= 2K + 1 samples z[k] at s = k / N (one period,
  /// uniformly spaced, s = 1 excluded): the discrete Fourier coefficients.
  static PhaseHeight fit(const std::vector<double>& z, int harmonics);
};

}  // namespace gaitapp
