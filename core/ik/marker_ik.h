#pragma once
// Marker-based inverse kinematics, as OpenSim's InverseKinematicsTool defines it
// (docs/ik.md). At each frame of a marker trajectory it minimises
//
//   F(q) = sum_i w_i |x_i(q) - m_i|^2 / (2 sum_i w_i)  +  sum_j w_j (q_j - q_j*)^2 / 2
//
// over the free coordinates (unlocked, independent; dependent ones follow their coupling),
// with clamped coordinates kept within their ranges: x_i is model marker i in ground, m_i its
// measured position (markers missing at a frame drop out of both sums), q_j* the target of a
// coordinate task. That is Simbody's Assembler goal with a Markers condition and one QValue
// per coordinate task, which OpenSim's InverseKinematicsSolver builds. Solved per frame by a
// bounded Levenberg-Marquardt on the residual vector, warm-started from the previous frame
// (the first frame from the model's default pose).
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/io/trc.h"
#include "core/model/model.h"

namespace gaitapp {

/// A marker task: an IKMarkerTask with apply = true.
struct IkMarkerTask {
  std::string name;
  double weight = 1;
  SourceLoc loc;
};

/// A coordinate task: track `target(t)` (rad or m) with a weight.
struct IkCoordinateTask {
  std::string name;
  double weight = 1;
  std::function<double(double)> target;  // value at time t
  SourceLoc loc;
};

struct IkSettings {
  double startTime = -1e300, endTime = 1e300;  // frames nearest these times, and all between
  // Stop when the largest step is below this (rad or m) and the cost no longer decreases.
  double stepTolerance = 1e-10;
  int maxIterations = 200;
};

/// One solved trajectory.
struct IkResult {
  std::vector<std::string> markers;   // markers in use (file order of the trajectory)
  Eigen::VectorXd time;               // nframe, s
  Eigen::MatrixXd q;                  // nframe x ncoord, model coordinate order (rad or m)
  // Per frame, unweighted over the markers in use (a missing marker counts 0 but is counted,
  // as OpenSim does): total_squared_error (m^2), marker_error_RMS, marker_error_max (m).
  Eigen::MatrixXd markerErrors;       // nframe x 3
  Eigen::MatrixXd markerLocations;    // nframe x 3 nmarker: model markers in ground, m
  std::vector<int> iterations;        // nframe: Levenberg-Marquardt iterations
  int nframe() const { return static_cast<int>(time.size()); }
};

/// Solves every frame of `markers` in [settings.startTime, settings.endTime]. A marker task
/// is used when the model and the trajectory both have the marker; one that the model lacks
/// is skipped (as OpenSim does), one that the trajectory lacks too. Throws InputError (at the
/// task's loc) for a coordinate task naming a missing coordinate or a negative weight, and
/// when no marker task remains; NumericalError when a frame does not converge.
IkResult solveMarkerIk(const Model& model, const MarkerTrajectories& markers,
                       const std::vector<IkMarkerTask>& markerTasks,
                       const std::vector<IkCoordinateTask>& coordinateTasks, const IkSettings& settings);

}  // namespace gaitapp
