#pragma once
// Inverse dynamics through Simbody: the generalized forces tau (coordinate order) that
// produce udot at (q, u) under gravity and applied external loads, ignoring constraints
// (OpenSim's InverseDynamicsSolver: tau = M udot + C - g - J^T f_ext).
#include <vector>

#include <Eigen/Core>
#include <Simbody.h>

#include "core/io/external_loads.h"
#include "core/model/model.h"
#include "core/model/model_data.h"

namespace gaitapp {

/// A load on one body, everything in ground: force applied at point, plus a free torque.
struct BodyLoad {
  int body = 0;                                        // index into Model::bodies()
  Eigen::Vector3d force = Eigen::Vector3d::Zero();     // N, ground frame
  Eigen::Vector3d point = Eigen::Vector3d::Zero();     // application point in ground, m
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();    // N m, ground frame
};

/// Scratch for inverseDynamics, sized once.
struct IdData {
  explicit IdData(const Model& model);
  SimTK::Vector_<SimTK::SpatialVec> bodyForces;  // nbody, applied spatial forces in ground
  SimTK::Vector mobilityForces;                  // nu, applied mobility forces
  SimTK::Vector udot;                            // nu, mobility order
  SimTK::Vector residual;                        // nu, result in mobility order
};

/// tau (ncoord, N m or N) at data.state (realized to Velocity with q, u) for udot
/// (ncoord, coordinate order). Gravity is included; loads are added. Allocates nothing.
void inverseDynamics(const Model& model, ModelData& data, IdData& id, const Eigen::VectorXd& udot,
                     const std::vector<BodyLoad>& loads, Eigen::VectorXd& tau);

/// Forward dynamics, OpenSim's realizeAcceleration: udot (ncoord, coordinate order) at
/// data.state (realized to Velocity) under gravity, `loads` and the mobility forces in
/// id.mobilityForces (nu, mobility order; e.g. muscles' -dL/du f), with every enforced
/// constraint holding. Allocates only Simbody's body-acceleration scratch.
void forwardDynamics(const Model& model, ModelData& data, IdData& id, const std::vector<BodyLoad>& loads,
                     Eigen::VectorXd& udot);

/// External loads bound to a model: body names resolved, frames checked.
struct BoundExternalLoads {
  const ExternalLoadsSpec* spec = nullptr;
  std::vector<int> body;         // per force: applied-to body index
  std::vector<int> forceFrame;   // per force: body the force/torque are expressed in (0 ground)
  std::vector<int> pointFrame;   // per force: body the point is expressed in (0 ground)
  mutable std::vector<ExternalForceSample> samples;
  mutable Eigen::VectorXd work;
};

/// Resolves the spec's body names in the model; a missing body is an InputError at the
/// force's element.
BoundExternalLoads bindExternalLoads(const Model& model, const ExternalLoadsSpec& spec);

/// Samples the loads at time t into `out` (ground frame). data.state must be realized to
/// Position (for forces or points expressed in a body frame).
void sampleBodyLoads(const Model& model, const ModelData& data, const BoundExternalLoads& loads, double t,
                     std::vector<BodyLoad>& out);

}  // namespace gaitapp
