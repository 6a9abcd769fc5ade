#pragma once
// Writing one gait's data files (docs/study.md, "Outputs"): motion.mot (OpenSim opens it with
// the model), com.sto, angular_momentum.sto, joint_torques.sto, muscle_forces.sto,
// activations.sto, and the ground reaction as OpenSim ExternalLoads (grf.mot,
// external_loads.xml). Every file is written atomically.
#include <string>

#include "core/gait/gait_result.h"
#include "core/model/model.h"

namespace gaitapp {

void writeGaitFiles(const Model& model, const GaitResult& r, const std::string& dir);

}  // namespace gaitapp
