#pragma once
// The measures of a walk that issue 17 judges a normal gait by (docs/gait_metrics.md): gait
// events from the vertical ground force, knee flexion at heel strike / in stance / in swing,
// cadence, speed, step length, stance fraction, pelvis ranges, angular momentum peak to peak,
// the early-swing hip flexion moment, the smoothness of the static-optimization forces and
// the closure of a generated cycle. The same code measures a generated gait (its GaitResult
// or its written folder, core/gait/walk_record_io.h) and a measured walk (ik.mot + ground
// forces): every event comes from the ground forces, none from the planner.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/gait/gait_result.h"
#include "core/model/model.h"

namespace gaitapp {

/// A walk as its measures read it: one periodic cycle of a generated gait, or a measured
/// trial of any length.
struct WalkRecord {
  std::vector<std::string> coordinates;  // ncoord
  std::vector<bool> rotational;          // ncoord: rad (else m)
  Eigen::VectorXd time;                  // nframe, s, increasing
  Eigen::MatrixXd q;                     // nframe x ncoord, rad or m
  Eigen::VectorXd grfTime;               // ngrf, s, increasing (may differ from time)
  Eigen::MatrixXd grfVertical;           // ngrf x 2: vertical ground force on the right, left foot, N
  Eigen::MatrixXd angMom;                // nframe x 3 or empty: about the COG, ground (x forward, y up, z right), kg m^2/s
  Eigen::MatrixXd tau;                   // nframe x ncoord or empty: generalized forces, N m or N
  std::vector<std::string> muscles;      // nmuscle (empty: no muscle data)
  Eigen::MatrixXd muscleForce;           // nframe x nmuscle, N
  Eigen::MatrixXd activation;            // nframe x nmuscle, -
  double mass = 0;                       // kg (moments per kg)
  double kneeFlexionSign = -1;           // knee flexion = sign x knee_angle_* (kneeFlexionSignOf)
  double groundSpeed = 0;                // m/s along ground x of the ground under the stance foot
                                         // (a treadmill belt: negative); 0 overground
  // A generated gait holds one cycle of a periodic walk: every signal repeats after `period`,
  // pelvis_tx advanced by `advance`. period 0: a measured trial.
  double period = 0;                     // s
  double advance = 0;                    // m, along ground x per period

  int nframe() const { return static_cast<int>(time.size()); }
  int coordinateIndex(const std::string& name) const;  // -1 if absent
  int muscleIndex(const std::string& name) const;      // -1 if absent
};

/// Settings of the measures (defaults: docs/gait_metrics.md).
struct WalkMetricsOptions {
  double contactThreshold = 20;   // N: a foot is on the ground while its vertical force is above
  double smoothnessFrame = 0.01;  // s: SO forces compared from one frame to the next this far apart
  double smoothnessMinPeak = 10;  // N: muscles whose cycle peak force is below are not judged
  double earlySwingFraction = 1.0 / 3.0;  // early swing: toe off to this fraction of the swing
};

/// One leg's events in the measured cycle: heel strike, toe off, next heel strike (s).
struct LegEvents {
  double heelStrike = 0, toeOff = 0, nextHeelStrike = 0;
};

/// The cycle the measures are taken over (right heel strike to the next) and each leg's step.
struct GaitEvents {
  double cycleStart = 0, cycleEnd = 0;  // s: right heel strikes
  std::array<LegEvents, 2> legs;        // right, left
  std::vector<double> heelStrikes[2];   // every heel strike found, per leg (s)
  std::vector<double> toeOffs[2];       // every toe off found, per leg (s)
};

/// The measures (units in the names; deg are flexion-positive knee angles).
struct WalkMetrics {
  GaitEvents events;
  double cycleTime = 0;                            // s
  double cadence = 0;                              // steps/min
  double speed = 0;                                // m/s (pelvis_tx over the cycle less the ground's speed)
  double strideLength = 0, stepLength = 0;         // m (step = stride / 2)
  std::array<double, 2> stanceFraction{};          // right, left
  std::array<double, 2> kneeFlexionAtHeelStrike{}; // deg
  std::array<double, 2> kneeFlexionStanceMin{};    // deg
  std::array<double, 2> kneeFlexionSwingPeak{};    // deg
  double pelvisListRange = 0, pelvisTiltRange = 0, pelvisRotationRange = 0;  // deg
  double frontalAngularMomentumP2P = -1;           // kg m^2/s (about ground x); -1: no data
  double verticalAngularMomentumP2P = -1;          // kg m^2/s (about ground y); -1: no data
  std::array<double, 2> earlySwingHipFlexionMoment{-1, -1};  // N m/kg; -1: no torques
  // SO force smoothness: the largest |F(k+1) - F(k)| / cycle peak over muscles and frames.
  double forceJump = -1;            // -; -1: no muscle data
  std::string forceJumpMuscle;
  double forceJumpTime = 0;         // s: time of frame k
  double forceJumpPercent = 0;      // % of the cycle (from cycleStart) of frame k
  double forceJumpPeak = 0;         // N: that muscle's cycle peak
  // Cycle closure: end - start (pelvis_tx less the advance), per coordinate, deg or mm.
  std::vector<double> closure;      // ncoord
  double closureWorst = 0;          // deg or mm, |.| largest
  std::string closureWorstCoordinate;
};

/// Times where `f` rises through (rising = true) or falls through the threshold, linearly
/// interpolated between samples.
std::vector<double> thresholdCrossings(const Eigen::VectorXd& t, const Eigen::VectorXd& f, double threshold,
                                       bool rising);

/// A periodic record repeated `cycles` times (pelvis_tx advanced), as a measured trial
/// (period 0); a measured trial is returned unchanged.
WalkRecord unrollPeriodic(const WalkRecord& r, int cycles);

/// Linear interpolation of column `col` of `y` (rows at times t) at time s (clamped).
double interpolateAt(const Eigen::VectorXd& t, const Eigen::MatrixXd& y, int col, double s);

/// Heel strikes and toe offs from the vertical ground forces, and the first right-heel-strike
/// cycle with each leg's step. Throws InputError when the record holds no complete cycle.
GaitEvents findGaitEvents(const WalkRecord& r, const WalkMetricsOptions& o = {});

/// Every measure of the walk over its first right-heel-strike cycle.
WalkMetrics measureWalk(const WalkRecord& r, const WalkMetricsOptions& o = {});

/// The record of a generated gait (its reported cycle; periodic).
WalkRecord walkRecordOf(const Model& model, const GaitResult& r);

}  // namespace gaitapp
