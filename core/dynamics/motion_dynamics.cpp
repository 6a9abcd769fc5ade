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

}  // namespace gaitapp
