#include "core/study/study_summary.h"

#include "core/common/version.h"
#include "core/gait/weakness_signature.h"
#include "core/study/study_compile.h"
#include "core/study/study_run.h"

namespace gaitapp {

namespace {

// With <reference>: a gait beside the measured walk and the EMG table, and the criteria of a
// human normal gait (docs/gait_metrics.md).
void addComparison(const Study& study, const GaitResult& gait, GaitSummary& s) {
  if (!study.reference || !s.metrics) return;
  const WalkRecord w = walkRecordOf(*study.model, gait);
  const WalkMetrics m = measureWalk(w);
  const WalkComparison c = compareWalks(w, m, study.reference.get(), study.emg);
  s.comparison = summarizeWalkComparison(c, study.reference.get());
  s.normalGaitCriteria = summarizeCriteria(normalGaitCriteria(m, &c));
}

}  // namespace

StudySummary summarizeStudy(const Study& study, const StudyResult& res) {
  const StudySpec& spec = study.spec;
  StudySummary s;
  s.study = spec.name;
  s.model = spec.modelFile;
  s.planner = spec.plannerType;
  if (spec.hasWeakness) s.weakness = study.weakness.describe();
  s.normal = summarizeGait(*study.model, res.normal);
  addComparison(study, res.normal, s.normal);
  if (const OptimizationResult* opt = res.optimization ? &*res.optimization : nullptr) {
    const GaitResult& patho = opt->best;
    s.pathological = summarizeGait(*study.model, patho);
    addComparison(study, patho, *s.pathological);
    OptimizationSummary& o = s.optimization.emplace();
    for (size_t i = 0; i < opt->parameterNames.size(); ++i) {
      o.pInitial.emplace_back(opt->parameterNames[i], opt->pInitial[i]);
      o.pFinal.emplace_back(opt->parameterNames[i], patho.p[i]);
    }
    o.iterations = opt->iterations;
    o.evaluations = opt->evaluations;
    o.failedEvaluations = opt->failedEvaluations;
    for (const auto& [cause, c] : opt->failureCauses) o.failureCauses.emplace_back(cause, FailureCauseSummary{c.count, c.first});
    o.rejectedPoints = opt->rejectedPoints;
    o.bestFeasible = opt->bestFeasible;
    // The planner's constraints g(p) >= 0 at the initial p and at the pathological gait's p.
    if (!opt->constraintNames.empty()) {
      auto& cs = o.constraints.emplace();
      for (size_t j = 0; j < opt->constraintNames.size(); ++j)
        cs.emplace_back(opt->constraintNames[j], ConstraintSummary{opt->constraintsInitial[j], res.constraintsFinal[j]});
    }
    o.threads = opt->threads;
    o.objectiveInitial = opt->objectiveInitial;
    o.objectiveFinal = opt->objectiveBest;
    o.weakenedForceIntegralInitial = res.weakForceIntegralNormal;
    o.weakenedForceIntegralFinal = res.weakForceIntegralPathological;
    o.status = opt->status + (opt->thresholdReached ? " (threshold reached)" : "") + (opt->stalled ? " (stalled)" : "") +
               (opt->interrupted ? " (interrupted: results so far)" : "");
    o.wallSeconds = opt->wallSeconds;
  }
  // The weakened group's clinical signature, for each gait (core/gait/weakness_signature.h).
  const WeaknessSignature sig = weaknessSignature(study.weakness.names);
  if (!sig.group.empty()) {
    SignatureSummary& g = s.signature.emplace();
    g.group = sig.group;
    g.label = sig.label;
    for (const SignatureQuantity& q : sig.quantities) g.normal.emplace_back(q.key, q.value(res.normal));
    if (const GaitResult* patho = res.pathological()) {
      auto& p = g.pathological.emplace();
      for (const SignatureQuantity& q : sig.quantities) p.emplace_back(q.key, q.value(*patho));
    }
  }
  // The reported gait's feasibility (docs/study.md, "Feasibility").
  s.status = res.feasibility.feasible ? "feasible" : "infeasible";
  FeasibilitySummary& f = s.feasibility.emplace();
  f.gait = res.optimization ? "pathological" : "normal";
  for (const FeasibilityViolation& v : res.feasibility.violations) {
    FeasibilityViolationSummary e{v.quantity, v.joint, v.amount, v.limit, v.unit, std::nullopt};
    if (v.quantity == "reserve_fraction") e.peakTorque = v.peakTorque;
    f.violations.emplace_back(v.quantity == "reserve_fraction" ? v.joint : v.quantity, e);
  }
  s.wallSeconds = res.wallSeconds;
  s.schemaVersion = kSummarySchemaVersion;  // which gaitapp wrote it (docs/study.md)
  s.gaitappVersion = version();
  s.gitRevision = gitRevision();
  return s;
}

nlohmann::ordered_json studySummaryJson(const StudySummary& summary) { return toJsonObject(summary); }

StudySummary readStudySummary(const nlohmann::ordered_json& j, const std::string& file) {
  return readJsonObject<StudySummary>(j, file);
}

StudySummary parseStudySummary(const std::string& text, const std::string& file) {
  nlohmann::ordered_json j;
  try {
    j = nlohmann::ordered_json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // e.what(): "[json.exception.parse_error.101] parse error at line 3, column 5: ..."
    const std::string what = e.what();
    const size_t at = what.find("parse error");
    throw InputError(SourceLoc{file, 0, ""}, "not JSON: " + (at == std::string::npos ? what : what.substr(at)));
  }
  return readStudySummary(j, file);
}

}  // namespace gaitapp
