#pragma once
// Millard2012EquilibriumMuscle: OpenSim's implementation of Millard et al. (2013),
// J Biomech Eng 135:021005. Quintic-Bezier active/passive force-length, force-velocity and
// tendon curves, optional fiber damping, fixed-width pennation, first-order activation.
// Equations and OpenSim conventions (including its quirks): docs/muscles.md.
#include "core/common/registry.h"
#include "core/muscle/muscle_model.h"
#include "plugins/muscles/hill_common.h"
#include "plugins/muscles/smooth_segmented_curve.h"

namespace gaitapp {

class Millard2012Muscle : public MuscleModel {
 public:
  /// Reads and validates a Millard2012EquilibriumMuscle element, applies OpenSim's
  /// parameter adjustments for the damped/undamped formulation and builds the curves.
  explicit Millard2012Muscle(const ForceSpec& spec);

  std::string typeName() const override { return "Millard2012EquilibriumMuscle"; }
  const HillParameters& params() const override { return hill_; }
  RigidTendonForce rigidTendonForce(double lMT, double vMT) const override;
  double activationRate(double excitation, double activation) const override;
  double tendonForce(double lMT, double fiberLength) const override;
  double fiberVelocity(double lMT, double vMT, double activation,
                       double fiberLength) const override;
  /// False when the file says ignore_tendon_compliance (the model author's rigid tendon).
  bool hasCompliantTendon() const override { return !rigidTendon_; }
  /// Fiber-tendon equilibrium with the fiber velocity of the rigid-tendon estimate
  /// (plugins/muscles/millard2012_equilibrium.cpp, docs/static_optimization.md).
  TendonEquilibrium tendonEquilibrium(double lMT, double vMT, double activation,
                                      double fiberLengthGuess) const override;
  /// The two sides of that equilibrium at a given fiber length (m), N: the fiber force
  /// along the tendon F0 (a fal fv + fpe + beta vN) cos(phi) and the tendon force F0 fse.
  struct FiberTendonForces {
    double fiberAlongTendon = 0, tendon = 0;
  };
  FiberTendonForces fiberTendonForces(double lMT, double vMT, double activation, double fiberLength) const;

  // --- Curves (public for tests) ---
  const SmoothSegmentedCurve& activeForceLengthCurve() const { return fal_; }
  const SmoothSegmentedCurve& forceVelocityCurve() const { return fv_; }
  const SmoothSegmentedCurve& forceVelocityInverseCurve() const { return fvInv_; }
  const SmoothSegmentedCurve& fiberForceLengthCurve() const { return fpe_; }
  const SmoothSegmentedCurve& tendonForceLengthCurve() const { return fse_; }
  double fiberDamping() const { return damping_; }
  /// Lower bound of the fiber length: max(pennation minimum, fal minimum * l0), m.
  double minFiberLength() const { return minFiberLength_; }

 private:
  HillParameters hill_;
  FixedWidthPennation pennation_;
  FirstOrderActivation activation_;
  bool useActivationDynamics_ = true;
  bool rigidTendon_ = false;     // ignore_tendon_compliance
  double damping_ = 0.1;         // fiber_damping beta (0 when below 0.001), -
  double minFiberLength_ = 0;    // m
  SmoothSegmentedCurve fal_, fv_, fvInv_, fpe_, fse_;

  // The equilibrium residual r = fiber force along tendon - tendon force and its partial
  // derivatives, in F0 and m, at fiber length lM for the fixed normalized fiber velocity vN.
  struct EquilibriumTerms {
    double r = 0, drdl = 0, drda = 0;  // -, 1/m, -
    double f = 0, dfdl = 0;            // tendon force -, 1/m
  };
  EquilibriumTerms equilibriumTerms(double lMT, double vN, double a, double lM) const;
  double rigidTendonNormFiberVelocity(double lMT, double vMT) const;
};

/// Adds the Millard2012EquilibriumMuscle factory (and its parameter docs) to registry.muscles.
void registerMillard2012Muscle(Registry& registry);

}  // namespace gaitapp
