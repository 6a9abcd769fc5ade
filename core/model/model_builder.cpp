// Compiles a ModelSpec into the Simbody system (the only place that turns spec into Simbody).
#include <algorithm>

#include "core/common/simtk_eigen.h"
#include <cmath>
#include <cstdio>
#include <deque>
#include <map>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "core/common/registry.h"
#include "core/model/custom_joint_mobilizer.h"
#include "core/model/model.h"
#include "core/model/osim_reader.h"

namespace gaitapp {

namespace {

// Start of the message of an InputError made from an escaped SimTK exception.
constexpr const char* kSimbodyRejected = "Simbody rejected this element: ";

SimTK::Rotation rotationXYZ(const Eigen::Vector3d& a) {
  return SimTK::Rotation(SimTK::BodyRotationSequence, a.x(), SimTK::XAxis, a.y(), SimTK::YAxis, a.z(),
                         SimTK::ZAxis);
}

SimTK::Transform transformOf(const FrameRef& f) {
  return SimTK::Transform(rotationXYZ(f.orientation),
                          SimTK::Vec3(f.translation.x(), f.translation.y(), f.translation.z()));
}


SimTK::Vec3 toVec3(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }

// q_dep - f(q_indep) = 0 as a SimTK function of (q_indep, q_dep).
class CouplerFunction : public SimTK::Function {
 public:
  explicit CouplerFunction(std::shared_ptr<const Function1D> f) : f_(std::move(f)) {}
  SimTK::Real calcValue(const SimTK::Vector& x) const override { return x[1] - f_->value(x[0]); }
  SimTK::Real calcDerivative(const SimTK::Array_<int>& d, const SimTK::Vector& x) const override {
    if (d.size() == 1) return d[0] == 0 ? -f_->deriv1(x[0]) : 1.0;
    if (d.size() == 2 && d[0] == 0 && d[1] == 0) return -f_->deriv2(x[0]);
    return 0.0;
  }
  int getArgumentSize() const override { return 2; }
  int getMaxDerivativeOrder() const override { return 2; }

