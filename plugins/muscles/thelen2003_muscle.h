#pragma once
// Thelen2003Muscle: OpenSim's implementation of Thelen (2003), J Biomech Eng 125:70.
// Gaussian active force-length, exponential passive force-length, exponential-linear
// tendon, Thelen's force-velocity relation (with OpenSim's linear extrapolation), fixed-
// width pennation and first-order activation dynamics. Equations: docs/muscles.md.
#include "core/common/registry.h"
#include "core/muscle/muscle_model.h"
#include "plugins/muscles/hill_common.h"

namespace gaitapp {

/// Thelen-specific constants (OpenSim property names in comments).
struct ThelenParameters {
  double tendonStrainAtF0 = 0.04;   // FmaxTendonStrain, -
  double fiberStrainAtF0 = 0.6;     // FmaxMuscleStrain, -
  double kShapeActive = 0.45;       // KshapeActive, -
  double kShapePassive = 5.0;       // KshapePassive, -
  double af = 0.25;                 // Af, force-velocity shape factor, -
  double flen = 1.4;                // Flen, max normalized lengthening force, -
  double fvExtrapThreshold = 0.95;  // fv_linear_extrap_threshold, -
};

class Thelen2003Muscle : public MuscleModel {
 public:
  /// Reads and validates the properties of a Thelen2003Muscle element.
  explicit Thelen2003Muscle(const ForceSpec& spec);

  std::string typeName() const override { return "Thelen2003Muscle"; }
  const HillParameters& params() const override { return hill_; }
  RigidTendonForce rigidTendonForce(double lMT, double vMT) const override;
  double activationRate(double excitation, double activation) const override;
  double tendonForce(double lMT, double fiberLength) const override;
  double fiberVelocity(double lMT, double vMT, double activation,
                       double fiberLength) const override;
  // Fiber state (thelen2003_fiber_state.cpp): OpenSim's initMuscleState and its
  // calcMuscleLengthInfo / calcFiberVelocityInfo / calcMuscleDynamicsInfo.
  bool hasFiberState() const override { return true; }
  double equilibriumFiberLength(double lMT, double vMT, double activation) const override;
  FiberState fiberState(double lMT, double vMT, double activation, double fiberLength) const override;

  // --- Normalized curves (public for tests) ---
  /// Active force-length multiplier at normalized fiber length.
  double activeForceLength(double lceN) const;
  /// Passive force-length multiplier at normalized fiber length.
  double passiveForceLength(double lceN) const;
  /// Tendon force multiplier at normalized tendon length.
  double tendonForceLength(double ltN) const;
  /// Normalized fiber velocity (l0 vmax units) producing active force aFalFv at a, fal.
  double normFiberVelocity(double a, double fal, double aFalFv) const;
  /// Force-velocity multiplier at normalized fiber velocity (inverse of the above), Newton to
  /// `tolerance` on dlceN (OpenSim's calcfvInv).
  double forceVelocity(double a, double fal, double dlceN, double tolerance = 1e-6) const;

 private:
  double dNormFiberVelocity(double a, double fal, double aFalFv) const;
  // Slopes of the curves (OpenSim's calcDfalDlceN, calcDfpeDlceN, calcDfseDtlN).
  double dActiveForceLength(double lceN) const;
  double dPassiveForceLength(double lceN) const;
  double dTendonForceLength(double ltN) const;
  HillParameters hill_;
  ThelenParameters th_;
  FixedWidthPennation pennation_;
  FirstOrderActivation activation_;
};

/// Adds the Thelen2003Muscle factory (and its parameter docs) to registry.muscles.
void registerThelen2003Muscle(Registry& registry);

}  // namespace gaitapp
