#pragma once
// The files of a study, free functions over its StudyResult (docs/study.md, "Outputs"):
// normal/ and pathological/ (core/gait/gait_outputs.h), optimization.sto and summary.json.
// summary.json is written by studySummaryJson alone (core/study/study_summary.h).
#include <string>

#include "core/study/study_run.h"

namespace gaitapp {

/// optimization.sto: per iteration p, J and its terms, evaluations and elapsed time.
void writeOptimizationTable(const OptimizationResult& o, const std::string& path);

/// Writes normal/, pathological/ and optimization.sto (with <optimizer>) and summary.json into
/// dir (an existing folder), each file atomically.
void writeStudyFiles(const Study& study, const StudyResult& result, const std::string& dir);

}  // namespace gaitapp