 private:
  std::shared_ptr<const Function1D> f_;
};

// Simbody's FunctionBased mobilizer asserts (aborts) unless the three axes of a group are
// pairwise non-colinear: |a x b| > 1e-5 for unit axes (MobilizedBodyImpl.h).
constexpr double kColinearTol = 1e-5;

// First pair (i, j) of colinear axes in a group, or (-1, -1).
std::pair<int, int> colinearPair(const std::array<TransformAxisSpec, 6>& t, int start) {
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      if (!(t[start + i].axis.cross(t[start + j].axis).norm() > kColinearTol)) return {start + i, start + j};
  return {-1, -1};
}

// Makes the axes of one group (rotations or translations) linearly independent, as OpenSim's
// SpatialTransform does: axes that no coordinate drives are replaced by orthogonal ones.
void makeIndependent(std::array<TransformAxisSpec, 6>& t, int start) {
  Eigen::Matrix3d A;
  for (int i = 0; i < 3; ++i) A.col(i) = t[start + i].axis;
  if (std::abs(A.determinant()) > 1e-6 && colinearPair(t, start).first < 0) return;
  std::vector<int> used, free;
  for (int i = 0; i < 3; ++i) (t[start + i].coordinates.empty() ? free : used).push_back(start + i);
  std::vector<Eigen::Vector3d> basis;
  for (int i : used) basis.push_back(t[i].axis);
  for (int i : free) {
    Eigen::Vector3d cand;
    if (basis.empty()) cand = Eigen::Vector3d::UnitX();
    else if (basis.size() == 1 || !(basis[0].cross(basis[1]).norm() > kColinearTol)) cand = basis[0].unitOrthogonal();
    else cand = basis[0].cross(basis[1]).normalized();
    t[i].axis = cand;
    basis.push_back(cand);
  }
}

void checkInertia(const BodySpec& b) {
  const SourceLoc& where = b.inertiaLoc.file.empty() ? b.loc : b.inertiaLoc;
  const auto& I = b.inertia;
  // Simbody (built with its debug checks, as Debian ships it) rejects a massless body with
  // inertia; OpenSim's release build would silently accept it.
  bool zeroInertia = std::all_of(I.begin(), I.end(), [](double v) { return v == 0; });
  if (b.mass == 0 && !zeroInertia)
    throw InputError(where, "body '" + b.name + "' has zero mass but a non-zero inertia; give it a mass "
                            "or set its inertia to 0 0 0 0 0 0");
  Eigen::Matrix3d M;
  M << I[0], I[3], I[4], I[3], I[1], I[5], I[4], I[5], I[2];
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(M);
  Eigen::Vector3d ev = es.eigenvalues();
  if (!ev.allFinite())
    throw InputError(where, "body '" + b.name + "' has an inertia too large to handle (principal moments overflow)");
  double tol = 1e-9 * std::max(1.0, ev.cwiseAbs().maxCoeff());
  // OpenSim (a release build of Simbody) accepts inertias that break the triangle
  // inequality (leg6dof9musc's toes do), so only positive semi-definiteness is required.
  if (ev.minCoeff() < -tol)
    throw InputError(where, "body '" + b.name + "' has an inertia that is not positive semi-definite "
                            "(principal moments " +
                                std::to_string(ev(0)) + ", " + std::to_string(ev(1)) + ", " +
                                std::to_string(ev(2)) + ")");
}

// Central inertia as Simbody accepts it. Debian's Simbody keeps its debug checks on and
// rejects inertias that break the triangle inequality, which OpenSim's release build
// accepts (leg6dof9musc's toes: 0 0 9.0e-4). Such an inertia is made physical with the
// smallest change: in its principal frame the two small moments are raised equally until
// the largest equals their sum. The change is reported as a model warning.
SimTK::Inertia physicalInertia(const BodySpec& b, std::vector<std::string>& warnings) {
  // A massless body has zero inertia (checkInertia), and Simbody requires exactly zero.
  if (b.mass == 0) return SimTK::Inertia(0.0);
  const auto& I = b.inertia;
  Eigen::Matrix3d M;
  M << I[0], I[3], I[4], I[3], I[1], I[5], I[4], I[5], I[2];
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(M);
  Eigen::Vector3d ev = es.eigenvalues().cwiseMax(0.0);  // ascending
  // Equality (a thin rod or plate, like gait2392's toes) is physical and left alone.
  double excess = ev(2) - ev(0) - ev(1);
  if (excess > 1e-12 * std::max(ev(2), 1e-12)) {
    double d = 0.5 * excess * (1 + 1e-9);
    ev(0) += d;
    ev(1) += d;
    M = es.eigenvectors() * ev.asDiagonal() * es.eigenvectors().transpose();
    warnings.push_back("body '" + b.name + "': inertia raised by " + std::to_string(d) +
                       " kg m^2 on its two smaller principal axes to satisfy the triangle inequality");
  }
  return SimTK::Inertia(SimTK::Vec3(M(0, 0), M(1, 1), M(2, 2)), SimTK::Vec3(M(0, 1), M(0, 2), M(1, 2)));
}

// The inertia about the body origin that Simbody stores. Simbody shifts it back to the mass
// centre (MassProperties::calcCentralInertia) and checks the result; when the shift term
// m |c|^2 dwarfs the central inertia (a hostile mass of 1e20 kg, a mass centre 1e20 m away),
// rounding loses the inertia and Simbody would reject it deep inside the build. The round
// trip is done here first, so the error names the body, its mass and mass centre.
SimTK::Inertia originInertia(const BodySpec& b, const SimTK::Vec3& com, const SimTK::Inertia& Icom) {
  auto formatNumber = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return std::string(buf);
  };
  SimTK::Inertia Io = Icom.shiftFromMassCenter(com, b.mass);
  try {
    SimTK::Inertia back = Io;
    back -= SimTK::Inertia(com, b.mass);
  } catch (const SimTK::Exception::Base&) {
    const SourceLoc& where = b.inertiaLoc.file.empty() ? b.loc : b.inertiaLoc;
    throw InputError(where, "body '" + b.name + "': mass " + formatNumber(b.mass) + " kg at mass_center " +
                                formatNumber(com[0]) + " " + formatNumber(com[1]) + " " + formatNumber(com[2]) +
                                " m is too large for its inertia: the shift to the body origin loses the "
                                "inertia to rounding");
  }
  return Io;
}

}  // namespace

