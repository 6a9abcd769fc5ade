#pragma once
// Output tables in the layouts OpenSim's tools write (shared by the run-tool tools).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/io/atomic_file.h"
#include "core/io/table.h"
#include "core/dynamics/inverse_dynamics.h"
#include "core/dynamics/kinematics_input.h"
#include "core/dynamics/motion.h"
#include "core/model/model.h"
#include "core/so/static_optimization.h"

namespace gaitapp {

class ToolModels;  // core/setup/tool_models.h: models and inputs shared by the setups of one run

/// The comment lines OpenSim's tools put in a storage header: a blank line, `what` (if any),
/// the units line, the inDegrees line, a blank line.
std::vector<std::string> unitsComments(const std::string& what = "");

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
/// A tool's trial (OpenSim's frame selection, framesAtOrBefore) and its loads ("": none). With
/// `shared`, the kinematics and the loads are read once per run (ToolModels, shared by setups).
void readTrialInputs(const Model& model, const std::string& coordinatesFile, double lowpassHz, double startTime,
                     double endTime, const std::string& externalLoadsFile, TrialInputs& out,
                     ToolModels* shared = nullptr);
/// A command's trial (`gaitapp so`, `id`: the frames within k's [startTime, endTime]) and its
/// loads ("": none). The one reader of trial inputs with the tools' (readMotionLoads).
void readTrialInputs(const Model& model, const KinematicsOptions& k, const std::string& externalLoadsFile,
                     TrialInputs& out);
/// out.loads from `file` ("": none), checked to cover out.motion's times (which motionFile holds).
void readMotionLoads(const Model& model, const std::string& file, const std::string& motionFile, TrialInputs& out);

/// OpenSim's InverseDynamics storage: the generalized forces tau (frames x ncoord, model
/// coordinate order) as columns "<coordinate>_moment" or "_force", in `order` (model coordinate
/// indices; the tool's is mobility order), header inDegrees=no.
Table generalizedForcesTable(const Model& model, const Eigen::VectorXd& time, const Eigen::MatrixXd& tau,
                             const std::vector<int>& order);

/// OpenSim's StaticOptimization files: `values` (r.activation or r.force) under the muscle
/// names then the actuator names; which = "activation" or "force" sets OpenSim's name and comment.
Table staticOptimizationTable(const SoResult& r, const std::string& which);

/// StaticOptimization's <name>_StaticOptimization_controls.xml: OpenSim's ControlSet, one
/// ControlLinear per muscle and actuator with a node (time, activation or control) per frame.
/// Staged in `files` (committed with the run's other files).
void writeControlSet(const SoResult& r, const std::string& path, AtomicFileSet& files);

}  // namespace gaitapp
