#pragma once
// The compiled, immutable model: a Simbody multibody system built from a ModelSpec, the
// coordinate table (in the file's CoordinateSet order) and the muscles with compiled
// paths. Loaded once; every evaluation owns a ModelData (core/model/model_data.h).
#include <memory>
#include <string>
#include <vector>

#include <Simbody.h>

#include "core/model/function.h"
#include "core/model/model_spec.h"
#include "core/muscle/muscle_model.h"

namespace gaitapp {

class Registry;

/// Choices the builder makes when compiling a spec.
struct ModelBuildOptions {
  // CustomJoint as Simbody's MobilizedBody::FunctionBased (what OpenSim uses; allocates on
  // every evaluation) instead of gaitapp's allocation-free mobilizer with the same kinematics
  // (core/model/custom_joint_mobilizer.h). For comparisons in tests and benchmarks.
  bool simbodyFunctionBased = false;
  // gaitapp's mobilizer with the exact HDot in every TransformAxis layout, instead of
  // FunctionBased's (OpenSim's) HDot, which differs where one coordinate drives several
  // rotation axes (Rajagopal's walker knee: up to 0.85 N on the walk's pelvis residual).
  // Off by default so that inverse dynamics equals OpenSim's (docs/model_representation.md).
  bool exactCustomJointHDot = false;
};

/// One generalized coordinate, in CoordinateSet (file) order.
struct CoordinateInfo {
  std::string name;
  MotionType motionType = MotionType::Rotational;
  int body = -1;          // index into Model::bodies() of the mobilized body that owns it
  int qIndex = -1;        // index into State::getQ()
  int uIndex = -1;        // index into State::getU() (mobility order)
  double defaultValue = 0, defaultSpeed = 0;  // rad or m (per second)
  double rangeMin = 0, rangeMax = 0;          // rad or m
  bool locked = false, clamped = false;
  int independent = -1;   // coupled: index of the independent coordinate, else -1
  std::shared_ptr<const Function1D> coupling;  // coupled: q = coupling(q_independent)
};

/// The sign of a flexion coordinate's flexion: the long side of its range (the knee: gait2392
/// -1, Rajagopal +1). One rule for every stage that bends or measures a knee.
inline double flexionSign(const CoordinateInfo& c) { return c.rangeMax + c.rangeMin > 0 ? 1 : -1; }

/// A body of the multibody tree (ground is index 0).
struct BodyInfo {
  std::string name;
  SimTK::MobilizedBodyIndex mobod;
  double mass = 0;                                      // kg
  Eigen::Vector3d massCenter = Eigen::Vector3d::Zero(); // in body frame, m
  int parent = -1;                                      // index into bodies(), -1 for ground
  std::string joint;                                    // name of the joint that mobilizes it
};

/// A path point compiled to a body of the tree.
struct CompiledPathPoint {
  PathPointKind kind = PathPointKind::Fixed;
  int body = 0;                                          // index into Model::bodies()
  Eigen::Vector3d location = Eigen::Vector3d::Zero();    // in body frame, m (Fixed/Conditional)
  Eigen::Matrix3d R_BF = Eigen::Matrix3d::Identity();    // frame -> body (Moving)
  Eigen::Vector3d p_BF = Eigen::Vector3d::Zero();        // frame origin in body, m (Moving)
  int coordinate = -1;                                   // Conditional: coordinate index
  double rangeMin = 0, rangeMax = 0;                     // Conditional: active range
  std::array<std::shared_ptr<const Function1D>, 3> functions;  // Moving: x, y, z of location
  std::array<int, 3> functionCoordinates{{-1, -1, -1}};        // Moving: coordinate of each
};

/// A wrap surface compiled to a body of the tree (docs/wrapping.md).
struct CompiledWrapObject {
  std::string name;
  WrapKind kind = WrapKind::Cylinder;
  int body = 0;                                          // index into Model::bodies()
  Eigen::Matrix3d R_BW = Eigen::Matrix3d::Identity();    // wrap frame -> body
  Eigen::Vector3d p_BW = Eigen::Vector3d::Zero();        // wrap frame origin in body, m
  bool active = true;
  int wrapAxis = -1;                                     // quadrant axis 0..2, -1 for all
  int wrapSign = 0;                                      // quadrant side +1/-1, 0 for all
  double radius = 0, length = 0;                         // cylinder, sphere, m
};

/// One PathWrap of a muscle, compiled.
struct CompiledPathWrap {
  int object = -1;            // index into Model::wrapObjects()
  int rangeStart = 0;         // first PathPointSet index (0-based) considered
  int rangeEnd = 0;           // last PathPointSet index (0-based) considered
};

/// A muscle: its constitutive model (a plugin) and its compiled path.
struct MuscleInfo {
  std::string name;
  std::string type;                        // XML element name
  bool appliesForce = true;
  std::unique_ptr<MuscleModel> model;
  std::vector<CompiledPathPoint> path;
  std::vector<CompiledPathWrap> wraps;     // PathWrapSet order (empty: straight segments)
  std::vector<int> spannedCoordinates;     // coordinates whose moment arm can be non-zero
};

class Model {
 public:
  /// Builds the model from a spec; muscle models come from registry.muscles.
  /// Throws InputError naming the spec element for anything inconsistent (also for anything
  /// Simbody itself rejects: such messages start with "Simbody rejected this element: ").
  static std::unique_ptr<Model> build(ModelSpec spec, const Registry& registry,
                                      const ModelBuildOptions& options = {});

  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;

