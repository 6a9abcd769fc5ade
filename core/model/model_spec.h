#pragma once
// The plain model spec: what the .osim reader produces and the builder consumes.
// Names and numbers only (no XML, no Simbody). Every element keeps its SourceLoc so
// that the builder and plugins can report errors with file and line.
#include <array>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/error.h"
#include "core/common/properties.h"
#include "core/model/function_spec.h"

namespace gaitapp {

/// A frame resolved to the body it is fixed to: X_BF = (R(orientation), translation).
struct FrameRef {
  std::string body;                                       // body name ("ground" for ground)
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  // origin of F in B, m
  Eigen::Vector3d orientation = Eigen::Vector3d::Zero();  // body-fixed X-Y-Z angles, rad
};

/// Visual geometry attached to a body (meshes or analytic shapes), for rendering.
struct GeometrySpec {
  std::string type;                                       // Mesh, Sphere, Cylinder, Ellipsoid, Brick
  std::string meshFile;                                   // Mesh only
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();        // scale_factors
  Eigen::Vector3d dimensions = Eigen::Vector3d::Zero();   // radius/half-lengths for shapes, m
  FrameRef frame;                                         // where it is attached
};

struct BodySpec {
  std::string name;
  double mass = 0;                                        // kg
  Eigen::Vector3d massCenter = Eigen::Vector3d::Zero();   // in body frame, m
  std::array<double, 6> inertia{};                        // about COM: xx yy zz xy xz yz, kg m^2
  SourceLoc inertiaLoc;                                   // the <inertia> element (body's if absent)
  std::vector<GeometrySpec> geometry;
  SourceLoc loc;
};

enum class MotionType { Rotational, Translational, Coupled };

struct CoordinateSpec {
  std::string name;
  MotionType motionType = MotionType::Rotational;  // from the joint's axes (as OpenSim does)
  double defaultValue = 0;                         // rad or m
  double defaultSpeed = 0;                         // rad/s or m/s
  double rangeMin = -std::numeric_limits<double>::infinity();  // rad or m
  double rangeMax = std::numeric_limits<double>::infinity();   // rad or m
  bool clamped = false;
  bool locked = false;
  std::string joint;  // owning joint name
  SourceLoc loc;
};

/// One of the six axes of a CustomJoint's SpatialTransform.
struct TransformAxisSpec {
  std::vector<std::string> coordinates;  // names of the coordinates the function takes
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  FunctionSpec function;                 // type empty: the OpenSim default (Constant 0)
  bool hasFunction = false;
  SourceLoc loc;
};

enum class JointType { Custom, Pin, Weld, Free, Ball, Slider, Universal };

struct JointSpec {
  std::string name;
  std::string type;                              // XML element name
  JointType kind = JointType::Custom;
  FrameRef parent;                               // joint frame on the parent body
  FrameRef child;                                // joint frame on the child body
  std::vector<std::string> coordinates;          // owned coordinates, in the joint's order
  std::array<TransformAxisSpec, 6> transform;    // rotation1..3, translation1..3 (Custom only)
  SourceLoc loc;
};

enum class PathPointKind { Fixed, Conditional, Moving };

struct PathPointSpec {
  PathPointKind kind = PathPointKind::Fixed;
  std::string name;
  FrameRef frame;                                       // frame the point is fixed in
  Eigen::Vector3d location = Eigen::Vector3d::Zero();   // Fixed/Conditional, in frame, m
  // Conditional: active when rangeMin <= q(coordinate) <= rangeMax
  std::string coordinate;
  double rangeMin = 0, rangeMax = 0;
  // Moving: location components as functions of one coordinate each
  std::array<FunctionSpec, 3> locationFunctions;
  std::array<std::string, 3> locationCoordinates;
  SourceLoc loc;
};

/// A PathWrap: one wrap object a path may wrap over (docs/wrapping.md).
struct PathWrapSpec {
  std::string wrapObject;        // name of a WrapObject on some body
  std::string method = "hybrid"; // hybrid, midpoint or axial (ellipsoids only)
  int rangeStart = -1, rangeEnd = -1;  // 1-based PathPointSet indices; < 1: first / last point
  SourceLoc loc;
};

struct GeometryPathSpec {
  std::vector<PathPointSpec> points;
  std::vector<PathWrapSpec> wraps;  // in PathWrapSet order
  SourceLoc loc;
};

enum class WrapKind { Cylinder, Sphere, Ellipsoid, Torus };

/// A wrap surface fixed in a body (WrapObjectSet member). Its frame W: X_BW =
/// (R(xyz_body_rotation), translation); a cylinder's axis is W's z, centred on the origin.
struct WrapObjectSpec {
  std::string type;                                      // WrapCylinder, WrapSphere, ...
  std::string name;
  WrapKind kind = WrapKind::Cylinder;
  std::string body;                                      // body name ("ground" for ground)
  bool active = true;
  Eigen::Vector3d rotation = Eigen::Vector3d::Zero();    // body-fixed X-Y-Z angles, rad
  Eigen::Vector3d translation = Eigen::Vector3d::Zero(); // origin of W in the body, m
  std::string quadrant = "all";                          // all, +x, -x, +y, -y, +z, -z
  double radius = 0;                                     // cylinder, sphere, m
  double length = 0;                                     // cylinder, m
  Eigen::Vector3d dimensions = Eigen::Vector3d::Zero();  // ellipsoid semi-axes, m
  double innerRadius = 0, outerRadius = 0;               // torus, m
  SourceLoc loc;
};

/// A member of the ForceSet. Muscles have a path; every scalar child element is kept
/// in `properties` (nested objects flattened as "Curve.property").
struct ForceSpec {
  std::string type;     // XML element name (Thelen2003Muscle, ...)
  std::string name;
  bool isMuscle = false;
  bool appliesForce = true;
  PropertyMap properties;
  GeometryPathSpec path;
  SourceLoc loc;
};

/// CoordinateCouplerConstraint: q_dep = f(q_indep).
struct ConstraintSpec {
  std::string type;
  std::string name;
  std::vector<std::string> independentCoordinates;
  std::string dependentCoordinate;
  FunctionSpec function;
  double scaleFactor = 1;
  bool enforced = true;
  SourceLoc loc;
};

/// A model marker (MarkerSet): a point fixed in a body frame, matched to motion-capture data
/// by name in marker-based inverse kinematics (core/ik).
struct MarkerSpec {
  std::string name;
  FrameRef frame;                                      // the frame it is fixed in
  Eigen::Vector3d location = Eigen::Vector3d::Zero();  // in that frame, m
  bool fixed = false;                                  // OpenSim's <fixed> (scaling only)
  SourceLoc loc;
};

/// A component kept for output but not simulated.
struct OtherComponentSpec {
  std::string type, name;
  SourceLoc loc;
};

struct ModelSpec {
  std::string name;
  std::string file;                     // path it was read from
  std::string credits, publications;
  Eigen::Vector3d gravity{0, -9.80665, 0};  // m/s^2
  std::vector<BodySpec> bodies;             // not including ground
  std::vector<JointSpec> joints;            // in file order
  std::vector<CoordinateSpec> coordinates;  // CoordinateSet order (file order)
  std::vector<ConstraintSpec> constraints;
  std::vector<ForceSpec> forces;            // ForceSet order
  std::vector<WrapObjectSpec> wrapObjects;  // every body's WrapObjectSet, body order
  std::vector<MarkerSpec> markers;          // MarkerSet order
  std::vector<OtherComponentSpec> ignored;  // read and reported by inspect, not simulated
};

}  // namespace gaitapp