class ModelBuilder {
 public:
  ModelBuilder(ModelSpec spec, const Registry& registry, const ModelBuildOptions& options)
      : registry_(registry), options_(options) {
    model_.reset(new Model());
    model_->spec_ = std::move(spec);
  }

  // Builds the model. Every input Simbody would reject is validated first with a located
  // InputError; a SimTK exception that still escapes becomes an InputError at the element
  // being compiled, starting with kSimbodyRejected (fuzz_osim counts those as findings).
  std::unique_ptr<Model> build() {
    at_ = SourceLoc{model_->spec_.file, 0, ""};
    try {
      return buildUnchecked();
    } catch (const SimTK::Exception::Base& e) {
      std::string msg = e.getMessage();
      // Simbody messages span several lines; keep the one that says what failed.
      std::string line;
      for (size_t b = 0; b < msg.size();) {
        size_t n = msg.find('\n', b);
        std::string l = msg.substr(b, n == std::string::npos ? std::string::npos : n - b);
        if (l.find("SimTK Exception thrown") == std::string::npos && l.find_first_not_of(" \t") != std::string::npos) {
          line = l.substr(l.find_first_not_of(" \t"));
          break;
        }
        if (n == std::string::npos) break;
        b = n + 1;
      }
      throw InputError(at_, std::string(kSimbodyRejected) + line);
    }
  }

 private:
  std::unique_ptr<Model> buildUnchecked() {
    const ModelSpec& s = model_->spec_;
    model_->system_ = std::make_unique<SimTK::MultibodySystem>();
    model_->matter_ = std::make_unique<SimTK::SimbodyMatterSubsystem>(*model_->system_);
    model_->forces_ = std::make_unique<SimTK::GeneralForceSubsystem>(*model_->system_);
    SimTK::Force::UniformGravity gravity(*model_->forces_, *model_->matter_, toVec3(s.gravity));
    (void)gravity;
    buildTree();
    buildCoordinates();
    buildConstraints();
    buildWrapObjects();
    buildMuscles();
    at_ = SourceLoc{s.file, 0, "Model"};
    model_->system_->realizeTopology();
    SimTK::State st = model_->system_->getDefaultState();
    model_->matter_->setUseEulerAngles(st, true);
    model_->system_->realizeModel(st);
    model_->nq_ = st.getNQ();
    model_->nu_ = st.getNU();
    assignStateIndices(st);
    for (const auto& c : model_->coordinates_) st.updQ()[c.qIndex] = c.defaultValue;
    for (const auto& c : model_->coordinates_) st.updU()[c.uIndex] = c.defaultSpeed;
    model_->system_->realize(st, SimTK::Stage::Position);
    model_->totalMass_ = model_->matter_->calcSystemMass(st);
    model_->defaultState_ = st;
    return std::move(model_);
  }

