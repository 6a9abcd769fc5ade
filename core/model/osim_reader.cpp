#include "core/model/osim_reader.h"

#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <algorithm>

#include <Eigen/Geometry>

#include "core/io/xml_util.h"
#include "core/model/osim_upgrade.h"
#include "core/model/osim_wrap_reader.h"
#include "core/model/marker_set.h"

namespace gaitapp {

using tinyxml2::XMLElement;

namespace {

const std::set<std::string> kFunctionTypes = {
    "Constant", "LinearFunction", "SimmSpline", "NaturalCubicSpline", "natCubicSpline",
    "PiecewiseLinearFunction", "MultiplierFunction", "PolynomialFunction"};
// OpenSim function types recognised (so they are found as functions) but not evaluated yet.
const std::set<std::string> kUnsupportedFunctionTypes = {"GCVSpline", "PiecewiseConstantFunction",
                                                         "StepFunction", "Sine"};
const char* const kFunctionTypeList =
    "Constant, LinearFunction, SimmSpline, NaturalCubicSpline, PiecewiseLinearFunction, "
    "MultiplierFunction, PolynomialFunction";

bool isFunctionElement(const XMLElement* c) {
  const char* n = c->Attribute("name");
  return kFunctionTypes.count(c->Name()) || kUnsupportedFunctionTypes.count(c->Name()) ||
         (n && std::string(n) == "function");
}

// Shortest readable form of a number for messages ("1.5", not "1.500000").
std::string num(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}
const std::set<std::string> kJointTypes = {"CustomJoint", "PinJoint",   "WeldJoint",      "FreeJoint",
                                           "BallJoint",   "SliderJoint", "UniversalJoint"};
const std::set<std::string> kPathPointTypes = {"PathPoint", "ConditionalPathPoint", "MovingPathPoint"};

// A PhysicalOffsetFrame before resolution: parent path + offset.
struct RawFrame {
  std::string parentPath;
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Vector3d orientation = Eigen::Vector3d::Zero();
  SourceLoc loc;
};

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  ModelSpec read(const std::string& text);

 private:
  SourceLoc loc(const XMLElement* e) const { return xml::locOf(file_, e); }
  Eigen::Vector3d vec3(const XMLElement* e, const char* name, const Eigen::Vector3d& fallback) const;

  void readBodies(const XMLElement* set);
  void readJoints(const XMLElement* set);
  void readJoint(const XMLElement* j);
  void readConstraints(const XMLElement* set);
  void readForces(const XMLElement* set);
  void readGeometryPath(const XMLElement* gp, GeometryPathSpec& path, const std::string& muscle);
  void flattenProperties(const XMLElement* e, const std::string& prefix, PropertyMap& out);

  FunctionSpec readFunctionElement(const XMLElement* f) const;
  FunctionSpec readFunctionIn(const XMLElement* container) const;
  FrameRef resolveFrame(const std::string& path, const SourceLoc& where,
                        const std::string& jointContext = "", int depth = 0) const;
  std::string coordinateFromPath(const std::string& path) const;

