#pragma once
// Inverse dynamics along a whole motion (shared by `gaitapp id`, run-tool's
// InverseDynamicsTool and the Python module), and the centroidal quantities along it
// (`gaitapp centroidal`, a measured walk's angular momentum: core/gait/walk_record_io.h).
#include <Eigen/Core>

#include "core/dynamics/inverse_dynamics.h"
#include "core/dynamics/motion.h"

namespace gaitapp {

/// Generalized forces (nframe x ncoord, coordinate order; N m or N) at every frame of the
/// motion, with the external loads when given (nullptr: none).
Eigen::MatrixXd inverseDynamicsOverMotion(const Model& model, const Motion& motion, const BoundExternalLoads* loads);

/// Whole-body COG (m), its velocity (m/s) and the angular momentum about it (kg m^2/s),
/// ground axes, at every frame: nframe x 9 (cog_x, cog_y, cog_z, cog_vx, cog_vy, cog_vz,
/// L_x, L_y, L_z).
Eigen::MatrixXd centroidalOverMotion(const Model& model, const Motion& motion);

}  // namespace gaitapp
