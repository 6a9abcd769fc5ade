#pragma once
// The criteria a human normal gait meets (issue 17, criteria 1-4; docs/gait_metrics.md),
// each a measured value against its goal: printed by `gaitapp compare`, written to
// summary.json (`normal_gait_criteria`, core/gait/walk_summary.h) and set as markdown into docs/results.md.
#include <string>
#include <vector>

#include "core/gait/gait_metrics.h"
#include "core/gait/walk_comparison.h"

namespace gaitapp {

struct Criterion {
  std::string key;      // stable name (summary.json's normal_gait_criteria), e.g. "knee_flexion_at_heel_strike"
  std::string id;       // the criterion number ("2"); "-" for a measure without a goal
  std::string what;     // e.g. "knee flexion at heel strike (worse leg)"
  std::string unit;     // e.g. "deg"
  double value = 0;
  double lo = -INFINITY, hi = INFINITY;  // goal: lo <= value <= hi
  bool measured = true; // false: the data for it is missing (no reference, no EMG table)

  bool met() const { return measured && value >= lo && value <= hi; }
  std::string goal() const;  // "<= 10", ">= 0.9", "95-120", "" (no goal)
};

/// The criteria of a walk; those of criteria 3 and 4 that need a measured walk or an EMG
/// table are listed unmeasured when `comparison` is null (or has no EMG).
std::vector<Criterion> normalGaitCriteria(const WalkMetrics& m, const WalkComparison* comparison);

/// A plain-text table (value, goal, met), or a markdown one.
std::string formatCriteria(const std::vector<Criterion>& rows, bool markdown);


}  // namespace gaitapp