  const ModelSpec& spec() const { return spec_; }
  const std::string& name() const { return spec_.name; }

  // --- Sizes ---
  int nq() const { return nq_; }
  int nu() const { return nu_; }
  int ncoord() const { return static_cast<int>(coordinates_.size()); }
  int nbody() const { return static_cast<int>(bodies_.size()); }  // including ground
  int nmuscle() const { return static_cast<int>(muscles_.size()); }

  const std::vector<CoordinateInfo>& coordinates() const { return coordinates_; }
  const std::vector<BodyInfo>& bodies() const { return bodies_; }
  const std::vector<MuscleInfo>& muscles() const { return muscles_; }
  const std::vector<CompiledWrapObject>& wrapObjects() const { return wrapObjects_; }
  /// Index of a coordinate / body / muscle by name, or -1.
  int coordinateIndex(const std::string& name) const;
  int bodyIndex(const std::string& name) const;
  int muscleIndex(const std::string& name) const;
  /// Names of ForceSet members that are not muscles (kept, not simulated).
  const std::vector<std::string>& otherForces() const { return otherForces_; }

  /// Things the builder changed or ignored, one line each (printed by `gaitapp inspect`).
  const std::vector<std::string>& warnings() const { return warnings_; }

  double totalMass() const { return totalMass_; }  // kg
  int numUnlockedDofs() const;

  const SimTK::MultibodySystem& system() const { return *system_; }
  const SimTK::SimbodyMatterSubsystem& matter() const { return *matter_; }
  /// The default state (every coordinate at its default value, realized to Position).
  const SimTK::State& defaultState() const { return defaultState_; }
  /// Default coordinate values, coordinate order.
  Eigen::VectorXd defaultCoordinates() const;

 private:
  Model() = default;
  friend class ModelBuilder;

  ModelSpec spec_;
  std::unique_ptr<SimTK::MultibodySystem> system_;
  std::unique_ptr<SimTK::SimbodyMatterSubsystem> matter_;
  std::unique_ptr<SimTK::GeneralForceSubsystem> forces_;
  SimTK::State defaultState_;
  std::vector<CoordinateInfo> coordinates_;
  std::vector<BodyInfo> bodies_;
  std::vector<MuscleInfo> muscles_;
  std::vector<CompiledWrapObject> wrapObjects_;
  std::vector<std::string> otherForces_;
  std::vector<std::string> warnings_;
  int nq_ = 0, nu_ = 0;
  double totalMass_ = 0;
};

/// Reads an .osim file and builds it (readOsim + Model::build).
std::unique_ptr<Model> loadModel(const std::string& path, const Registry& registry,
                                 const ModelBuildOptions& options = {});

}  // namespace gaitapp
