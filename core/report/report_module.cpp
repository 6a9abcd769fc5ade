// The report library's one exported entry (core/report/report_module.h).
#include "core/report/report_module.h"

#include "core/report/cycle_curves_plot.h"
#include "core/report/study_report.h"
#include "core/report/sweep_plot.h"

namespace gaitapp {
namespace {

double studyReport(const Study& study, const StudyResult& result, const std::string& outDir) {
  return writeStudyReport(study, result, outDir).totalMs / 1000;
}

}  // namespace
}  // namespace gaitapp

extern "C" const gaitapp::ReportModule* gaitapp_report_module() {
  static const gaitapp::ReportModule module = [] {
    gaitapp::ReportModule m;
    m.version = gaitapp::kReportModuleVersion;
    m.writeStudyReport = gaitapp::studyReport;
    m.writeStrengthPlot = gaitapp::writeStrengthPlot;
    m.writeThresholdPlot = gaitapp::writeThresholdPlot;
    m.renderMotionVideo = gaitapp::renderMotionVideo;
    m.writeCycleCurvesPlot = gaitapp::writeCycleCurvesPlot;
    return m;
  }();
  return &module;
}
