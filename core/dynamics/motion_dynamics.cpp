#include "core/dynamics/motion_dynamics.h"

namespace gaitapp {

Eigen::MatrixXd inverseDynamicsOverMotion(const Model& model, const Motion& m, const BoundExternalLoads* loads) {
  ModelData data(model);
  IdData id(model);
  std::vector<BodyLoad> bl;
  Eigen::MatrixXd out(m.nframe(), model.ncoord());
  Eigen::VectorXd tau;
  for (int f = 0; f < m.nframe(); ++f) {
    setCoordinatesAndSpeeds(model, data, m.q.row(f).transpose(), m.u.row(f).transpose());
    if (loads) sampleBodyLoads(model, data, *loads, m.time[f], bl);
    inverseDynamics(model, data, id, m.udot.row(f).transpose(), bl, tau);
    out.row(f) = tau.transpose();
  }
  return out;
}

Eigen::MatrixXd centroidalOverMotion(const Model& model, const Motion& m) {
  ModelData data(model);
  Eigen::MatrixXd out(m.nframe(), 9);
  for (int f = 0; f < m.nframe(); ++f) {
    setCoordinatesAndSpeeds(model, data, m.q.row(f).transpose(), m.u.row(f).transpose());
    const SimTK::Vec3 c = model.matter().calcSystemMassCenterLocationInGround(data.state);
    const SimTK::Vec3 v = model.matter().calcSystemMassCenterVelocityInGround(data.state);
    const SimTK::SpatialVec h = model.matter().calcSystemCentralMomentum(data.state);
    out.row(f) << c[0], c[1], c[2], v[0], v[1], v[2], h[0][0], h[0][1], h[0][2];
  }
  return out;
}

}  // namespace gaitapp