  std::string file_;
  ModelSpec spec_;
  std::map<std::string, RawFrame> frames_;  // "/jointset/hip_r/pelvis_offset" -> frame
  std::set<std::string> bodyNames_;
};

Eigen::Vector3d Reader::vec3(const XMLElement* e, const char* name, const Eigen::Vector3d& fallback) const {
  std::vector<double> v = xml::childDoubles(file_, e, name, -1);
  if (v.empty()) {
    if (xml::child(e, name)) throw InputError(loc(xml::child(e, name)), "expected 3 numbers, got 0");
    return fallback;
  }
  if (v.size() != 3)
    throw InputError(loc(xml::child(e, name)), "expected 3 numbers, got " + std::to_string(v.size()));
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

FunctionSpec Reader::readFunctionElement(const XMLElement* f) const {
  FunctionSpec s;
  s.type = f->Name();
  s.loc = loc(f);
  if (kUnsupportedFunctionTypes.count(s.type))
    throw InputError(s.loc, "function type '" + s.type + "' is not supported yet; supported: " +
                                kFunctionTypeList);
  if (!kFunctionTypes.count(s.type))
    throw InputError(s.loc, "unknown function type '" + s.type + "'; supported: " + kFunctionTypeList);
  if (s.type == "Constant") {
    s.value = xml::childDouble(file_, f, "value", 0.0);
  } else if (s.type == "LinearFunction" || s.type == "PolynomialFunction") {
    s.coefficients = xml::childDoubles(file_, f, "coefficients");
  } else if (s.type == "MultiplierFunction") {
    s.scale = xml::childDouble(file_, f, "scale", 1.0);
    const XMLElement* inner = xml::child(f, "function");
    if (!inner || !inner->FirstChildElement())
      throw InputError(s.loc, "MultiplierFunction has no <function>");
    s.inner = std::make_shared<FunctionSpec>(readFunctionElement(inner->FirstChildElement()));
  } else {
    s.x = xml::childDoubles(file_, f, "x");
    s.y = xml::childDoubles(file_, f, "y");
  }
  return s;
}

FunctionSpec Reader::readFunctionIn(const XMLElement* container) const {
  for (const XMLElement* c = container->FirstChildElement(); c; c = c->NextSiblingElement())
    if (isFunctionElement(c)) return readFunctionElement(c);
  throw InputError(loc(container), "expected a function element");
}

std::string Reader::coordinateFromPath(const std::string& path) const {
  auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// Resolves a socket path (absolute "/bodyset/x", "/ground", "/jointset/j/f", or a joint-local
// frame name) to the body it is fixed to, composing PhysicalOffsetFrame transforms.
FrameRef Reader::resolveFrame(const std::string& path, const SourceLoc& where,
                              const std::string& jointContext, int depth) const {
  if (depth > 16) throw InputError(where, "frame '" + path + "' is defined in a cycle");
  std::string p = path;
  while (p.size() > 1 && p.back() == '/') p.pop_back();
  if (p == "/ground" || p == "ground" || p == "../ground" || p == "../../ground") return FrameRef{"ground"};
  const std::string bodyset = "/bodyset/";
  if (p.rfind(bodyset, 0) == 0 && p.find('/', bodyset.size()) == std::string::npos) {
    std::string b = p.substr(bodyset.size());
    if (!bodyNames_.count(b)) throw InputError(where, "frame '" + path + "' names a missing body '" + b + "'");
    return FrameRef{b};
  }
  // Relative forms OpenSim 4 writes for path points: "../../../bodyset/x" etc.
  auto bs = p.find("bodyset/");
  if (p.rfind("..", 0) == 0 && bs != std::string::npos)
    return resolveFrame("/" + p.substr(bs), where, jointContext, depth + 1);
  std::string key = p;
  if (p.find('/') == std::string::npos && !jointContext.empty()) key = "/jointset/" + jointContext + "/" + p;
  auto it = frames_.find(key);
  if (it == frames_.end()) {
    if (bodyNames_.count(p)) return FrameRef{p};  // bare body name (tolerated)
    throw InputError(where, "frame '" + path + "' does not exist");
  }
  FrameRef parent = resolveFrame(it->second.parentPath, it->second.loc, jointContext, depth + 1);
  // Compose X_BF = X_BP * X_PF.
  auto rot = [](const Eigen::Vector3d& a) {
    return (Eigen::AngleAxisd(a.x(), Eigen::Vector3d::UnitX()) *
            Eigen::AngleAxisd(a.y(), Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(a.z(), Eigen::Vector3d::UnitZ())).toRotationMatrix();
  };
  Eigen::Matrix3d R_BP = rot(parent.orientation);
  Eigen::Matrix3d R_BF = R_BP * rot(it->second.orientation);
  FrameRef out{parent.body};
  out.translation = parent.translation + R_BP * it->second.translation;
  // Back to body-fixed XYZ angles: R = Rx(a) Ry(b) Rz(c).
  double b = std::asin(std::max(-1.0, std::min(1.0, R_BF(0, 2))));
  double a = std::atan2(-R_BF(1, 2), R_BF(2, 2));
  double c = std::atan2(-R_BF(0, 1), R_BF(0, 0));
  out.orientation = Eigen::Vector3d(a, b, c);
  return out;
}

void Reader::readBodies(const XMLElement* set) {
  for (const XMLElement* e : xml::setObjects(set)) {
    if (std::string(e->Name()) != "Body") throw InputError(loc(e), "unknown element in BodySet (expected Body)");
    BodySpec b;
    b.name = xml::nameAttr(e);
    b.loc = loc(e);
    if (b.name.empty()) throw InputError(b.loc, "Body has no name");
    if (b.name == "ground" || bodyNames_.count(b.name)) throw InputError(b.loc, "duplicate body name '" + b.name + "'");
    b.mass = xml::childDouble(file_, e, "mass", 0.0);
    if (b.mass < 0) throw InputError(loc(xml::child(e, "mass")), "body '" + b.name + "' has negative mass");
    b.massCenter = vec3(e, "mass_center", Eigen::Vector3d::Zero());
    std::vector<double> in = xml::childDoubles(file_, e, "inertia", -1);
    if (!in.empty() && in.size() != 6)
      throw InputError(loc(xml::child(e, "inertia")), "expected 6 inertia values (xx yy zz xy xz yz), got " +
                                                          std::to_string(in.size()));
    for (size_t i = 0; i < in.size(); ++i) b.inertia[i] = in[i];
    b.inertiaLoc = xml::child(e, "inertia") ? loc(xml::child(e, "inertia")) : b.loc;
    // Offset frames declared on the body (components) and attached geometry.
    if (const XMLElement* ag = xml::child(e, "attached_geometry"))
      for (const XMLElement* g = ag->FirstChildElement(); g; g = g->NextSiblingElement()) {
        GeometrySpec gs;
        gs.type = g->Name();
        gs.meshFile = xml::childText(g, "mesh_file");
        gs.scale = vec3(g, "scale_factors", Eigen::Vector3d::Ones());
        gs.frame = FrameRef{b.name};
        b.geometry.push_back(gs);
      }
    if (const XMLElement* ws = xml::child(e, "WrapObjectSet")) readWrapObjectSet(file_, ws, b.name, spec_.wrapObjects);
    bodyNames_.insert(b.name);
    spec_.bodies.push_back(std::move(b));
  }
}

void Reader::readJoint(const XMLElement* j) {
  JointSpec js;
  js.name = xml::nameAttr(j);
  js.type = j->Name();
  js.loc = loc(j);
  if (!kJointTypes.count(js.type))
    throw InputError(js.loc, "unknown joint type '" + js.type + "'; supported: CustomJoint, PinJoint, "
                             "WeldJoint, FreeJoint, BallJoint, SliderJoint, UniversalJoint");
  if (js.name.empty()) throw InputError(js.loc, "joint has no name");
  static const std::map<std::string, JointType> kinds = {
      {"CustomJoint", JointType::Custom}, {"PinJoint", JointType::Pin},   {"WeldJoint", JointType::Weld},
      {"FreeJoint", JointType::Free},     {"BallJoint", JointType::Ball}, {"SliderJoint", JointType::Slider},
      {"UniversalJoint", JointType::Universal}};
  js.kind = kinds.at(js.type);

  // Frames owned by the joint.
  if (const XMLElement* fr = xml::child(j, "frames"))
    for (const XMLElement* f = fr->FirstChildElement(); f; f = f->NextSiblingElement()) {
      if (std::string(f->Name()) != "PhysicalOffsetFrame")
        throw InputError(loc(f), "unsupported frame type (expected PhysicalOffsetFrame)");
      RawFrame rf;
      const XMLElement* sp = xml::requireChild(file_, f, "socket_parent");
      rf.loc = loc(sp);
      rf.parentPath = xml::text(sp);
      rf.translation = vec3(f, "translation", Eigen::Vector3d::Zero());
      rf.orientation = vec3(f, "orientation", Eigen::Vector3d::Zero());
      frames_["/jointset/" + js.name + "/" + xml::nameAttr(f)] = rf;
    }
  const XMLElement* pf = xml::requireChild(file_, j, "socket_parent_frame");
  const XMLElement* cf = xml::requireChild(file_, j, "socket_child_frame");
  js.parent = resolveFrame(xml::text(pf), loc(pf), js.name);
  js.child = resolveFrame(xml::text(cf), loc(cf), js.name);
  if (js.child.body == "ground") throw InputError(loc(cf), "joint '" + js.name + "' has ground as its child");
  if (js.child.body == js.parent.body)
    throw InputError(loc(cf), "joint '" + js.name + "' connects body '" + js.child.body + "' to itself");

  // Coordinates owned by the joint.
  if (const XMLElement* cs = xml::child(j, "coordinates"))
    for (const XMLElement* c = cs->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (std::string(c->Name()) != "Coordinate") throw InputError(loc(c), "unknown element in <coordinates>");
      CoordinateSpec co;
      co.name = xml::nameAttr(c);
      co.loc = loc(c);
      co.joint = js.name;
      if (co.name.empty()) throw InputError(co.loc, "Coordinate has no name");
      for (const auto& other : spec_.coordinates)
        if (other.name == co.name) throw InputError(co.loc, "duplicate coordinate name '" + co.name + "'");
      co.defaultValue = xml::childDouble(file_, c, "default_value", 0.0);
      co.defaultSpeed = xml::childDouble(file_, c, "default_speed_value", 0.0);
      std::vector<double> range = xml::childDoubles(file_, c, "range", -1);
      if (!range.empty()) {
        if (range.size() != 2) throw InputError(loc(xml::child(c, "range")), "expected 2 numbers (min max)");
        if (range[0] > range[1])
          throw InputError(loc(xml::child(c, "range")), "coordinate '" + co.name + "' has range min " +
                                                             num(range[0]) + " > max " + num(range[1]));
        co.rangeMin = range[0];
        co.rangeMax = range[1];
      }
      co.clamped = xml::childBool(file_, c, "clamped", false);
      co.locked = xml::childBool(file_, c, "locked", false);
      js.coordinates.push_back(co.name);
      spec_.coordinates.push_back(co);
    }

  // Spatial transform (CustomJoint) and coordinate motion types.
  auto setMotion = [&](const std::string& name, MotionType t) {
    for (auto& c : spec_.coordinates)
      if (c.name == name) c.motionType = t;
  };
  size_t expected = 0;
  switch (js.kind) {
    case JointType::Weld: expected = 0; break;
    case JointType::Pin: case JointType::Slider: expected = 1; break;
    case JointType::Universal: expected = 2; break;
    case JointType::Ball: expected = 3; break;
    case JointType::Free: expected = 6; break;
    default: expected = js.coordinates.size();
  }
  if (js.coordinates.size() != expected)
    throw InputError(js.loc, js.type + " '" + js.name + "' expects " + std::to_string(expected) +
                                 " coordinates, got " + std::to_string(js.coordinates.size()));
  if (js.kind == JointType::Pin) setMotion(js.coordinates[0], MotionType::Rotational);
  if (js.kind == JointType::Slider) setMotion(js.coordinates[0], MotionType::Translational);
  if (js.kind == JointType::Universal)
    for (const auto& c : js.coordinates) setMotion(c, MotionType::Rotational);
  if (js.kind == JointType::Ball || js.kind == JointType::Free)
    for (size_t i = 0; i < js.coordinates.size(); ++i)
      setMotion(js.coordinates[i], i < 3 ? MotionType::Rotational : MotionType::Translational);
  if (js.kind == JointType::Custom) {
    const XMLElement* st = xml::requireChild(file_, j, "SpatialTransform");
    static const char* axisNames[6] = {"rotation1", "rotation2", "rotation3",
                                       "translation1", "translation2", "translation3"};
    std::set<std::string> typed;
    int found = 0;
    for (const XMLElement* ta = st->FirstChildElement("TransformAxis"); ta; ta = ta->NextSiblingElement("TransformAxis")) {
      std::string an = xml::nameAttr(ta);
      int idx = -1;
      for (int i = 0; i < 6; ++i)
        if (an == axisNames[i]) idx = i;
      if (idx < 0) throw InputError(loc(ta), "TransformAxis name must be rotation1..3 or translation1..3, got '" + an + "'");
      ++found;
      TransformAxisSpec& ax = js.transform[idx];
      ax.loc = loc(ta);
      std::string coordText = xml::childText(ta, "coordinates");
      std::istringstream is(coordText);
      std::string cn;
      while (is >> cn) {
        if (std::find(js.coordinates.begin(), js.coordinates.end(), cn) == js.coordinates.end())
          throw InputError(loc(xml::child(ta, "coordinates")),
                           "TransformAxis uses coordinate '" + cn + "' that joint '" + js.name + "' does not own");
        ax.coordinates.push_back(cn);
      }
      ax.axis = vec3(ta, "axis", Eigen::Vector3d::UnitX());
      if (ax.axis.norm() < 1e-12) throw InputError(loc(xml::child(ta, "axis")), "axis is zero");
      ax.axis.normalize();
      for (const XMLElement* c = ta->FirstChildElement(); c; c = c->NextSiblingElement())
        if (isFunctionElement(c)) {
          ax.function = readFunctionElement(c);
          ax.hasFunction = true;
        }
      if (!ax.hasFunction && !ax.coordinates.empty()) {
        // OpenSim's default for an axis with a coordinate is the identity LinearFunction.
        ax.function.type = "LinearFunction";
        ax.function.coefficients = {1, 0};
        ax.function.loc = ax.loc;
        ax.hasFunction = true;
      }
      if (ax.coordinates.size() > 1) throw InputError(ax.loc, "TransformAxis functions of more than one coordinate are not supported yet");
      // The first axis that uses a coordinate sets its motion type, as OpenSim does.
      if (ax.coordinates.size() == 1 && !typed.count(ax.coordinates[0])) {
        typed.insert(ax.coordinates[0]);
        bool linear = ax.function.type == "LinearFunction";
        setMotion(ax.coordinates[0], !linear ? MotionType::Coupled
                                   : idx < 3 ? MotionType::Rotational : MotionType::Translational);
      }
    }
    (void)found;
    for (const auto& c : js.coordinates)
      if (!typed.count(c)) throw InputError(js.loc, "coordinate '" + c + "' of joint '" + js.name + "' is used by no TransformAxis");
  }
  for (const auto& other : spec_.joints)
    if (other.name == js.name) throw InputError(js.loc, "duplicate joint name '" + js.name + "'");
  spec_.joints.push_back(std::move(js));
}

void Reader::readJoints(const XMLElement* set) {
  for (const XMLElement* j : xml::setObjects(set)) readJoint(j);
}

void Reader::readConstraints(const XMLElement* set) {
  for (const XMLElement* c : xml::setObjects(set)) {
    ConstraintSpec cs;
    cs.type = c->Name();
    cs.name = xml::nameAttr(c);
    cs.loc = loc(c);
    if (cs.type != "CoordinateCouplerConstraint")
      throw InputError(cs.loc, "unsupported constraint type (supported: CoordinateCouplerConstraint)");
    cs.enforced = xml::childBool(file_, c, "isEnforced", true);
    std::istringstream is(xml::childText(c, "independent_coordinate_names"));
    std::string n;
    while (is >> n) cs.independentCoordinates.push_back(n);
    cs.dependentCoordinate = xml::childText(c, "dependent_coordinate_name");
    cs.scaleFactor = xml::childDouble(file_, c, "scale_factor", 1.0);
    const XMLElement* f = xml::requireChild(file_, c, "coupled_coordinates_function");
    if (!f->FirstChildElement()) throw InputError(loc(f), "coupled_coordinates_function is empty");
    cs.function = readFunctionElement(f->FirstChildElement());
    if (cs.independentCoordinates.size() != 1)
      throw InputError(cs.loc, "CoordinateCouplerConstraint needs exactly one independent coordinate (got " +
                                   std::to_string(cs.independentCoordinates.size()) + ")");
    spec_.constraints.push_back(std::move(cs));
  }
}

void Reader::flattenProperties(const XMLElement* e, const std::string& prefix, PropertyMap& out) {
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    std::string n = c->Name();
    if (n == "GeometryPath") continue;
    if (c->FirstChildElement()) {
      flattenProperties(c, prefix + n + ".", out);
    } else {
      out.values[prefix + n] = PropertyValue{xml::text(c), c->GetLineNum()};
    }
  }
}

void Reader::readGeometryPath(const XMLElement* gp, GeometryPathSpec& path, const std::string& muscle) {
  path.loc = loc(gp);
  const XMLElement* pps = xml::requireChild(file_, gp, "PathPointSet");
  for (const XMLElement* p : xml::setObjects(pps)) {
    PathPointSpec pt;
    std::string t = p->Name();
    pt.loc = loc(p);
    pt.name = xml::nameAttr(p);
    if (!kPathPointTypes.count(t))
      throw InputError(pt.loc, "unknown path point type '" + t + "' in muscle '" + muscle +
                                   "' (supported: PathPoint, ConditionalPathPoint, MovingPathPoint)");
    const XMLElement* pf = xml::requireChild(file_, p, "socket_parent_frame");
    pt.frame = resolveFrame(xml::text(pf), loc(pf));
    if (t == "MovingPathPoint") {
      pt.kind = PathPointKind::Moving;
      static const char* locs[3] = {"x_location", "y_location", "z_location"};
      static const char* socks[3] = {"socket_x_coordinate", "socket_y_coordinate", "socket_z_coordinate"};
      for (int i = 0; i < 3; ++i) {
        const XMLElement* fe = xml::child(p, locs[i]);
        if (fe) {
          pt.locationFunctions[i] = readFunctionIn(fe);
          pt.locationCoordinates[i] = coordinateFromPath(xml::childText(p, socks[i]));
          if (pt.locationCoordinates[i].empty())
            throw InputError(loc(fe), "MovingPathPoint '" + pt.name + "' has " + locs[i] + " but no " + socks[i]);
        } else {
          pt.locationFunctions[i].type = "Constant";
          pt.locationFunctions[i].value = 0;
          pt.locationFunctions[i].loc = pt.loc;
        }
      }
    } else {
      pt.location = vec3(p, "location", Eigen::Vector3d::Zero());
      if (t == "ConditionalPathPoint") {
        pt.kind = PathPointKind::Conditional;
        pt.coordinate = coordinateFromPath(xml::text(xml::requireChild(file_, p, "socket_coordinate")));
        std::vector<double> r = xml::childDoubles(file_, p, "range", 2);
        if (r.empty()) throw InputError(pt.loc, "ConditionalPathPoint '" + pt.name + "' has no <range>");
        if (r[0] > r[1]) throw InputError(loc(xml::child(p, "range")), "range min > max");
        pt.rangeMin = r[0];
        pt.rangeMax = r[1];
      }
    }
    path.points.push_back(std::move(pt));
  }
  if (const XMLElement* pws = xml::child(gp, "PathWrapSet"))
    path.wraps = readPathWrapSet(file_, pws, muscle);
  if (path.points.size() < 2)
    throw InputError(path.loc, "muscle '" + muscle + "' has a path with " + std::to_string(path.points.size()) +
                                   " point(s); at least 2 are needed");
}

void Reader::readForces(const XMLElement* set) {
  std::set<std::string> names;
  for (const XMLElement* f : xml::setObjects(set)) {
    ForceSpec fs;
    fs.type = f->Name();
    fs.name = xml::nameAttr(f);
    fs.loc = loc(f);
    if (fs.name.empty()) throw InputError(fs.loc, "force has no name");
    if (!names.insert(fs.name).second) throw InputError(fs.loc, "duplicate force name '" + fs.name + "'");
    fs.properties.loc = fs.loc;
    flattenProperties(f, "", fs.properties);
    fs.appliesForce = fs.properties.getBool("appliesForce", true);
    if (const XMLElement* gp = xml::child(f, "GeometryPath")) {
      fs.isMuscle = true;
      readGeometryPath(gp, fs.path, fs.name);
    }
    spec_.forces.push_back(std::move(fs));
  }
}

ModelSpec Reader::read(const std::string& text) {
  tinyxml2::XMLDocument doc;
  xml::parseText(doc, text, file_);
  const XMLElement* root = doc.RootElement();
  if (std::string(root->Name()) != "OpenSimDocument")
    throw InputError(loc(root), "not an OpenSim document (root element must be OpenSimDocument)");
  int version = root->IntAttribute("Version", 0);
  if (version < 20000)
    throw InputError(loc(root), "OpenSim document version " + std::to_string(version) +
                                    " is not supported (need 20000 or later; convert it with OpenSim 4)");
  const XMLElement* m = xml::requireChild(file_, root, "Model");
  // OpenSim 2.x/3.x layout (joints inside bodies, isDisabled, ...) -> 4.0, as OpenSim 4 does on load.
  if (version < 40000) upgradeOsim30(doc, const_cast<XMLElement*>(m), file_);
  spec_.name = xml::nameAttr(m);
  spec_.file = file_;
  spec_.credits = xml::childText(m, "credits");
  spec_.publications = xml::childText(m, "publications");
  spec_.gravity = vec3(m, "gravity", Eigen::Vector3d(0, -9.80665, 0));

  static const std::set<std::string> known = {
      "Ground", "gravity", "credits", "publications", "length_units", "force_units", "BodySet", "JointSet",
      "ConstraintSet", "ForceSet", "MarkerSet", "ContactGeometrySet", "ControllerSet", "ComponentSet",
      "ProbeSet", "defaults", "assembly_accuracy", "WrapObjectSet"};
  for (const XMLElement* c = m->FirstChildElement(); c; c = c->NextSiblingElement())
    if (!known.count(c->Name())) throw InputError(loc(c), "unknown element in <Model>");

  if (const XMLElement* g = xml::child(m, "Ground"))
    if (const XMLElement* ws = xml::child(g, "WrapObjectSet")) readWrapObjectSet(file_, ws, "ground", spec_.wrapObjects);
  if (const XMLElement* bs = xml::child(m, "BodySet")) readBodies(bs);
  if (const XMLElement* js = xml::child(m, "JointSet")) readJoints(js);
  if (const XMLElement* cs = xml::child(m, "ConstraintSet")) readConstraints(cs);
  if (const XMLElement* fs = xml::child(m, "ForceSet")) readForces(fs);
  if (const XMLElement* ms = xml::child(m, "MarkerSet"))
    spec_.markers = readMarkerSet(file_, ms, [this](const std::string& p, const SourceLoc& l) { return resolveFrame(p, l); });
  for (const char* setName : {"ContactGeometrySet", "ControllerSet", "ComponentSet", "ProbeSet"})
    if (const XMLElement* s = xml::child(m, setName))
      for (const XMLElement* o : xml::setObjects(s)) spec_.ignored.push_back({o->Name(), xml::nameAttr(o), loc(o)});

  return std::move(spec_);
}

}  // namespace

ModelSpec readOsim(const std::string& path) { return Reader(path).read(xml::readFile(path)); }

ModelSpec readOsimText(const std::string& text, const std::string& label) { return Reader(label).read(text); }

}  // namespace gaitapp
