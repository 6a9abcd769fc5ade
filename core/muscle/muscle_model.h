#pragma once
// The muscle-model interface. A muscle model is a plugin registered by the XML element
// name it implements (Thelen2003Muscle, Millard2012EquilibriumMuscle, ...). It knows
// the muscle's constitutive laws; its path belongs to the Model.
#include <string>

namespace gaitapp {

/// Parameters shared by Hill-type muscles (OpenSim's Muscle properties).
struct HillParameters {
  double maxIsometricForce = 0;      // F0, N
  double optimalFiberLength = 0;     // l0, m
  double tendonSlackLength = 0;      // lTs, m
  double pennationAngleAtOptimal = 0;// alpha0, rad
  double maxContractionVelocity = 10;// vmax, optimal fiber lengths per second
  double minControl = 0;             // excitation/activation lower bound, -
  double maxControl = 1;             // upper bound, -
  double defaultActivation = 0.05;   // default_activation: the activation state at rest, -
  double defaultFiberLength = 0.1;   // default_fiber_length: the fiber length state at rest, m
};

/// Force along the tendon of a rigid-tendon muscle: F(a) = passive + a * activeMax.
/// This is the paper's eq. (1) surface: F_min = F(0), F_max = F(1).
struct RigidTendonForce {
  double passive = 0;       // passive fiber force along tendon at this length/speed, N
  double activeMax = 0;     // active fiber force along tendon at a = 1, N (OpenSim's
                            // calcInextensibleTendonActiveFiberForce(s, 1.0))
  double fiberLength = 0;   // m
  double fiberVelocity = 0; // m/s, positive lengthening
  double cosPennation = 1;  // -
};

/// A compliant-tendon muscle at one instant (given lMT, vMT, activation and fiber length), as
/// OpenSim's Muscle getters report it (the files of its MuscleAnalysis). Lengths m, angles
/// rad, velocities m/s (normFiberVelocity in l0 vmax), forces N, powers W.
struct FiberState {
  double fiberLength = 0, normFiberLength = 0, tendonLength = 0, pennationAngle = 0;
  double fiberVelocity = 0, normFiberVelocity = 0, pennationAngularVelocity = 0;
  double tendonForce = 0, fiberForce = 0, activeFiberForce = 0, passiveFiberForce = 0;
  double activeFiberForceAlongTendon = 0, passiveFiberForceAlongTendon = 0;
  double fiberActivePower = 0, fiberPassivePower = 0, tendonPower = 0, musclePower = 0;
};

/// A compliant-tendon muscle in fiber-tendon equilibrium at activation a, for static
/// optimization with compliant tendons (docs/static_optimization.md, "Compliant tendons").
struct TendonEquilibrium {
  double force = 0;          // tendon force = fiber force along the tendon, N
  double dForceDa = 0;       // dF/da by implicit differentiation of the equilibrium, N
  double fiberLength = 0;    // m
  double fiberVelocity = 0;  // m/s: the rigid-tendon estimate, held fixed (not a function of a)
  double residual = 0;       // fiber force along the tendon - tendon force at fiberLength, N
  bool atMinFiberLength = false;  // no root: the fiber sits at its minimum length (dF/da = 0)
  int iterations = 0;        // safeguarded Newton iterations
};

class MuscleModel {
 public:
  virtual ~MuscleModel() = default;

  /// XML element name this model implements.
  virtual std::string typeName() const = 0;
  virtual const HillParameters& params() const = 0;

  /// Rigid-tendon force for musculotendon length lMT (m) and lengthening speed vMT (m/s).
  virtual RigidTendonForce rigidTendonForce(double lMT, double vMT) const = 0;

  // --- State equations for forward simulation ---
  /// da/dt for excitation u and activation a, 1/s.
  virtual double activationRate(double excitation, double activation) const = 0;
  /// Tendon force (N) for musculotendon length lMT and fiber length lM (compliant tendon).
  virtual double tendonForce(double lMT, double fiberLength) const = 0;
  /// dlM/dt (m/s) from the fiber-tendon equilibrium at activation a.
  virtual double fiberVelocity(double lMT, double vMT, double activation,
                               double fiberLength) const = 0;

  // --- Compliant tendon in static optimization; models without it answer false ---
  virtual bool hasCompliantTendon() const { return false; }
  /// Fiber-tendon equilibrium at musculotendon length lMT (m), lengthening speed vMT (m/s)
  /// and activation a. fiberLengthGuess (m, <= 0: none) only seeds the root search.
  virtual TendonEquilibrium tendonEquilibrium(double lMT, double vMT, double activation,
                                              double fiberLengthGuess) const;

  // --- Fiber state (OpenSim's MuscleAnalysis); models without it answer false ---
  virtual bool hasFiberState() const { return false; }
  /// Fiber length (m) in equilibrium with the tendon at lMT, vMT and activation, as OpenSim's
  /// computeInitialFiberEquilibrium finds it; NaN when its solver does not converge.
  virtual double equilibriumFiberLength(double lMT, double vMT, double activation) const;
  /// Every MuscleAnalysis quantity at this fiber length.
  virtual FiberState fiberState(double lMT, double vMT, double activation, double fiberLength) const;
};

}  // namespace gaitapp
