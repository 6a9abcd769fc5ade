#pragma once
// The measures of a walk, its comparison with a measured walk and issue 17's criteria as
// typed summary.json objects (one field list each, core/io/json_fields.h): a gait's
// `metrics`, `comparison` and `normal_gait_criteria` (docs/study.md), and the JSON of
// `gaitapp compare --json`.
#include <optional>
#include <string>

#include "core/gait/gait_criteria.h"
#include "core/gait/gait_metrics.h"
#include "core/gait/walk_comparison.h"
#include "core/io/json_fields.h"

namespace gaitapp {

/// A value per leg.
struct LegValues {
  double right = 0, left = 0;

  template <class Self, class V>
  static void fields(Self& s, V& v) {
    v("right", s.right);
    v("left", s.left);
  }
};

/// The largest SO force jump (WalkMetrics::forceJump*).
struct ForceJumpSummary {
  double fractionOfPeak = 0;  // -; -1: no muscle data
  std::string muscle;
  double time = 0, percentOfCycle = 0, peak = 0;  // s, %, N

  template <class Self, class V>
  static void fields(Self& s, V& v) {
    v("fraction_of_peak", s.fractionOfPeak);
    v("muscle", s.muscle);
    v("time_s", s.time);
    v("percent_of_cycle", s.percentOfCycle);
    v("peak_n", s.peak);
  }
};

/// The cycle closure (WalkMetrics::closure*), deg or mm.
struct ClosureSummary {
  double worst = 0;
  std::string worstCoordinate;
  KeyedList<double> perCoordinate;  // ncoord

  template <class Self, class V>
  static void fields(Self& s, V& v) {
    v("worst", s.worst);
    v("worst_coordinate", s.worstCoordinate);
    v("per_coordinate", s.perCoordinate);
  }
};

/// A gait's `metrics` object (docs/gait_metrics.md).
struct WalkMetricsSummary {
  double cycleStart = 0, cycleTime = 0, cadence = 0, speed = 0, strideLength = 0, stepLength = 0;
  LegValues stanceFraction, kneeFlexionAtHeelStrike, kneeFlexionStanceMin, kneeFlexionSwingPeak;  // -, deg
  double pelvisListRange = 0, pelvisTiltRange = 0, pelvisRotationRange = 0;                      // deg
  double frontalAngularMomentumP2p = 0, verticalAngularMomentumP2p = 0;                          // kg m^2/s
  LegValues earlySwingHipFlexionMoment;                                                          // N m/kg
  ForceJumpSummary soForceJump;
  ClosureSummary closure;

  template <class Self, class V>
  static void fields(Self& s, V& v) {
    v("cycle_start_s", s.cycleStart);
    v("cycle_time_s", s.cycleTime);
    v("cadence_steps_per_min", s.cadence);
    v("speed_m_s", s.speed);
    v("stride_length_m", s.strideLength);
    v("step_length_m", s.stepLength);
    v("stance_fraction", s.stanceFraction);
    v("knee_flexion_at_heel_strike_deg", s.kneeFlexionAtHeelStrike);
    v("knee_flexion_stance_min_deg", s.kneeFlexionStanceMin);
    v("knee_flexion_swing_peak_deg", s.kneeFlexionSwingPeak);
    v("pelvis_list_range_deg", s.pelvisListRange);
    v("pelvis_tilt_range_deg", s.pelvisTiltRange);
    v("pelvis_rotation_range_deg", s.pelvisRotationRange);
    v("frontal_angular_momentum_p2p", s.frontalAngularMomentumP2p);
    v("vertical_angular_momentum_p2p", s.verticalAngularMomentumP2p);
    v("early_swing_hip_flexion_moment_nm_per_kg", s.earlySwingHipFlexionMoment);
    v("so_force_jump", s.soForceJump);
    v("closure", s.closure);
  }
};

/// One curve against the measured walk's.
struct CurveSummary {
  double rms = 0, r = 0, min = 0, max = 0, referenceMin = 0, referenceMax = 0;  // deg, -, deg

  template <class Self, class V>
  static void fields(Self& s, V& v) {
    v("rms_deg", s.rms);
    v("r", s.r);
    v("min_deg", s.min);
    v("max_deg", s.max);
    v("reference_min_deg", s.referenceMin);
    v("reference_max_deg", s.referenceMax);
  }
};

/// EMG on/off agreement: mean and per group, fractions of the cycle.
struct EmgAgreementSummary {
  double mean = 0;
  KeyedList<double> groups;

  template <class Self, class V>
  static void fields(Self& s, V& v) {
    v("mean", s.mean);
    v("groups", s.groups);
  }
};

/// A gait's `comparison` object.
struct WalkComparisonSummary {
  std::optional<KeyedList<CurveSummary>> curves;  // with a measured walk: hip, knee, ankle
  std::optional<WalkMetricsSummary> reference;    // the measured walk's own measures
  std::optional<double> pelvisListRatio, pelvisTiltRatio, pelvisRotationRatio, frontalAngularMomentumRatio;  // -1: absent data
  std::optional<EmgAgreementSummary> emgTimingAgreement;  // with an EMG table

  template <class Self, class V>
  static void fields(Self& s, V& v) {
    v("curves", s.curves);
    v("reference", s.reference);
    v("pelvis_list_range_ratio", s.pelvisListRatio);
    v("pelvis_tilt_range_ratio", s.pelvisTiltRatio);
    v("pelvis_rotation_range_ratio", s.pelvisRotationRatio);
    v("frontal_angular_momentum_p2p_ratio", s.frontalAngularMomentumRatio);
    v("emg_timing_agreement", s.emgTimingAgreement);
  }
};

/// One criterion row (keyed by Criterion::key in `normal_gait_criteria`).
struct CriterionSummary {
  std::string criterion, measure, unit;
  double value = 0;
  std::optional<std::string> goal;
  std::optional<bool> met;

  template <class Self, class V>
  static void fields(Self& s, V& v) {
    v("criterion", s.criterion);
    v("measure", s.measure);
    v("value", s.value);
    v("unit", s.unit);
    v("goal", s.goal);
    v("met", s.met);
  }
};

WalkMetricsSummary summarizeWalkMetrics(const WalkRecord& r, const WalkMetrics& m);
/// `reference`: the measured walk's record (null when the comparison has none).
WalkComparisonSummary summarizeWalkComparison(const WalkComparison& c, const WalkRecord* reference);
/// The measured criteria, keyed by Criterion::key (unmeasured ones left out).
KeyedList<CriterionSummary> summarizeCriteria(const std::vector<Criterion>& rows);

}  // namespace gaitapp
