// `gaitapp compare`: a gait folder measured against issue 17's criteria of a human normal
// gait (core/gait/gait_criteria.h), optionally beside a measured walk and an EMG timing table.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/options.h"
#include "core/gait/gait_criteria.h"
#include "core/gait/walk_record_io.h"
#include "core/gait/walk_summary.h"
#include "core/io/json_file.h"
#include "core/io/table.h"
#include "core/report/report_module.h"
#include "core/study/study_spec.h"
#include "core/study/study_summary.h"

namespace gaitapp::app {

namespace fs = std::filesystem;

namespace {

std::string slurpFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// `--json`: the measures, the comparison and the criteria (core/gait/walk_summary.h).
struct CompareSummary {
  std::string folder;
  WalkMetricsSummary metrics;
  std::optional<WalkComparisonSummary> comparison;
  KeyedList<CriterionSummary> criteria;

  template <class Self, class V>
  static void fields(Self& s, V& v) {
    v("folder", s.folder);
    v("metrics", s.metrics);
    v("comparison", s.comparison);
    v("criteria", s.criteria);
  }
};

// The study summary beside a gait folder (../summary.json), when there is one: its model and
// the folder's gait (normal, pathological) give the model, the cycle time and the speed.
std::optional<StudySummary> studySummaryOf(const fs::path& folder) {
  const fs::path file = folder.parent_path() / "summary.json";
  if (!fs::is_regular_file(file)) return std::nullopt;
  return parseStudySummary(slurpFile(file.string()), file.string());
}

// Both walks' curves over their cycles, 101 points: percent, gait:<coordinate>, reference:<coordinate>.
Table cycleCurvesTable(const WalkRecord& walk, const WalkMetrics& m, const WalkRecord& ref, const WalkMetrics& refMetrics) {
  const std::vector<std::string> names = {"hip_flexion_r", "knee_angle_r",  "ankle_angle_r",
                                          "pelvis_list",   "pelvis_tilt",   "pelvis_rotation"};
  const Eigen::MatrixXd a = normalizedCycle(walk, m.events, names), b = normalizedCycle(ref, refMetrics.events, names);
  Table t;
  t.firstLabel = "percent";
  t.time = Eigen::VectorXd::LinSpaced(a.rows(), 0, 100);
  t.data.resize(a.rows(), 2 * names.size());
  for (size_t k = 0; k < names.size(); ++k) {
    t.labels.push_back("gait:" + names[k]);
    t.labels.push_back("reference:" + names[k]);
    t.data.col(2 * k) = a.col(k);
    t.data.col(2 * k + 1) = b.col(k);
  }
  t.comments.push_back("gaitapp compare: one cycle, right heel strike to right heel strike, deg");
  return t;
}

}  // namespace

int runCompare(Registry& registry, const std::vector<std::string>& args) {
  Options o("compare", {{"model"}, {"reference"}, {"reference-loads"}, {"reference-model"}, {"emg"}, {"json"},
                        {"markdown", false}, {"curves"}, {"figure"}},
            args);
  if (o.positional().size() != 1) throw UsageError("compare: give one gait folder (e.g. out/normal_gait/normal)");
  if ((o.has("curves") || o.has("figure")) && !o.has("reference"))
    throw UsageError("compare: --curves and --figure need --reference (the measured walk to set the curves beside)");
  if (o.has("reference") != o.has("reference-loads"))
    throw UsageError("compare: --reference and --reference-loads go together (the motion and its ground forces)");
  const std::string folder = o.positional()[0];
  fs::path dir = fs::path(folder).lexically_normal();
  if (dir.filename().empty()) dir = dir.parent_path();
  const std::optional<StudySummary> summary = studySummaryOf(dir);
  const GaitSummary* gait = !summary ? nullptr
                            : dir.filename() == "normal" ? &summary->normal
                            : dir.filename() == "pathological" && summary->pathological ? &*summary->pathological
                                                                                        : nullptr;
  std::string modelFile = bundledModelPath();
  if (summary && fs::exists(summary->model)) modelFile = summary->model;
  auto model = loadModel(o.get("model", modelFile), registry);
  const WalkRecord walk =
      readGaitFolder(*model, folder, gait ? gait->cycleTime : 0, gait ? gait->speed * gait->cycleTime : 0);
  const WalkMetrics metrics = measureWalk(walk);
  // Everything is read before anything is printed.
  std::unique_ptr<Model> refModel;
  WalkRecord reference;
  if (o.has("reference")) {
    if (o.has("reference-model")) refModel = loadModel(o.require("reference-model"), registry);
    reference = readMeasuredWalk(refModel ? *refModel : *model, o.require("reference"), o.require("reference-loads"));
  }
  const std::vector<EmgGroup> emg = o.has("emg") ? readEmgTiming(o.require("emg")) : std::vector<EmgGroup>{};
  const bool compared = o.has("reference") || o.has("emg");
  WalkComparison comparison;
  if (compared) comparison = compareWalks(walk, metrics, o.has("reference") ? &reference : nullptr, emg);
  const std::vector<Criterion> rows = normalGaitCriteria(metrics, compared ? &comparison : nullptr);

  std::printf("%s: cycle %.3f-%.3f s (right heel strike to right heel strike, vertical force through %g N)\n",
              folder.c_str(), metrics.events.cycleStart, metrics.events.cycleEnd, WalkMetricsOptions{}.contactThreshold);
  if (comparison.hasReference) {
    const WalkMetrics& r = comparison.reference;
    std::printf("reference %s: cycle %.3f-%.3f s, cadence %.1f steps/min, speed %.2f m/s, frontal L p2p %.2f kg m^2/s\n",
                o.require("reference").c_str(), r.events.cycleStart, r.events.cycleEnd, r.cadence, r.speed,
                r.frontalAngularMomentumP2P);
    for (const CurveComparison& c : comparison.curves)
      std::printf("  %-14s range %6.1f .. %5.1f deg (reference %6.1f .. %5.1f)\n", c.coordinate.c_str(), c.min, c.max,
                  c.refMin, c.refMax);
  }
  for (const auto& [group, v] : comparison.emgAgreement) std::printf("  EMG %-10s agreement %.2f\n", group.c_str(), v);
  std::printf("\n%s", formatCriteria(rows, o.has("markdown")).c_str());
  if (o.has("curves") || o.has("figure")) {
    const Table curves = cycleCurvesTable(walk, metrics, reference, comparison.reference);
    if (o.has("curves")) {
      writeTsv(curves, o.require("curves"));
      std::printf("wrote %s\n", o.require("curves").c_str());
    }
    if (o.has("figure")) {
      // The report library (PLplot) is loaded for the figure only.
      reportModule().writeCycleCurvesPlot(curves, "gaitapp", "measured walk",
                                          o.require("figure"));
      std::printf("wrote %s\n", o.require("figure").c_str());
    }
  }
  if (o.has("json")) {
    CompareSummary j;
    j.folder = folder;
    j.metrics = summarizeWalkMetrics(walk, metrics);
    if (compared) j.comparison = summarizeWalkComparison(comparison, o.has("reference") ? &reference : nullptr);
    j.criteria = summarizeCriteria(rows);
    writeJsonAtomically(o.require("json"), toJsonObject(j));
    std::printf("wrote %s\n", o.require("json").c_str());
  }
  return 0;
}

}  // namespace gaitapp::app
