#include "core/study/study_outputs.h"

#include <filesystem>

#include "core/common/version.h"
#include "core/gait/gait_outputs.h"
#include "core/gait/gait_summary.h"
#include "core/gait/weakness_signature.h"
#include "core/io/json_file.h"
#include "core/io/atomic_file.h"
#include "core/io/table.h"

namespace gaitapp {

namespace fs = std::filesystem;

void writeOptimizationTable(const OptimizationResult& o, const std::string& path) {
  Table t;
  t.name = "Outer optimization (per iteration)";
  t.firstLabel = "iteration";
  t.labels = o.parameterNames;
  t.labels.push_back("objective");
  for (const auto& l : o.termLabels) t.labels.push_back(l);
  t.labels.push_back("evaluations");
  t.labels.push_back("elapsed_s");
  const int n = static_cast<int>(o.history.size());
  t.time.resize(n);
  t.data.resize(n, t.ncol());
  for (int i = 0; i < n; ++i) {
    const auto& h = o.history[i];
    t.time[i] = h.iteration;
    int c = 0;
    for (int k = 0; k < h.p.size(); ++k) t.data(i, c++) = h.p[k];
    t.data(i, c++) = h.objective;
    for (int k = 0; k < h.terms.size(); ++k) t.data(i, c++) = h.terms[k];
    t.data(i, c++) = h.evaluations;
    t.data(i, c++) = h.elapsed;
  }
  writeStorage(t, path);
}

nlohmann::ordered_json studySummaryJson(const Study& study, const StudyResult& res) {
  const StudySpec& spec = study.spec;
  nlohmann::ordered_json summary;
  summary["study"] = spec.name;
  summary["model"] = spec.modelFile;
  summary["planner"] = spec.plannerType;
  if (spec.hasWeakness) summary["weakness"] = study.weakness.describe();
  summary["normal"] = summarizeGait(*study.model, res.normal);
  if (const OptimizationResult* opt = res.optimization ? &*res.optimization : nullptr) {
    const GaitResult& patho = opt->best;
    summary["pathological"] = summarizeGait(*study.model, patho);
    nlohmann::ordered_json oj, pi, pf;
    for (size_t i = 0; i < opt->parameterNames.size(); ++i) {
      pi[opt->parameterNames[i]] = opt->pInitial[i];
      pf[opt->parameterNames[i]] = patho.p[i];
    }
    oj["iterations"] = opt->iterations;
    oj["evaluations"] = opt->evaluations;
    oj["failed_evaluations"] = opt->failedEvaluations;
    nlohmann::ordered_json causes = nlohmann::ordered_json::object();
    for (const auto& [cause, c] : opt->failureCauses) causes[cause] = {{"count", c.count}, {"first", c.first}};
    oj["failure_causes"] = causes;
    oj["rejected_points"] = opt->rejectedPoints;
    oj["best_feasible"] = opt->bestFeasible;
    // The planner's constraints g(p) >= 0 at the initial p and at the pathological gait's p.
    if (!opt->constraintNames.empty()) {
      nlohmann::ordered_json cj;
      for (size_t j = 0; j < opt->constraintNames.size(); ++j)
        cj[opt->constraintNames[j]] = {{"initial", opt->constraintsInitial[j]}, {"final", res.constraintsFinal[j]}};
      oj["constraints"] = cj;
    }
    oj["threads"] = opt->threads;
    oj["p_initial"] = pi;
    oj["p_final"] = pf;
    oj["objective_initial"] = opt->objectiveInitial;
    oj["objective_final"] = opt->objectiveBest;
    oj["weakened_force_integral_initial_ns"] = res.weakForceIntegralNormal;
    oj["weakened_force_integral_final_ns"] = res.weakForceIntegralPathological;
    oj["status"] = opt->status + (opt->thresholdReached ? " (threshold reached)" : "") +
                   (opt->stalled ? " (stalled)" : "") + (opt->interrupted ? " (interrupted: results so far)" : "");
    oj["wall_s"] = opt->wallSeconds;
    summary["optimization"] = oj;
  }
  // The weakened group's clinical signature, for each gait (core/gait/weakness_signature.h).
  const WeaknessSignature sig = weaknessSignature(study.weakness.names);
  if (!sig.group.empty()) {
    nlohmann::ordered_json sj;
    sj["group"] = sig.group;
    sj["label"] = sig.label;
    for (const auto& [name, gait] : {std::pair<const char*, const GaitResult*>{"normal", &res.normal},
                                     {"pathological", res.pathological()}}) {
      if (!gait) continue;
      nlohmann::ordered_json q;
      for (const SignatureQuantity& k : sig.quantities) q[k.key] = k.value(*gait);
      sj[name] = q;
    }
    summary["signature"] = sj;
  }
  // The reported gait's feasibility (docs/study.md, "Feasibility").
  summary["status"] = res.feasibility.feasible ? "feasible" : "infeasible";
  nlohmann::ordered_json fj;
  fj["gait"] = res.optimization ? "pathological" : "normal";
  nlohmann::ordered_json vj = nlohmann::ordered_json::array();
  for (const FeasibilityViolation& v : res.feasibility.violations) {
    nlohmann::ordered_json e{{"quantity", v.quantity}, {"joint", v.joint}, {"amount", v.amount},
                             {"limit", v.limit}, {"unit", v.unit}};
    if (v.quantity == "reserve_fraction") e["peak_torque_nm"] = v.peakTorque;
    vj.push_back(e);
  }
  fj["violations"] = vj;
  summary["feasibility"] = fj;
  summary["wall_s"] = res.wallSeconds;
  summary["schema_version"] = kSummarySchemaVersion;  // which gaitapp wrote it (docs/study.md)
  summary["gaitapp_version"] = version();
  summary["git_revision"] = gitRevision();
  return summary;
}

void writeStudyFiles(const Study& study, const StudyResult& res, const std::string& dir) {
  const fs::path d(dir);
  writeGaitFiles(*study.model, res.normal, (d / "normal").string());
  if (const GaitResult* patho = res.pathological()) {
    writeGaitFiles(*study.model, *patho, (d / "pathological").string());
    writeOptimizationTable(*res.optimization, (d / "optimization.sto").string());
  }
  writeJsonAtomically((d / "summary.json").string(), studySummaryJson(study, res));  // refuses NaN / inf
}

}  // namespace gaitapp
