#pragma once
// What the report reads out of a GaitResult (core/gait/gait_result.h): checked sizes, the
// cycle period and per-cycle advance, % of cycle, summed muscle-group forces, the
// footprints of one cycle, and the looped playback (cycle k of a gait at video time t,
// with the body, forces and footprints moved forward by k strides).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/gait/gait_result.h"
#include "core/gait/gait_roles.h"
#include "core/model/model.h"
#include "core/render/scene.h"

namespace gaitapp {

/// Checks that every series the report draws has nframe rows and the documented columns
/// (motion, stance, cog, zmpPlan, angMom, thoraxTilt, feet, muscleForce, activation).
/// Throws InputError "report: <which>: <field> is R x C, expected ..." otherwise.
void validateGaitResult(const GaitResult& result, const std::string& which);

/// Period of the cycle, s: result.cycleTime, or (if unset) the sampled span plus one step.
double cyclePeriod(const GaitResult& result);
/// Frames that make up one period (the last frame is dropped if it repeats the first).
int framesPerCycle(const GaitResult& result);
/// Displacement of the body over one cycle, m, ground: speed x period along +x, or (if the
/// speed is unset) the COG's displacement from frame 0 to the first frame of the next cycle.
Eigen::Vector3d cycleAdvance(const GaitResult& result);
/// % of cycle of each frame: 100 (t - t0) / period.
std::vector<double> cyclePercent(const GaitResult& result);

/// A named sum of muscles (label, muscles summed).
using MuscleGroup = MusclePanel;
/// The eight support-leg (right) groups of the paper's Fig. 6 (ADDLONG, GAS, SOL, VAS, GMED,
/// HAM, GMAX, RF) with the names of the gait's model (supportLegPanels: gait2392's or
/// Rajagopal's); a group of neither family is left out.
std::vector<MuscleGroup> supportLegGroups(const GaitResult& result);
/// A short name for a set of muscles: the label of the support-leg group with exactly
/// these muscles ("GMED"), the single name, or "first +N more".
std::string muscleSetLabel(const std::vector<std::string>& muscles);
/// Sum of the forces of `muscles` per frame, N. Throws InputError naming the group if
/// none of them is in result.muscleNames.
Eigen::VectorXd groupForce(const GaitResult& result, const std::vector<std::string>& muscles);

/// One footprint of a cycle and the frame whose stance it starts.
struct Step {
  Footprint print;      // centre = mean centre of pressure over the stance, heading 0
  int startFrame = 0;   // first stance frame (for a stance wrapping past the cycle end:
                        // its start near the end of the cycle)
};
/// One footprint per contiguous stance of each foot in one cycle. A stance that runs over
/// the end of the cycle into its start is one step (its early part moved by one advance).
std::vector<Step> cycleSteps(const GaitResult& result);

/// A looped gait at a video time: frame `frame` of cycle `cycle`.
struct PlaybackFrame {
  int frame = 0;                                     // row of the GaitResult
  int cycle = 0;                                     // 0, 1, 2, ...
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();   // cycle x cycleAdvance, m
  double percent = 0;                                // % of cycle
};
/// The nearest sampled frame at video time t >= 0 s (the cycle repeats every period).
PlaybackFrame playbackAt(const GaitResult& result, double t);

/// Maps a GaitResult's coordinate and muscle columns onto a Model.
struct GaitModelMap {
  std::vector<int> coordinate;  // model ncoord: column of result.motion.q, or -1 (default value)
  std::vector<int> muscle;      // model nmuscle: column of result.activation, or -1 (0)
  int forward = -1;             // model coordinate advanced by the shift (pelvis_tx), or -1
};
/// Builds the map; `forwardCoordinate` names the translation along ground x of the root.
/// Throws InputError on a coordinate the model does not have.
GaitModelMap mapToModel(const Model& model, const GaitResult& result, const std::string& forwardCoordinate);

/// Model coordinates (q) and activations (nmuscle, 0..1) of a playback frame.
void playbackState(const Model& model, const GaitResult& result, const GaitModelMap& map,
                   const PlaybackFrame& f, Eigen::VectorXd& q, Eigen::VectorXd& activation);
/// Ground forces at the centres of pressure of the feet in stance, the planned ZMP and the
/// footprints whose stance has begun by this frame (the current and previous strides).
SceneOverlay playbackOverlay(const GaitResult& result, const std::vector<Step>& steps, const PlaybackFrame& f);

}  // namespace gaitapp
