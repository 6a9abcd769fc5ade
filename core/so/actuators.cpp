#include "core/so/actuators.h"

#include <limits>

namespace gaitapp {

namespace {
SimTK::Vec3 toVec3(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }
}  // namespace

std::vector<BoundActuator> bindActuators(const Model& model, const std::vector<ActuatorSpec>& specs) {
  std::vector<BoundActuator> out;
  for (const auto& s : specs) {
    BoundActuator b;
    b.spec = s;
    auto body = [&](const std::string& name, const char* what) {
      int i = model.bodyIndex(name.empty() ? "ground" : name);
      if (i < 0)
        throw InputError(s.loc, "actuator '" + s.name + "': " + what + " '" + name + "' is not a body of model '" +
                                    model.name() + "'");
      return i;
    };
    switch (s.kind) {
      case ActuatorKind::Coordinate:
        b.coordinate = model.coordinateIndex(s.coordinate);
        if (b.coordinate < 0)
          throw InputError(s.loc, "actuator '" + s.name + "': coordinate '" + s.coordinate +
                                      "' is not a coordinate of model '" + model.name() + "'");
        break;
      case ActuatorKind::Point: b.body = body(s.body, "body"); break;
      case ActuatorKind::Torque:
        b.body = body(s.bodyA, "bodyA");
        b.bodyB = body(s.bodyB, "bodyB");
        break;
    }
    if (!(s.minControl <= s.maxControl))
      throw InputError(s.loc, "actuator '" + s.name + "' has min_control > max_control");
    out.push_back(b);
  }
  return out;
}

std::vector<ActuatorSpec> modelCoordinateActuators(const Model& model) {
  std::vector<ActuatorSpec> out;
  for (const ForceSpec& f : model.spec().forces) {
    if (f.type != "CoordinateActuator" && f.type != "ActivationCoordinateActuator") continue;
    if (!f.appliesForce) continue;
    ActuatorSpec a;
    a.kind = ActuatorKind::Coordinate;
    a.name = f.name;
    a.loc = f.loc;
    a.coordinate = f.properties.getString("coordinate", "");
    a.optimalForce = f.properties.getDouble("optimal_force", 1.0);
    // min/max_control may be written -Inf / Inf (unbounded).
    auto bound = [&](const char* key, double fallback) {
      const std::string t = f.properties.getString(key, "");
      if (t.empty()) return fallback;
      if (t == "Inf" || t == "inf" || t == "+Inf") return std::numeric_limits<double>::infinity();
      if (t == "-Inf" || t == "-inf") return -std::numeric_limits<double>::infinity();
      return f.properties.getDouble(key, fallback);
    };
    a.minControl = bound("min_control", a.minControl);
    a.maxControl = bound("max_control", a.maxControl);
    if (a.minControl > a.maxControl)
      throw InputError(f.properties.locOf("min_control"), "actuator '" + f.name + "' has min_control > max_control");
    out.push_back(a);
  }
  return out;
}

std::vector<BoundActuator> reserveActuators(const Model& model, const std::vector<int>& coordinates,
                                            double optimalForce, double maxControl) {
  std::vector<BoundActuator> out;
  for (int c : coordinates) {
    BoundActuator b;
    b.spec.kind = ActuatorKind::Coordinate;
    b.spec.name = "reserve_" + model.coordinates()[c].name;
    b.spec.coordinate = model.coordinates()[c].name;
    b.spec.optimalForce = optimalForce;
    b.spec.minControl = -maxControl;
    b.spec.maxControl = maxControl;
    b.coordinate = c;
    out.push_back(b);
  }
  return out;
}

ActuatorData::ActuatorData(const Model& model)
    : bodyForces(model.matter().getNumBodies()), mobilityForces(model.nu()) {}

void actuatorMomentArms(const Model& model, const ModelData& data, const std::vector<BoundActuator>& actuators,
                        ActuatorData& work, Eigen::MatrixXd& G) {
  const int nact = static_cast<int>(actuators.size());
  if (G.rows() != model.ncoord() || G.cols() != nact) G.resize(model.ncoord(), nact);
  G.setZero();
  const SimTK::SimbodyMatterSubsystem& matter = model.matter();
  for (int k = 0; k < nact; ++k) {
    const BoundActuator& a = actuators[k];
    const double f0 = a.spec.optimalForce;
    if (a.spec.kind == ActuatorKind::Coordinate) {
      G(a.coordinate, k) = f0;
      continue;
    }
    // A body force for unit control, mapped through J^T.
    work.bodyForces.setToZero();
    const SimTK::MobilizedBody& mb = matter.getMobilizedBody(model.bodies()[a.body].mobod);
    const SimTK::Transform& X_GB = mb.getBodyTransform(data.state);
    if (a.spec.kind == ActuatorKind::Point) {
      SimTK::Vec3 dir = toVec3(a.spec.direction);
      if (!a.spec.forceIsGlobal) dir = X_GB.R() * dir;
      SimTK::Vec3 p = a.spec.pointIsGlobal ? toVec3(a.spec.point) : X_GB * toVec3(a.spec.point);
      SimTK::Vec3 f = f0 * dir;
      work.bodyForces[mb.getMobilizedBodyIndex()] += SimTK::SpatialVec((p - X_GB.p()) % f, f);
    } else {
      SimTK::Vec3 axis = toVec3(a.spec.axis);
      if (!a.spec.torqueIsGlobal) axis = X_GB.R() * axis;
      SimTK::Vec3 t = f0 * axis;
      work.bodyForces[mb.getMobilizedBodyIndex()] += SimTK::SpatialVec(t, SimTK::Vec3(0));
      if (a.bodyB > 0)
        work.bodyForces[model.bodies()[a.bodyB].mobod] -= SimTK::SpatialVec(t, SimTK::Vec3(0));
    }
    matter.multiplyBySystemJacobianTranspose(data.state, work.bodyForces, work.mobilityForces);
    for (int c = 0; c < model.ncoord(); ++c) G(c, k) = work.mobilityForces[model.coordinates()[c].uIndex];
  }
}

}  // namespace gaitapp
