#pragma once
// The headline numbers of one gait (summary.json's `normal` / `pathological` objects;
// every field is documented in docs/study.md). One field list (GaitSummary::fields) serves
// the JSON writer and the reader (core/io/json_fields.h).
#include "core/gait/gait_result.h"
#include "core/gait/walk_summary.h"
#include "core/io/json_fields.h"
#include "core/model/model.h"

namespace gaitapp {

/// summary.json's gait object. Ranges are over the reported cycle.
struct GaitSummary {
  double speed = 0;                          // m/s
  double cycleTime = 0;                      // s
  double stepLength = 0, stepWidth = 0;      // m
  double stanceFraction = 0;                 // -
  double hipFlexionRange = 0;                // deg (right side)
  double kneePeakFlexion = 0;                // deg
  double ankleRange = 0;                     // deg
  double pelvisListRange = 0;                // deg
  double thoraxFrontalRange = 0;             // deg
  double thoraxLeanTowardStance = 0;         // deg
  double frontalAngularMomentumP2p = 0;      // kg m^2/s
  double peakHipAbductionMomentPerKg = 0;    // N m/kg
  double maxPelvisResidualForce = 0;         // N
  double maxPelvisResidualMoment = 0;        // N m
  double comMaxError = 0;                    // m
  double angularMomentumMaxRelError = 0;     // -
  double sagittalAngularMomentumOffset = 0;  // kg m^2/s
  double stanceFootMaxSlip = 0;              // m
  double maxReserveTorque = 0;               // N m
  double maxReserveFractionOfPeakTorque = 0; // -
  KeyedList<double> muscleForceIntegral;     // nmuscle: name -> N s
  // Issue 17's measures (docs/gait_metrics.md): absent, with metricsError, for a gait without
  // a complete step; with a study's <reference>, the comparison and the criteria.
  std::optional<WalkMetricsSummary> metrics;
  std::optional<std::string> metricsError;
  std::optional<WalkComparisonSummary> comparison;
  std::optional<KeyedList<CriterionSummary>> normalGaitCriteria;
  int warnings = 0;                          // frame warnings
  double wallSeconds = 0;                    // s: this evaluation

  template <class Self, class V>
  static void fields(Self& s, V& v) {
    v("speed_m_s", s.speed);
    v("cycle_time_s", s.cycleTime);
    v("step_length_m", s.stepLength);
    v("step_width_m", s.stepWidth);
    v("stance_fraction", s.stanceFraction);
    v("hip_flexion_range_deg", s.hipFlexionRange);
    v("knee_peak_flexion_deg", s.kneePeakFlexion);
    v("ankle_range_deg", s.ankleRange);
    v("pelvis_list_range_deg", s.pelvisListRange);
    v("thorax_frontal_range_deg", s.thoraxFrontalRange);
    v("thorax_lean_toward_stance_deg", s.thoraxLeanTowardStance);
    v("frontal_angular_momentum_p2p", s.frontalAngularMomentumP2p);
    v("peak_hip_abduction_moment_nm_per_kg", s.peakHipAbductionMomentPerKg);
    v("max_pelvis_residual_force_n", s.maxPelvisResidualForce);
    v("max_pelvis_residual_moment_nm", s.maxPelvisResidualMoment);
    v("com_max_error_m", s.comMaxError);
    v("angular_momentum_max_rel_error", s.angularMomentumMaxRelError);
    v("sagittal_angular_momentum_offset", s.sagittalAngularMomentumOffset);
    v("stance_foot_max_slip_m", s.stanceFootMaxSlip);
    v("max_reserve_torque_nm", s.maxReserveTorque);
    v("max_reserve_fraction_of_peak_torque", s.maxReserveFractionOfPeakTorque);
    v("muscle_force_integral_ns", s.muscleForceIntegral);
    v("metrics", s.metrics);
    v("metrics_error", s.metricsError);
    v("comparison", s.comparison);
    v("normal_gait_criteria", s.normalGaitCriteria);
    v("warnings", s.warnings);
    v("wall_s", s.wallSeconds);
  }
};

/// The summary of a gait.
GaitSummary summarizeGait(const Model& model, const GaitResult& r);

/// Sets s.metrics (core/gait/gait_metrics.h, docs/gait_metrics.md): the measures of the
/// reported cycle from its ground forces, or s.metricsError when it has no complete step.
void addWalkMetrics(const Model& model, const GaitResult& r, GaitSummary& s);

/// Integral over the cycle of a muscle's force (trapezoid), N s.
double forceIntegral(const GaitResult& r, int muscle);

/// Peak-to-peak of the frontal angular momentum (about the anterior axis), kg m^2/s.
double frontalAngularMomentumP2P(const GaitResult& r);

}  // namespace gaitapp
