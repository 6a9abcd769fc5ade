#pragma once
// Output tables in the layouts OpenSim's tools write (shared by the run-tool tools).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/io/table.h"
#include "core/dynamics/inverse_dynamics.h"
#include "core/dynamics/motion.h"
#include "core/model/model.h"
#include "core/so/static_optimization.h"

namespace gaitapp {

/// OpenSim's "Coordinates" storage (what the IK tool and the Kinematics analysis write):
/// one column per coordinate in CoordinateSet order; rotational ones in degrees when
/// inDegrees (header inDegrees=yes), with OpenSim's two unit comment lines.
Table coordinatesTable(const Model& model, const Eigen::VectorXd& time, const Eigen::MatrixXd& q, bool inDegrees,
                       const std::string& name = "Coordinates");

/// A tool's motion and ground reaction: OpenSim's kinematics pipeline over the coordinates file
/// (core/dynamics/kinematics_input.h) and the external loads, checked to cover the motion.
struct TrialInputs {
  Motion motion;
  ExternalLoadsSpec loadsSpec;
  BoundExternalLoads loads;  // points into loadsSpec: a TrialInputs is filled in place, never moved
  bool haveLoads = false;
  const BoundExternalLoads* loadsOrNull() const { return haveLoads ? &loads : nullptr; }
};
/// Rows from the last time <= startTime to the last time <= endTime (OpenSim's Storage::findIndex;
/// row 0 when none is earlier).
std::vector<int> framesAtOrBefore(const Eigen::VectorXd& time, double startTime, double endTime);
/// The motion at those rows.
Motion selectFrames(const Motion& m, const std::vector<int>& rows);
void readTrialInputs(const Model& model, const std::string& coordinatesFile, double lowpassHz, double startTime,
                     double endTime, const std::string& externalLoadsFile, TrialInputs& out);

/// OpenSim's StaticOptimization files: `values` (r.activation or r.force) under the muscle
/// names then the actuator names; which = "activation" or "force" sets OpenSim's name and comment.
Table staticOptimizationTable(const SoResult& r, const std::string& which);

/// StaticOptimization's <name>_StaticOptimization_controls.xml: OpenSim's ControlSet, one
/// ControlLinear per muscle and actuator with a node (time, activation or control) per frame.
void writeControlSet(const SoResult& r, const std::string& path);

}  // namespace gaitapp
