#pragma once
// The files of a study, free functions over its StudyResult (docs/study.md, "Outputs"):
// normal/ and pathological/ (core/gait/gait_outputs.h), optimization.sto and summary.json.
// summary.json is written by studySummaryJson alone.
#include <string>

#include <nlohmann/json.hpp>

#include "core/study/study_run.h"

namespace gaitapp {

/// summary.json's object (every field documented in docs/study.md), wall_s = result.wallSeconds.
nlohmann::ordered_json studySummaryJson(const Study& study, const StudyResult& result);

/// optimization.sto: per iteration p, J and its terms, evaluations and elapsed time.
void writeOptimizationTable(const OptimizationResult& o, const std::string& path);

/// Writes normal/, pathological/ and optimization.sto (with <optimizer>) and summary.json into
/// dir (an existing folder), each file atomically.
void writeStudyFiles(const Study& study, const StudyResult& result, const std::string& dir);

}  // namespace gaitapp