  // Bodies in breadth-first order by tree level, like OpenSim's multibody graph.
  void buildTree() {
    const ModelSpec& s = model_->spec_;
    std::map<std::string, const BodySpec*> bodyByName;
    for (const auto& b : s.bodies) bodyByName[b.name] = &b;
    std::map<std::string, const JointSpec*> jointOfChild;
    for (const auto& j : s.joints) {
      for (const FrameRef* f : {&j.parent, &j.child})
        if (f->body != "ground" && !bodyByName.count(f->body))
          throw InputError(j.loc, "joint '" + j.name + "' names a missing body '" + f->body + "'");
      if (jointOfChild.count(j.child.body))
        throw InputError(j.loc, "body '" + j.child.body + "' is the child of two joints ('" +
                                    jointOfChild[j.child.body]->name + "' and '" + j.name +
                                    "'); closed loops are not supported");
      jointOfChild[j.child.body] = &j;
    }
    for (const auto& b : s.bodies)
      if (!jointOfChild.count(b.name))
        throw InputError(b.loc, "body '" + b.name + "' is not connected by any joint");

    model_->bodies_.push_back(BodyInfo{"ground", SimTK::GroundIndex});
    std::deque<std::string> queue{"ground"};
    std::map<std::string, int> index{{"ground", 0}};
    while (!queue.empty()) {
      std::string parent = queue.front();
      queue.pop_front();
      for (const auto& j : s.joints) {
        if (j.parent.body != parent) continue;
        const BodySpec& b = *bodyByName.at(j.child.body);
        addBody(b, j, index.at(parent));
        index[b.name] = static_cast<int>(model_->bodies_.size()) - 1;
        queue.push_back(b.name);
      }
    }
    for (const auto& b : s.bodies)
      if (!index.count(b.name))
        throw InputError(b.loc, "body '" + b.name + "' is not connected to ground (joint cycle)");
  }

  void addBody(const BodySpec& b, const JointSpec& j, int parentIndex) {
    at_ = j.loc;
    if (!(b.mass >= 0)) throw InputError(b.loc, "body '" + b.name + "' has invalid mass");
    checkInertia(b);
    SimTK::Vec3 com = toVec3(b.massCenter);
    SimTK::Inertia Icom = physicalInertia(b, model_->warnings_);
    SimTK::Body::Rigid body(SimTK::MassProperties(b.mass, com, originInertia(b, com, Icom)));
    SimTK::MobilizedBody& parent = model_->matter_->updMobilizedBody(model_->bodies_[parentIndex].mobod);
    SimTK::Transform X_PF = transformOf(j.parent), X_BM = transformOf(j.child);
    SimTK::MobilizedBodyIndex mi;
    switch (j.kind) {
      case JointType::Weld: mi = SimTK::MobilizedBody::Weld(parent, X_PF, body, X_BM).getMobilizedBodyIndex(); break;
      case JointType::Pin: mi = SimTK::MobilizedBody::Pin(parent, X_PF, body, X_BM).getMobilizedBodyIndex(); break;
      case JointType::Slider: mi = SimTK::MobilizedBody::Slider(parent, X_PF, body, X_BM).getMobilizedBodyIndex(); break;
      case JointType::Ball: mi = SimTK::MobilizedBody::Ball(parent, X_PF, body, X_BM).getMobilizedBodyIndex(); break;
      // OpenSim's UniversalJoint is Simbody's Universal: about x of the parent frame, then the new y.
      case JointType::Universal:
        mi = SimTK::MobilizedBody::Universal(parent, X_PF, body, X_BM).getMobilizedBodyIndex();
        break;
      case JointType::Free: mi = SimTK::MobilizedBody::Free(parent, X_PF, body, X_BM).getMobilizedBodyIndex(); break;
      case JointType::Custom: mi = addCustom(parent, X_PF, body, X_BM, j); break;
      default: throw InputError(j.loc, "joint type not supported");
    }
    BodyInfo info{b.name, mi, b.mass, b.massCenter, parentIndex, j.name};
    model_->bodies_.push_back(info);
  }

