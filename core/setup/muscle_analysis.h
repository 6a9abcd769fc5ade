#pragma once
// What OpenSim's AnalyzeTool computes from the muscles' state along a coordinates file: every
// muscle at the default activation with its fiber in equilibrium with the tendon (or at its
// default length), MuscleAnalysis's tables and the forward-dynamics accelerations of
// Kinematics' _dudt.sto. docs/run_tool.md.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/dynamics/inverse_dynamics.h"
#include "core/dynamics/motion.h"
#include "core/io/table.h"
#include "core/model/model.h"
#include "core/muscle/muscle_model.h"
#include "core/muscle/muscle_paths.h"

namespace gaitapp {

/// The first muscle of `muscles` (indices) whose model has no fiber state, or -1.
int firstMuscleWithoutFiberState(const Model& model, const std::vector<int>& muscles);

/// The FiberState of the muscles `muscles` (indices; out[i] for muscle i, out sized nmuscle)
/// at `paths` (one frame), as AnalyzeTool's state holds it: the
/// default activation; the fiber in equilibrium (computeInitialFiberEquilibrium) when
/// `equilibrate`, else at default_fiber_length. A muscle whose equilibrium fails keeps its
/// default fiber length, as in OpenSim, and is named in `warnings` (with the time).
void muscleFiberStates(const Model& model, const PathData& paths, const std::vector<int>& muscles, bool equilibrate,
                       double time, std::vector<FiberState>& out, std::vector<std::string>& warnings);

/// MuscleAnalysis's tables for the frames of `m` and the muscles `muscles` (indices, model
/// order): Length, the 17 fiber and tendon tables, then MomentArm_<c> and Moment_<c> for each
/// coordinate of `momentCoordinates` (OpenSim writes these only with compute_moments).
std::vector<Table> muscleAnalysisTables(const Model& model, const Motion& m, const std::vector<int>& muscles,
                                        const std::vector<int>& momentCoordinates, bool equilibrate,
                                        std::vector<std::string>& warnings);

/// Kinematics' accelerations (nframe x ncoord, coordinate order): forward dynamics at each
/// frame's q and u under gravity, the external loads and the muscles' tendon forces (state as
/// in muscleFiberStates; other actuators have zero control), as OpenSim's realizeAcceleration.
Eigen::MatrixXd forwardAccelerationsOverMotion(const Model& model, const Motion& m, const BoundExternalLoads* loads,
                                               bool equilibrate, std::vector<std::string>& warnings);

}  // namespace gaitapp
