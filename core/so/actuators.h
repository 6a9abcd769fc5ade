#pragma once
// Reserve and residual actuators (OpenSim CoordinateActuator, PointActuator,
// TorqueActuator) bound to a model, and their generalized forces per unit control.
#include <vector>

#include <Eigen/Core>
#include <Simbody.h>

#include "core/io/actuator_set.h"
#include "core/model/model.h"
#include "core/model/model_data.h"

namespace gaitapp {

struct BoundActuator {
  ActuatorSpec spec;
  int coordinate = -1;  // CoordinateActuator: coordinate index
  int body = -1;        // PointActuator: body; TorqueActuator: bodyA
  int bodyB = 0;        // TorqueActuator: reaction body (0 = ground)
};

/// Resolves names against the model; a missing coordinate or body is an InputError at the
/// actuator's element.
std::vector<BoundActuator> bindActuators(const Model& model, const std::vector<ActuatorSpec>& specs);

/// The model's own enabled CoordinateActuators and ActivationCoordinateActuators (the latter's
/// activation taken as the control, its range min_control..max_control), which OpenSim's
/// StaticOptimization uses with the muscles. Their coordinates are checked by bindActuators.
std::vector<ActuatorSpec> modelCoordinateActuators(const Model& model);

/// A CoordinateActuator on each listed coordinate (name "reserve_<coordinate>").
std::vector<BoundActuator> reserveActuators(const Model& model, const std::vector<int>& coordinates,
                                            double optimalForce, double maxControl);

/// Scratch for actuatorMomentArms.
struct ActuatorData {
  explicit ActuatorData(const Model& model);
  SimTK::Vector_<SimTK::SpatialVec> bodyForces;  // nbody
  SimTK::Vector mobilityForces;                  // nu
};

/// G (ncoord x nact): generalized force on each coordinate per unit control of each actuator
/// (optimal force included), at data.state (realized to Position).
void actuatorMomentArms(const Model& model, const ModelData& data, const std::vector<BoundActuator>& actuators,
                        ActuatorData& work, Eigen::MatrixXd& G);

}  // namespace gaitapp
