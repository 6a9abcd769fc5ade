#include "core/study/study_outputs.h"

#include <filesystem>

#include "core/gait/gait_outputs.h"
#include "core/io/json_file.h"
#include "core/io/atomic_file.h"
#include "core/io/table.h"
#include "core/study/study_summary.h"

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

void writeStudyFiles(const Study& study, const StudyResult& res, const std::string& dir) {
  const fs::path d(dir);
  writeGaitFiles(*study.model, res.normal, (d / "normal").string());
  if (const GaitResult* patho = res.pathological()) {
    writeGaitFiles(*study.model, *patho, (d / "pathological").string());
    writeOptimizationTable(*res.optimization, (d / "optimization.sto").string());
  }
  writeJsonAtomically((d / "summary.json").string(), studySummaryJson(summarizeStudy(study, res)));  // refuses NaN / inf
}

}  // namespace gaitapp
