#include "core/model/model_data.h"

#include <cmath>

namespace gaitapp {

ModelData::ModelData(const Model& model)
    : state(model.defaultState()), J(model.nbody(), model.nu()), q(model.defaultCoordinates()),
      u(Eigen::VectorXd::Zero(model.ncoord())) {}

namespace {
void checkVector(const Model& model, const Eigen::VectorXd& v, const char* what) {
  if (v.size() != model.ncoord())
    throw InputError(std::string(what) + ": expected " + std::to_string(model.ncoord()) + " values, got " +
                     std::to_string(v.size()));
  for (int i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw InputError(std::string(what) + ": " + model.coordinates()[i].name + " is not finite");
}
// Writes v (coordinate order) into the state vector X (Q or U) at the given indices; through
// a raw pointer when X is contiguous (SimTK's element access is an out-of-line call).
template <class Index>
void scatter(const Model& model, const Eigen::VectorXd& v, SimTK::Vector& X, Index index) {
  if (X.size() > 0 && X.hasContiguousData()) {
    double* x = &X[0];
    for (int i = 0; i < model.ncoord(); ++i) x[index(model.coordinates()[i])] = v[i];
  } else {
    for (int i = 0; i < model.ncoord(); ++i) X[index(model.coordinates()[i])] = v[i];
  }
}
}  // namespace

void setCoordinates(const Model& model, ModelData& data, const Eigen::VectorXd& q) {
  checkVector(model, q, "coordinates");
  data.q = q;
  scatter(model, q, data.state.updQ(), [](const CoordinateInfo& c) { return c.qIndex; });
  model.system().realize(data.state, SimTK::Stage::Position);
}

void setCoordinatesAndSpeeds(const Model& model, ModelData& data, const Eigen::VectorXd& q,
                             const Eigen::VectorXd& u) {
  checkVector(model, q, "coordinates");
  checkVector(model, u, "speeds");
  data.q = q;
  data.u = u;
  scatter(model, q, data.state.updQ(), [](const CoordinateInfo& c) { return c.qIndex; });
  scatter(model, u, data.state.updU(), [](const CoordinateInfo& c) { return c.uIndex; });
  model.system().realize(data.state, SimTK::Stage::Velocity);
}

void coordinateToMobility(const Model& model, const Eigen::VectorXd& c, SimTK::Vector& m) {
  if (m.size() != model.nu()) m.resize(model.nu());
  m = 0;
  for (int i = 0; i < model.ncoord(); ++i) m[model.coordinates()[i].uIndex] = c[i];
}

void mobilityToCoordinate(const Model& model, const SimTK::Vector& m, Eigen::VectorXd& c) {
  c.resize(model.ncoord());
  for (int i = 0; i < model.ncoord(); ++i) c[i] = m[model.coordinates()[i].uIndex];
}

}  // namespace gaitapp