  SimTK::MobilizedBodyIndex addCustom(SimTK::MobilizedBody& parent, const SimTK::Transform& X_PF,
                                      const SimTK::Body& body, const SimTK::Transform& X_BM, const JointSpec& j) {
    std::array<TransformAxisSpec, 6> t = j.transform;
    makeIndependent(t, 0);
    makeIndependent(t, 3);
    static const char* axisNames[6] = {"rotation1", "rotation2", "rotation3",
                                       "translation1", "translation2", "translation3"};
    for (int start : {0, 3}) {
      auto [a, b] = colinearPair(t, start);
      if (a >= 0)
        throw InputError(t[b].loc.file.empty() ? j.loc : t[b].loc,
                         "CustomJoint '" + j.name + "': the " + axisNames[a] + " and " + axisNames[b] +
                             " axes are parallel; the axes of a group must be independent");
    }
    // Each axis: its function of (at most) one joint coordinate, or a constant.
    std::array<CustomJointAxis, 6> axes;
    for (int i = 0; i < 6; ++i) {
      CustomJointAxis& a = axes[i];
      a.direction = toVec3(t[i].axis);
      if (t[i].coordinates.empty()) {
        if (t[i].hasFunction) {
          // An axis with no coordinate holds a constant (OpenSim evaluates it with no argument).
          std::unique_ptr<Function1D> f = makeFunction(t[i].function);
          if (f->deriv1(0.0) != 0.0 || f->deriv2(0.0) != 0.0)
            throw InputError(t[i].function.loc, "a TransformAxis without coordinates must have a constant function");
          a.constant = f->value(0.0);
        }
      } else {
        GAITAPP_DEMAND(t[i].coordinates.size() == 1, "the reader allows one coordinate per TransformAxis");
        const auto it = std::find(j.coordinates.begin(), j.coordinates.end(), t[i].coordinates[0]);
        GAITAPP_DEMAND(it != j.coordinates.end(), "the reader checks TransformAxis coordinates");
        a.mobility = static_cast<int>(it - j.coordinates.begin());
        a.function = makeFunction(t[i].function);
      }
    }
    const int nu = static_cast<int>(j.coordinates.size());
    if (!options_.simbodyFunctionBased) return addCustomJointMobilizer(parent, X_PF, body, X_BM, nu, axes, options_.exactCustomJointHDot);
    // The same joint as Simbody's FunctionBased mobilizer.
    std::vector<const SimTK::Function*> functions;
    std::vector<std::vector<int>> coordIndices;
    std::vector<SimTK::Vec3> directions;
    for (const CustomJointAxis& a : axes) {
      if (a.mobility < 0) {
        functions.push_back(new SimTK::Function::Constant(a.constant, 0));
        coordIndices.emplace_back();
      } else {
        functions.push_back(makeSimTKFunction(a.function));
        coordIndices.push_back({a.mobility});
      }
      directions.push_back(a.direction);
    }
    SimTK::MobilizedBody::FunctionBased mb(parent, X_PF, body, X_BM, nu, functions, coordIndices, directions);
    return mb.getMobilizedBodyIndex();
  }

  void buildCoordinates() {
    const ModelSpec& s = model_->spec_;
    for (const auto& c : s.coordinates) {
      CoordinateInfo ci;
      ci.name = c.name;
      ci.motionType = c.motionType;
      ci.defaultValue = c.defaultValue;
      ci.defaultSpeed = c.defaultSpeed;
      ci.rangeMin = c.rangeMin;
      ci.rangeMax = c.rangeMax;
      ci.locked = c.locked;
      ci.clamped = c.clamped;
      for (int b = 1; b < model_->nbody(); ++b)
        if (model_->bodies_[b].joint == c.joint) ci.body = b;
      GAITAPP_DEMAND(ci.body > 0, "coordinate without a body");
      model_->coordinates_.push_back(ci);
    }
  }

