#pragma once
// Robustness to weakness (docs/sweep.md, "Feasibility thresholds"): from a strength sweep's
// sweep.tsv, per combination of the other axes (e.g. per muscle group), the strength k below
// which no feasible gait was found - the smallest k whose study completed with summary.json
// status "feasible" (docs/study.md, "Feasibility").
#include <string>
#include <utility>
#include <vector>

namespace gaitapp {

struct FeasibilityThreshold {
  std::string group;       // the other axes' labels, e.g. "gmed"
  double threshold = 1;    // smallest feasible k (meaningless when feasible == 0)
  int feasible = 0;        // rows with status ok and feasibility "feasible"
  int infeasible = 0;      // rows with status ok and feasibility "infeasible"
  int failed = 0;          // rows that failed or did not complete
  // Every study of the group, by decreasing k: (k, 1 feasible / 0 infeasible / -1 failed).
  std::vector<std::pair<double, int>> studies;
};

/// Reads the text of a sweep.tsv with `k`, `status` and `feasibility` columns; groups in order
/// of first appearance. Empty when a column is missing.
std::vector<FeasibilityThreshold> feasibilityThresholds(const std::string& sweepTsvText);

/// thresholds.tsv: group, threshold_k ("none" without a feasible gait), feasible, infeasible,
/// failed.
std::string thresholdsTsv(const std::vector<FeasibilityThreshold>& thresholds);

}  // namespace gaitapp
