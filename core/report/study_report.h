#pragma once
// A study's report (<out>/report/: video, figures, index.html; core/report/report.h) from its
// compiled Study and its StudyResult: the headline table and the data files to link.
#include <string>

#include "core/report/report.h"
#include "core/study/study_run.h"

namespace gaitapp {

/// Writes <outDir>/report/ (video size and length from `options`). Returns what writeReport returns.
ReportStats writeStudyReport(const Study& study, const StudyResult& result, const std::string& outDir,
                             const ReportOptions& options = {});

}  // namespace gaitapp