  void buildConstraints() {
    for (const auto& cs : model_->spec_.constraints) {
      int ind = model_->coordinateIndex(cs.independentCoordinates[0]);
      int dep = model_->coordinateIndex(cs.dependentCoordinate);
      if (ind < 0) throw InputError(cs.loc, "constraint '" + cs.name + "' names a missing coordinate '" + cs.independentCoordinates[0] + "'");
      if (dep < 0) throw InputError(cs.loc, "constraint '" + cs.name + "' names a missing coordinate '" + cs.dependentCoordinate + "'");
      if (!cs.enforced) continue;
      FunctionSpec fs = cs.function;
      if (cs.scaleFactor != 1.0) {
        FunctionSpec m;
        m.type = "MultiplierFunction";
        m.scale = cs.scaleFactor;
        m.inner = std::make_shared<FunctionSpec>(cs.function);
        m.loc = cs.function.loc;
        fs = m;
      }
      std::shared_ptr<const Function1D> f = makeFunction(fs);
      auto& d = model_->coordinates_[dep];
      d.independent = ind;
      d.coupling = f;
      d.motionType = MotionType::Coupled;
      const auto& ci = model_->coordinates_[ind];
      pendingCouplers_.push_back({ind, dep, f, cs.loc});
      (void)ci;
    }
    for (const auto& pc : pendingCouplers_) {
      at_ = pc.loc;
      std::vector<SimTK::MobilizedBodyIndex> mobods;
      std::vector<SimTK::MobilizerQIndex> qidx;
      for (int c : {pc.ind, pc.dep}) {
        const auto& ci = model_->coordinates_[c];
        const JointSpec& js = jointOf(ci);
        int k = static_cast<int>(std::find(js.coordinates.begin(), js.coordinates.end(), ci.name) - js.coordinates.begin());
        mobods.push_back(model_->bodies_[ci.body].mobod);
        qidx.push_back(SimTK::MobilizerQIndex(k));
      }
      SimTK::Constraint::CoordinateCoupler(*model_->matter_, new CouplerFunction(pc.f), mobods, qidx);
    }
  }

  const JointSpec& jointOf(const CoordinateInfo& ci) const {
    const std::string& jn = model_->bodies_[ci.body].joint;
    for (const auto& j : model_->spec_.joints)
      if (j.name == jn) return j;
    GAITAPP_DEMAND(false, "joint of coordinate not found");
    return model_->spec_.joints.front();
  }

  int bodyOrThrow(const std::string& name, const SourceLoc& loc, const std::string& what) const {
    int b = model_->bodyIndex(name);
    if (b < 0) throw InputError(loc, what + " names a missing body '" + name + "'");
    return b;
  }

  // Wrap surfaces in their bodies; quadrants as OpenSim's WrapObject reads them.
  void buildWrapObjects() {
    for (const auto& w : model_->spec_.wrapObjects) {
      CompiledWrapObject c;
      c.name = w.name;
      c.kind = w.kind;
      c.body = bodyOrThrow(w.body, w.loc, w.type + " '" + w.name + "'");
      SimTK::Transform X_BW = transformOf(FrameRef{w.body, w.translation, w.rotation});
      c.R_BW = toEigen(X_BW.R());
      c.p_BW = w.translation;
      c.active = w.active;
      if (w.quadrant != "all") {
        c.wrapSign = w.quadrant[0] == '-' ? -1 : 1;
        c.wrapAxis = w.quadrant[1] - 'x';
      }
      c.radius = w.radius;
      c.length = w.length;
      model_->wrapObjects_.push_back(std::move(c));
    }
  }

