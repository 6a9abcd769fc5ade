#pragma once
// Inverse dynamics along a whole motion (shared by `gaitapp id`, run-tool's
// InverseDynamicsTool and the Python module).
#include <Eigen/Core>

#include "core/dynamics/inverse_dynamics.h"
#include "core/dynamics/motion.h"

namespace gaitapp {

/// Generalized forces (nframe x ncoord, coordinate order; N m or N) at every frame of the
/// motion, with the external loads when given (nullptr: none).
Eigen::MatrixXd inverseDynamicsOverMotion(const Model& model, const Motion& motion, const BoundExternalLoads* loads);

}  // namespace gaitapp
