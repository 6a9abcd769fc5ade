#pragma once
// summary.json as a typed struct (docs/study.md, "Outputs"): summarizeStudy fills it from a
// StudyResult, studySummaryJson writes it, readStudySummary reads it back - all three through
// the one field list of each struct (core/io/json_fields.h). Whoever needs another process's
// results (the sweep's rows, its continuation seeds, the MPI messages) reads them with
// readStudySummary, not with string keys.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/gait/gait_summary.h"
#include "core/io/json_fields.h"

namespace gaitapp {

struct Study;
struct StudyResult;

/// Failed evaluations of one cause: how many, and the first one's message.
struct FailureCauseSummary {
  int count = 0;
  std::string first;

  template <class Self, class V>
  static void fields(Self& s, V& v) {
    v("count", s.count);
    v("first", s.first);
  }
};

/// A planner constraint g(p) >= 0 at the initial p and at the pathological gait's p.
struct ConstraintSummary {
  double initial = 0, final = 0;

  template <class Self, class V>
  static void fields(Self& s, V& v) {
    v("initial", s.initial);
    v("final", s.final);
  }
};

/// summary.json's `optimization` object.
struct OptimizationSummary {
  int iterations = 0, evaluations = 0, failedEvaluations = 0;
  KeyedList<FailureCauseSummary> failureCauses;         // by "stage: quantity"
  int rejectedPoints = 0;
  bool bestFeasible = true;
  std::optional<KeyedList<ConstraintSummary>> constraints;  // the planner's, when it has any
  int threads = 1;
  KeyedList<double> pInitial, pFinal;                   // np: parameter name -> value
  double objectiveInitial = 0, objectiveFinal = 0;
  double weakenedForceIntegralInitial = 0, weakenedForceIntegralFinal = 0;  // N s
  std::string status;  // Ipopt's, with " (threshold reached)", " (stalled)", " (interrupted: ...)"
  double wallSeconds = 0;

  template <class Self, class V>
  static void fields(Self& s, V& v) {
    v("iterations", s.iterations);
    v("evaluations", s.evaluations);
    v("failed_evaluations", s.failedEvaluations);
    v("failure_causes", s.failureCauses);
    v("rejected_points", s.rejectedPoints);
    v("best_feasible", s.bestFeasible);
    v("constraints", s.constraints);
    v("threads", s.threads);
    v("p_initial", s.pInitial);
    v("p_final", s.pFinal);
    v("objective_initial", s.objectiveInitial);
    v("objective_final", s.objectiveFinal);
    v("weakened_force_integral_initial_ns", s.weakenedForceIntegralInitial);
    v("weakened_force_integral_final_ns", s.weakenedForceIntegralFinal);
    v("status", s.status);
    v("wall_s", s.wallSeconds);
  }
  /// Ctrl-C stopped the optimization (the status says so): the results are the best so far.
  bool interrupted() const { return status.find("interrupted") != std::string::npos; }
};

/// One limit the reported gait exceeds (docs/study.md, "Feasibility"); keyed in `violations`
/// by the joint (reserves) or the quantity (pelvis residuals).
struct FeasibilityViolationSummary {
  std::string quantity;  // reserve_fraction, pelvis_residual_moment, pelvis_residual_force
  std::string joint;     // driven coordinate or "pelvis"
  double amount = 0, limit = 0;
  std::string unit;
  std::optional<double> peakTorque;  // reserves: the joint's peak |torque|, N m

  template <class Self, class V>
  static void fields(Self& s, V& v) {
    v("quantity", s.quantity);
    v("joint", s.joint);
    v("amount", s.amount);
    v("limit", s.limit);
    v("unit", s.unit);
    v("peak_torque_nm", s.peakTorque);
  }
};

/// summary.json's `feasibility` object: which gait was judged and what it exceeds.
struct FeasibilitySummary {
  std::string gait;  // "pathological" when the study optimized, else "normal"
  KeyedList<FeasibilityViolationSummary> violations;

  template <class Self, class V>
  static void fields(Self& s, V& v) {
    v("gait", s.gait);
    v("violations", s.violations);
  }
};

/// summary.json's `signature` object (docs/study.md, "Signatures"; core/gait/weakness_signature.h).
struct SignatureSummary {
  std::string group, label;
  KeyedList<double> normal;                   // criterion key -> value
  std::optional<KeyedList<double>> pathological;

  template <class Self, class V>
  static void fields(Self& s, V& v) {
    v("group", s.group);
    v("label", s.label);
    v("normal", s.normal);
    v("pathological", s.pathological);
  }
};

/// summary.json.
struct StudySummary {
  std::string study, model, planner;
  std::optional<std::string> weakness;        // Weakness::describe(), with a <weakness>
  GaitSummary normal;
  std::optional<GaitSummary> pathological;    // with an <optimizer>
  std::optional<OptimizationSummary> optimization;
  std::optional<SignatureSummary> signature;  // the weakened group's criteria, when it is one of the five
  std::optional<std::string> status;          // "feasible" / "infeasible" (absent in files before issue 18)
  std::optional<FeasibilitySummary> feasibility;
  double wallSeconds = 0;                     // s: the whole study
  // Which gaitapp wrote it; absent in files of schema 1 written before the stamp.
  std::optional<int> schemaVersion;
  std::optional<std::string> gaitappVersion, gitRevision;

  template <class Self, class V>
  static void fields(Self& s, V& v) {
    v("study", s.study);
    v("model", s.model);
    v("planner", s.planner);
    v("weakness", s.weakness);
    v("normal", s.normal);
    v("pathological", s.pathological);
    v("optimization", s.optimization);
    v("signature", s.signature);
    v("status", s.status);
    v("feasibility", s.feasibility);
    v("wall_s", s.wallSeconds);
    v("schema_version", s.schemaVersion);
    v("gaitapp_version", s.gaitappVersion);
    v("git_revision", s.gitRevision);
  }
  /// The study's resulting gait: the pathological one when it optimized, else the normal one.
  const GaitSummary& gait() const { return pathological ? *pathological : normal; }
};

/// The summary of a study's result (wall_s = result.wallSeconds), stamped with this gaitapp.
StudySummary summarizeStudy(const Study& study, const StudyResult& result);

/// summary.json's object, the one writer.
nlohmann::ordered_json studySummaryJson(const StudySummary& summary);

/// summary.json read back; `file` names it in errors. Throws InputError "file: <key>: ..." at
/// the first missing or mistyped field, "file: ..." when the text is not JSON.
StudySummary readStudySummary(const nlohmann::ordered_json& j, const std::string& file);
StudySummary parseStudySummary(const std::string& text, const std::string& file);

}  // namespace gaitapp