  // The PathWrapSet of muscle f, compiled against the wrap objects and its path points.
  std::vector<CompiledPathWrap> compilePathWraps(const ForceSpec& f) const {
    std::vector<CompiledPathWrap> out;
    const int npoints = static_cast<int>(f.path.points.size());
    for (const auto& pw : f.path.wraps) {
      CompiledPathWrap c;
      const auto& objs = model_->wrapObjects_;
      for (size_t i = 0; i < objs.size(); ++i)
        if (objs[i].name == pw.wrapObject) c.object = static_cast<int>(i);
      if (c.object < 0)
        throw InputError(pw.loc, "PathWrap of muscle '" + f.name + "' names a missing wrap object '" + pw.wrapObject + "'");
      const WrapObjectSpec& ws = model_->spec_.wrapObjects[c.object];
      if (ws.kind == WrapKind::Ellipsoid || ws.kind == WrapKind::Torus)
        throw InputError(pw.loc, "muscle '" + f.name + "' wraps over " + ws.type + " '" + ws.name +
                                     "': wrapping over " + ws.type + " is not supported yet (supported: WrapCylinder, WrapSphere)");
      c.rangeStart = pw.rangeStart < 1 ? 0 : pw.rangeStart - 1;
      c.rangeEnd = pw.rangeEnd < 1 ? npoints - 1 : pw.rangeEnd - 1;
      if (c.rangeStart >= npoints || c.rangeEnd >= npoints || c.rangeStart > c.rangeEnd)
        throw InputError(pw.loc, "PathWrap of muscle '" + f.name + "' has range " + std::to_string(pw.rangeStart) + " " +
                                     std::to_string(pw.rangeEnd) + " outside its " + std::to_string(npoints) + " path points");
      out.push_back(c);
    }
    return out;
  }

  void buildMuscles() {
    for (const auto& f : model_->spec_.forces) {
      at_ = f.loc;
      if (!f.isMuscle) {
        model_->otherForces_.push_back(f.type + " " + f.name);
        continue;
      }
      MuscleInfo mi;
      mi.name = f.name;
      mi.type = f.type;
      mi.appliesForce = f.appliesForce;
      mi.model = registry_.muscles.create(f.type, f.loc, f);
      std::vector<bool> spans(model_->coordinates_.size(), false);
      for (const auto& p : f.path.points) {
        CompiledPathPoint cp;
        cp.kind = p.kind;
        cp.body = bodyOrThrow(p.frame.body, p.loc, "path point '" + p.name + "'");
        SimTK::Transform X_BF = transformOf(p.frame);
        cp.R_BF = toEigen(X_BF.R());
        cp.p_BF = p.frame.translation;
        cp.location = cp.p_BF + cp.R_BF * p.location;
        if (p.kind == PathPointKind::Conditional) {
          cp.coordinate = model_->coordinateIndex(p.coordinate);
          if (cp.coordinate < 0)
            throw InputError(p.loc, "ConditionalPathPoint '" + p.name + "' names a missing coordinate '" + p.coordinate + "'");
          cp.rangeMin = p.rangeMin;
          cp.rangeMax = p.rangeMax;
        }
        if (p.kind == PathPointKind::Moving)
          for (int k = 0; k < 3; ++k) {
            cp.functions[k] = makeFunction(p.locationFunctions[k]);
            if (!p.locationCoordinates[k].empty()) {
              cp.functionCoordinates[k] = model_->coordinateIndex(p.locationCoordinates[k]);
              if (cp.functionCoordinates[k] < 0)
                throw InputError(p.loc, "MovingPathPoint '" + p.name + "' names a missing coordinate '" +
                                            p.locationCoordinates[k] + "'");
              spans[cp.functionCoordinates[k]] = true;
            }
          }
        mi.path.push_back(std::move(cp));
      }
      mi.wraps = compilePathWraps(f);
      // Coordinates between the path's bodies (any coordinate on the tree path between them),
      // the wrap surfaces' bodies included.
      std::vector<int> bodies;
      for (const auto& cp : mi.path) bodies.push_back(cp.body);
      for (const auto& w : mi.wraps) bodies.push_back(model_->wrapObjects_[w.object].body);
      for (size_t a = 0; a < bodies.size(); ++a)
        for (size_t b = a + 1; b < bodies.size(); ++b) markBetween(bodies[a], bodies[b], spans);
      for (size_t c = 0; c < spans.size(); ++c) {
        const auto& ci = model_->coordinates_[c];
        if (ci.independent >= 0 && spans[c]) spans[ci.independent] = true;
      }
      for (size_t c = 0; c < spans.size(); ++c) {
        const auto& ci = model_->coordinates_[c];
        if (ci.independent >= 0 && spans[ci.independent]) spans[c] = true;
      }
      for (size_t c = 0; c < spans.size(); ++c)
        if (spans[c]) mi.spannedCoordinates.push_back(static_cast<int>(c));
      model_->muscles_.push_back(std::move(mi));
    }
  }

