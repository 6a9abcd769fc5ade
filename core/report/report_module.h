#pragma once
// The report library's entry points (libgaitapp_report.so: core/render + core/report, linking
// OSMesa with LLVM, libav, PLplot, FreeType, libpng). The lower libraries and the `gaitapp`
// executable do not link it: reportModule() loads it with dlopen the first time a command
// needs a video, a figure or a report (docs/architecture.md), so `gaitapp --help`, `inspect`
// or `so` never load GL.
#include <string>

#include "core/dynamics/motion.h"
#include "core/io/table.h"
#include "core/model/model.h"
#include "core/report/motion_video.h"

namespace gaitapp {

struct Study;
struct StudyResult;

struct ReportModule {
  int version = 0;  // kReportModuleVersion of the library
  /// core/report/study_report.h: writes <outDir>/report/; returns its wall time, s.
  double (*writeStudyReport)(const Study& study, const StudyResult& result, const std::string& outDir) = nullptr;
  /// core/report/sweep_plot.h.
  bool (*writeStrengthPlot)(const std::string& sweepTsv, const std::string& pngPath) = nullptr;
  /// core/report/sweep_plot.h: the feasibility thresholds per group.
  bool (*writeThresholdPlot)(const std::string& sweepTsv, const std::string& pngPath) = nullptr;
  /// core/report/motion_video.h.
  MotionVideoInfo (*renderMotionVideo)(const Model& model, const Motion& motion, const Table* forces,
                                       const MotionVideoSettings& settings) = nullptr;
  /// core/report/cycle_curves_plot.h.
  void (*writeCycleCurvesPlot)(const Table& curves, const std::string& gaitLabel, const std::string& referenceLabel,
                               const std::string& pngPath) = nullptr;
};

constexpr int kReportModuleVersion = 4;  // 2: MotionVideoSettings::geometryDir; 3: writeCycleCurvesPlot; 4: writeThresholdPlot

/// The report library's entry points, loaded on first use from the folder of
/// libgaitapp_core.so (then the loader's search path). Throws InternalError naming the
/// library and the loader's message when it cannot be loaded.
const ReportModule& reportModule();

}  // namespace gaitapp

/// The symbol the report library exports (core/report/report_module.cpp).
extern "C" const gaitapp::ReportModule* gaitapp_report_module();
