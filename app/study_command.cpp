// `gaitapp STUDY.xml [--out DIR] [--threads N]`: the main job. Runs the study's normal gait
// (and, when the study has an <optimizer>, the pathological gait) and writes the outputs of
// docs/study.md.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/options.h"
#include "core/common/version.h"
#include "core/gait/gait_outputs.h"
#include "core/gait/gait_summary.h"
#include "core/io/atomic_file.h"
#include "core/plugin/plugin_loader.h"
#include "core/optimize/composite_objective.h"
#include "core/optimize/outer_optimizer.h"
#include "core/optimize/weakness.h"
#include "core/report/report.h"
#include "core/study/study_setup.h"
#include "core/io/table.h"

namespace gaitapp::app {

namespace {

std::string fmt(double v, const char* f = "%.3g") {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// optimization.sto: per iteration p, J and its terms.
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

double integralOf(const GaitResult& r, const std::vector<int>& muscles) {
  double s = 0;
  for (int m : muscles) s += forceIntegral(r, m);
  return s;
}

}  // namespace

int runStudy(Registry& registry, const std::vector<std::string>& args) {
  Options o("study", {{"out"}, {"threads"}, {"no-report", false}}, args);
  if (o.positional().size() != 1)
    throw UsageError("usage: gaitapp STUDY.xml [--out DIR] [--threads N] [--no-report]");
  const auto wall0 = std::chrono::steady_clock::now();
  StudySpec study = readStudy(o.positional()[0]);
  if (o.has("out")) study.outputDir = o.get("out");
  if (o.has("threads")) study.optimizer.threads = o.getInt("threads", 0);
  for (const auto& lib : study.pluginLibraries) loadPlugin(registry, lib, SourceLoc{study.file, 0, "plugins"});

  // Everything is read and checked before any computation or output.
  auto model = loadModel(study.modelFile, registry);
  auto planner = makeStudyPlanner(study, *model, registry);
  std::vector<std::string> muscleNames;
  for (const auto& m : model->muscles()) muscleNames.push_back(m.name);
  WeaknessApplication weak = study.hasWeakness ? resolveWeakness(study.weakness, muscleNames) : noWeakness(model->nmuscle());
  std::unique_ptr<CompositeObjective> objective;
  OuterOptions outer;
  if (study.optimize) {
    if (study.objectives.empty()) throw InputError(study.optimizer.loc, "<optimizer> needs at least one <objective>");
    objective = std::make_unique<CompositeObjective>(registry, study.objectives, objectiveContext(*model, weak),
                                                     study.optimizer.loc);
    outer = OuterOptions::fromSpec(study.optimizer);
  }
  GaitPipeline healthy(*model, *planner, makePipelineSettings(study, {}));
  GaitPipeline weakened(*model, *planner,
                        makePipelineSettings(study, weak.mode == "weaken" ? weak.activationUpperBound : std::vector<double>{}));
  // An unusable <output> folder is an error at that element; one from --out names the folder.
  OutputDir out = [&] {
    try {
      return OutputDir(study.outputDir);
    } catch (const InputError& e) {
      if (o.has("out") || study.outputLoc.line == 0) throw;
      throw InputError(study.outputLoc, "'" + study.outputDir + "': " + e.message());
    }
  }();

  // The normal gait: the healthy model at the study's initial parameters.
  Eigen::VectorXd p0(planner->parameters().size());
  for (size_t i = 0; i < planner->parameters().size(); ++i) p0[i] = planner->parameters()[i].value;
  PipelineWorkspace ws0(healthy);
  GaitResult normal = healthy.evaluate(p0, ws0);
  for (const auto& w : normal.warnings) std::fprintf(stderr, "gaitapp: warning: normal gait: %s\n", w.c_str());
  writeGaitFiles(*model, normal, out.file("normal"));
  std::printf("normal gait: %.3f m/s, cycle %.3f s, %d frames, %.3f s\n", normal.speed, normal.cycleTime,
              normal.nframe(), normal.wallSeconds);

  nlohmann::ordered_json summary;
  summary["study"] = study.name;
  summary["model"] = study.modelFile;
  summary["planner"] = study.plannerType;
  if (study.hasWeakness) summary["weakness"] = weak.describe();
  summary["normal"] = summarizeGait(*model, normal);

  // The pathological gait: the outer optimization over p with the weakened model.
  std::unique_ptr<GaitResult> patho;
  bool interrupted = false;
  if (study.optimize) {
    const int threads = outer.threads > 0 ? outer.threads : std::max(1u, std::thread::hardware_concurrency());
    std::vector<std::unique_ptr<PipelineWorkspace>> ws;
    for (int t = 0; t < std::min(threads, static_cast<int>(p0.size()) + 1); ++t)
      ws.push_back(std::make_unique<PipelineWorkspace>(weakened));
    OptimizationResult opt = optimizeGait(planner->parameters(), *objective,
                                          [&](const Eigen::VectorXd& p, int thread) { return weakened.evaluate(p, *ws[thread]); },
                                          outer, OuterConstraints::of(*planner));
    patho = std::make_unique<GaitResult>(opt.best);
    for (const auto& w : patho->warnings) std::fprintf(stderr, "gaitapp: warning: pathological gait: %s\n", w.c_str());
    writeGaitFiles(*model, *patho, out.file("pathological"));
    writeOptimizationTable(opt, out.file("optimization.sto"));
    summary["pathological"] = summarizeGait(*model, *patho);
    nlohmann::ordered_json oj, pi, pf;
    for (size_t i = 0; i < opt.parameterNames.size(); ++i) {
      pi[opt.parameterNames[i]] = opt.pInitial[i];
      pf[opt.parameterNames[i]] = patho->p[i];
    }
    oj["iterations"] = opt.iterations;
    oj["evaluations"] = opt.evaluations;
    oj["failed_evaluations"] = opt.failedEvaluations;
    nlohmann::ordered_json causes = nlohmann::ordered_json::object();
    for (const auto& [cause, c] : opt.failureCauses) causes[cause] = {{"count", c.count}, {"first", c.first}};
    oj["failure_causes"] = causes;
    oj["rejected_points"] = opt.rejectedPoints;
    oj["best_feasible"] = opt.bestFeasible;
    // The planner's constraints g(p) >= 0 at the initial p and at the pathological gait's p.
    if (!opt.constraintNames.empty()) {
      Eigen::VectorXd gFinal;
      planner->constraintValues(patho->p, gFinal);
      nlohmann::ordered_json cj;
      for (size_t j = 0; j < opt.constraintNames.size(); ++j)
        cj[opt.constraintNames[j]] = {{"initial", opt.constraintsInitial[j]}, {"final", gFinal[j]}};
      oj["constraints"] = cj;
    }
    oj["threads"] = opt.threads;
    oj["p_initial"] = pi;
    oj["p_final"] = pf;
    oj["objective_initial"] = opt.objectiveInitial;
    oj["objective_final"] = opt.objectiveBest;
    oj["weakened_force_integral_initial_ns"] = integralOf(normal, weak.muscles);
    oj["weakened_force_integral_final_ns"] = integralOf(*patho, weak.muscles);
    oj["status"] = opt.status + (opt.thresholdReached ? " (threshold reached)" : "") +
                   (opt.stalled ? " (stalled)" : "") + (opt.interrupted ? " (interrupted: results so far)" : "");
    oj["wall_s"] = opt.wallSeconds;
    summary["optimization"] = oj;
    interrupted = opt.interrupted;
  }
  summary["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  summary["schema_version"] = kSummarySchemaVersion;  // which gaitapp wrote it (docs/study.md)
  summary["gaitapp_version"] = version();
  summary["git_revision"] = gitRevision();
  writeTextAtomically(out.file("summary.json"), summary.dump(2) + "\n");

  // The offscreen report (video, figures, index.html).
  if (!o.has("no-report") && !interrupted) {
    ReportInput in(*model, normal, patho.get());
    in.studyName = study.name;
    in.weakenedMuscles = weak.names;
    const auto& n = summary["normal"];
    auto row = [&](const std::string& label, const char* key, const char* f) {
      std::array<std::string, 3> r{label, fmt(n[key].get<double>(), f), ""};
      if (patho) r[2] = fmt(summary["pathological"][key].get<double>(), f);
      in.headline.push_back(r);
    };
    row("speed (m/s)", "speed_m_s", "%.2f");
    row("trunk lateral tilt range (deg)", "thorax_frontal_range_deg", "%.1f");
    row("frontal angular momentum p-p (kg m^2/s)", "frontal_angular_momentum_p2p", "%.2f");
    row("peak hip abduction moment (N m/kg)", "peak_hip_abduction_moment_nm_per_kg", "%.2f");
    if (!weak.muscles.empty()) {
      std::array<std::string, 3> r{"weakened muscles' force integral (N s)", fmt(integralOf(normal, weak.muscles), "%.1f"), ""};
      if (patho) r[2] = fmt(integralOf(*patho, weak.muscles), "%.1f");
      in.headline.push_back(r);
    }
    in.dataFiles = {"summary.json", "normal/motion.mot", "normal/muscle_forces.sto", "normal/joint_torques.sto",
                    "normal/com.sto", "normal/angular_momentum.sto"};
    if (patho)
      for (const char* f : {"pathological/motion.mot", "pathological/muscle_forces.sto", "pathological/joint_torques.sto",
                            "pathological/com.sto", "pathological/angular_momentum.sto", "optimization.sto"})
        in.dataFiles.push_back(f);
    ReportStats rs = writeReport(in, out.path());
    std::printf("report: %s/report/index.html (%.1f s)\n", out.path().c_str(), rs.totalMs / 1000);
  }
  std::printf("wrote %s\n", out.path().c_str());
  if (interrupted) {
    // Ctrl-C: the optimization stopped after the running iteration; what is written is complete
    // (the best gait found so far) and summary.json says so. Exit status 130 (128 + SIGINT).
    std::fprintf(stderr, "gaitapp: interrupted: the optimization stopped early; %s holds the best gait so far\n",
                 out.path().c_str());
    return 130;
  }
  return 0;
}

}  // namespace gaitapp::app
