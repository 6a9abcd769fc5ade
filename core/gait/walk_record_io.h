#pragma once
// WalkRecords (core/gait/gait_metrics.h) from files: a gait folder that gaitapp wrote
// (normal/ or pathological/ of a study: motion.mot, com.sto, angular_momentum.sto,
// joint_torques.sto, muscle_forces.sto, activations.sto), and a measured walk (an IK motion and its ground
// forces as OpenSim ExternalLoads), whose angular momentum comes from its model.
#include <string>

#include "core/gait/gait_metrics.h"
#include "core/model/model.h"

namespace gaitapp {

/// Reads a gait folder. The coordinates are matched to the model (degrees per the header).
/// `period` and `advance` (the study summary's cycle_time_s and speed x cycle time) make it
/// one periodic cycle; period 0 reads it as a measured trial (it then needs two right heel
/// strikes). Throws InputError naming the file for a missing file or column.
WalkRecord readGaitFolder(const Model& model, const std::string& dir, double period, double advance);

/// Reads a measured walk: the coordinates (raw, as written), the vertical ground force per
/// side (the ExternalLoads' forces on bodies whose names end in _r / _l, summed) and the
/// angular momentum about the COG from the motion on `model` (OpenSim's pipeline: 6 Hz
/// low-pass, spline derivatives). No torques or muscle data.
WalkRecord readMeasuredWalk(const Model& model, const std::string& motionFile, const std::string& externalLoadsFile);

}  // namespace gaitapp
