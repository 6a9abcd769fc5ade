#pragma once
// The report stage (issue 7): from the normal and the pathological GaitResult, write
// <outDir>/report/ with
//   gait.mp4     title card + looped walk, front and side views of both gaits, plot strip
//   poster.png   one walking frame of the video (its poster image)
//   <figure>.png / .svg  the paper's Figs. 4, 5a, 6, 7 and the trunk tilt (PLplot)
//   index.html   headline table, the video, the figures, links to the data files.
// The folder is assembled in a temporary sibling and renamed into place at the end, so an
// error leaves no partial report (and an earlier report untouched).
#include <array>
#include <string>
#include <vector>

#include "core/gait/gait_result.h"
#include "core/model/model.h"
#include "core/report/gait_video.h"
#include "core/report/report_options.h"

namespace gaitapp {

struct ReportInput {
  ReportInput(const Model& model, const GaitResult& normal, const GaitResult* pathological = nullptr)
      : model(model), normal(normal), pathological(pathological) {}

  std::string studyName;
  const Model& model;                       // the model the gaits were computed with
  const GaitResult& normal;
  const GaitResult* pathological;           // null: the normal gait alone
  std::vector<std::string> weakenedMuscles; // muscle names (video panel, title, index.html)
  std::vector<MusclePanel> panels;          // the support-leg figure's groups (empty: found from the model's names)
  /// Headline rows: label, normal value, pathological value (already formatted).
  std::vector<std::array<std::string, 3>> headline;
  /// Why the reported gait is infeasible, one line per limit it exceeds (empty: feasible).
  std::vector<std::string> infeasibility;
  /// Data files to link from index.html, relative to outDir (e.g. "normal/so_forces.sto").
  std::vector<std::string> dataFiles;
  ReportOptions options;
};

/// What was written and how long it took.
struct ReportStats {
  std::vector<std::string> files;  // written, relative to <outDir>/report
  GaitVideoStats video;
  double plotsMs = 0, totalMs = 0;
};

/// Writes <outDir>/report/ (see the top of this file). outDir is created if missing.
/// Throws InputError (bad sizes in a GaitResult, unknown muscles or coordinates, bad
/// options, unwritable folder); nothing of the new report remains after a throw.
ReportStats writeReport(const ReportInput& input, const std::string& outDir);

/// index.html of a report (exposed for tests): `figures` are file stems with captions
/// ({stem, caption}), each with a .png and (if `svg`) a .svg beside it.
std::string reportHtml(const ReportInput& input, const std::vector<std::array<std::string, 2>>& figures, bool svg,
                       const std::string& videoFile, const std::string& posterFile);

}  // namespace gaitapp