  // Marks the coordinates of every joint on the tree path between bodies a and b.
  void markBetween(int a, int b, std::vector<bool>& spans) const {
    auto chain = [&](int x) {
      std::vector<int> c;
      for (; x > 0; x = model_->bodies_[x].parent) c.push_back(x);
      return c;
    };
    std::vector<int> ca = chain(a), cb = chain(b);
    std::vector<int> all;
    for (int x : ca)
      if (std::find(cb.begin(), cb.end(), x) == cb.end()) all.push_back(x);
    for (int x : cb)
      if (std::find(ca.begin(), ca.end(), x) == ca.end()) all.push_back(x);
    for (int x : all)
      for (size_t c = 0; c < model_->coordinates_.size(); ++c)
        if (model_->coordinates_[c].body == x) spans[c] = true;
  }

  void assignStateIndices(const SimTK::State& st) {
    for (auto& ci : model_->coordinates_) {
      const JointSpec& js = jointOf(ci);
      int k = static_cast<int>(std::find(js.coordinates.begin(), js.coordinates.end(), ci.name) - js.coordinates.begin());
      const SimTK::MobilizedBody& mb = model_->matter_->getMobilizedBody(model_->bodies_[ci.body].mobod);
      ci.qIndex = mb.getFirstQIndex(st) + k;
      ci.uIndex = mb.getFirstUIndex(st) + k;
    }
  }

  struct PendingCoupler {
    int ind, dep;
    std::shared_ptr<const Function1D> f;
    SourceLoc loc;  // the constraint element
  };
  const Registry& registry_;
  SourceLoc at_;  // element being compiled (for errors Simbody raises)
  ModelBuildOptions options_;
  std::unique_ptr<Model> model_;
  std::vector<PendingCoupler> pendingCouplers_;
};

std::unique_ptr<Model> Model::build(ModelSpec spec, const Registry& registry, const ModelBuildOptions& options) {
  return ModelBuilder(std::move(spec), registry, options).build();
}

std::unique_ptr<Model> loadModel(const std::string& path, const Registry& registry, const ModelBuildOptions& options) {
  return Model::build(readOsim(path), registry, options);
}

int Model::coordinateIndex(const std::string& name) const {
  for (size_t i = 0; i < coordinates_.size(); ++i)
    if (coordinates_[i].name == name) return static_cast<int>(i);
  return -1;
}

int Model::bodyIndex(const std::string& name) const {
  for (size_t i = 0; i < bodies_.size(); ++i)
    if (bodies_[i].name == name) return static_cast<int>(i);
  return -1;
}

int Model::muscleIndex(const std::string& name) const {
  for (size_t i = 0; i < muscles_.size(); ++i)
    if (muscles_[i].name == name) return static_cast<int>(i);
  return -1;
}

int Model::numUnlockedDofs() const {
  int n = 0;
  for (const auto& c : coordinates_)
    if (!c.locked && c.independent < 0) ++n;
  return n;
}

Eigen::VectorXd Model::defaultCoordinates() const {
  Eigen::VectorXd q(ncoord());
  for (int i = 0; i < ncoord(); ++i) q[i] = coordinates_[i].defaultValue;
  return q;
}

}  // namespace gaitapp
