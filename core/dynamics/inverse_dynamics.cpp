#include "core/dynamics/inverse_dynamics.h"

#include "core/common/simtk_eigen.h"

#include <Eigen/Geometry>

namespace gaitapp {

namespace {
SimTK::Vec3 toVec3(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }
}  // namespace

IdData::IdData(const Model& model)
    : bodyForces(model.matter().getNumBodies()), mobilityForces(model.nu()), udot(model.nu()),
      residual(model.nu()) {}

static void gravityAndLoadForces(const Model& model, const ModelData& data, const std::vector<BodyLoad>& loads,
                                 SimTK::Vector_<SimTK::SpatialVec>& bodyForces) {
  const SimTK::State& s = data.state;
  const SimTK::SimbodyMatterSubsystem& matter = model.matter();
  // Gravity on every body at its mass centre, as spatial forces about body origins.
  const Eigen::Vector3d& g = model.spec().gravity;
  bodyForces.setToZero();
  for (int b = 1; b < model.nbody(); ++b) {
    const BodyInfo& bi = model.bodies()[b];
    const SimTK::Rotation& R = matter.getMobilizedBody(bi.mobod).getBodyRotation(s);
    SimTK::Vec3 com_G = R * toVec3(bi.massCenter);
    SimTK::Vec3 f = bi.mass * toVec3(g);
    bodyForces[bi.mobod] += SimTK::SpatialVec(com_G % f, f);
  }
  // External loads.
  for (const BodyLoad& l : loads) {
    const BodyInfo& bi = model.bodies()[l.body];
    if (l.body == 0) continue;
    SimTK::Vec3 o = matter.getMobilizedBody(bi.mobod).getBodyOriginLocation(s);
    SimTK::Vec3 f = toVec3(l.force);
    bodyForces[bi.mobod] += SimTK::SpatialVec((toVec3(l.point) - o) % f + toVec3(l.torque), f);
  }
}

void inverseDynamics(const Model& model, ModelData& data, IdData& id, const Eigen::VectorXd& udot,
                     const std::vector<BodyLoad>& loads, Eigen::VectorXd& tau) {
  if (udot.size() != model.ncoord())
    throw InputError("accelerations: expected " + std::to_string(model.ncoord()) + " values, got " +
                     std::to_string(udot.size()));
  gravityAndLoadForces(model, data, loads, id.bodyForces);
  id.mobilityForces = 0;
  id.udot = 0;
  for (int c = 0; c < model.ncoord(); ++c) id.udot[model.coordinates()[c].uIndex] = udot[c];
  model.matter().calcResidualForceIgnoringConstraints(data.state, id.mobilityForces, id.bodyForces, id.udot, id.residual);
  tau.resize(model.ncoord());
  for (int c = 0; c < model.ncoord(); ++c) tau[c] = id.residual[model.coordinates()[c].uIndex];
}

void forwardDynamics(const Model& model, ModelData& data, IdData& id, const std::vector<BodyLoad>& loads,
                     Eigen::VectorXd& udot) {
  if (id.mobilityForces.size() != model.nu())
    throw InputError("mobility forces: expected " + std::to_string(model.nu()) + " values, got " +
                     std::to_string(id.mobilityForces.size()));
  gravityAndLoadForces(model, data, loads, id.bodyForces);
  model.system().realize(data.state, SimTK::Stage::Dynamics);
  SimTK::Vector_<SimTK::SpatialVec> A_GB;
  model.matter().calcAcceleration(data.state, id.mobilityForces, id.bodyForces, id.udot, A_GB);
  udot.resize(model.ncoord());
  for (int c = 0; c < model.ncoord(); ++c) udot[c] = id.udot[model.coordinates()[c].uIndex];
}

BoundExternalLoads bindExternalLoads(const Model& model, const ExternalLoadsSpec& spec) {
  BoundExternalLoads b;
  b.spec = &spec;
  auto find = [&](const std::string& name, const ExternalForceSpec& f, const char* what) {
    int i = model.bodyIndex(name);
    if (i < 0)
      throw InputError(f.loc, "external force '" + f.name + "': " + what + " '" + name + "' is not a body of model '" +
                                  model.name() + "'");
    return i;
  };
  for (const auto& f : spec.forces) {
    b.body.push_back(find(f.appliedToBody, f, "applied_to_body"));
    b.forceFrame.push_back(find(f.forceExpressedInBody, f, "force_expressed_in_body"));
    b.pointFrame.push_back(find(f.pointExpressedInBody, f, "point_expressed_in_body"));
  }
  b.work.resize(spec.data.ncol());
  return b;
}

void sampleBodyLoads(const Model& model, const ModelData& data, const BoundExternalLoads& loads, double t,
                     std::vector<BodyLoad>& out) {
  sampleExternalLoads(*loads.spec, t, loads.samples, loads.work);
  out.resize(loads.samples.size());
  const SimTK::SimbodyMatterSubsystem& matter = model.matter();
  for (size_t i = 0; i < loads.samples.size(); ++i) {
    const ExternalForceSample& s = loads.samples[i];
    const ExternalForceSpec& f = loads.spec->forces[i];
    BodyLoad& l = out[i];
    l.body = loads.body[i];
    // Vectors from their frame to ground.
    const SimTK::Transform& X_GF = matter.getMobilizedBody(model.bodies()[loads.forceFrame[i]].mobod).getBodyTransform(data.state);
    l.force = toEigen(X_GF.R() * toVec3(s.force));
    l.torque = toEigen(X_GF.R() * toVec3(s.torque));
    // The point: given in its frame, or (no point identifier) the applied body's origin.
    if (f.pointIdentifier.empty()) {
      l.point = toEigen(matter.getMobilizedBody(model.bodies()[l.body].mobod).getBodyOriginLocation(data.state));
    } else {
      const SimTK::Transform& X_GP =
          matter.getMobilizedBody(model.bodies()[loads.pointFrame[i]].mobod).getBodyTransform(data.state);
      l.point = toEigen(X_GP * toVec3(s.point));
    }
  }
}

}  // namespace gaitapp
