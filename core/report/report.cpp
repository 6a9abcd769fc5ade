#include "core/report/report.h"

#include <chrono>
#include <filesystem>
#include <random>
#include <sstream>

#include "core/common/error.h"
#include "core/common/version.h"
#include "core/io/atomic_file.h"
#include "core/report/gait_figures.h"
#include "core/report/gait_series.h"

namespace fs = std::filesystem;

namespace gaitapp {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// Escapes text for HTML content and attribute values.
std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

// Escapes a relative path for an href (spaces and the HTML specials).
std::string href(const std::string& path) {
  std::string o;
  for (char c : path) o += c == ' ' ? std::string("%20") : std::string(1, c);
  return esc(o);
}

std::string randomSuffix() {
  static thread_local std::mt19937_64 rng(std::random_device{}());
  std::ostringstream s;
  s << std::hex << rng();
  return s.str();
}

// Removes a folder tree on scope exit unless released.
struct RemoveOnExit {
  std::string path;
  ~RemoveOnExit() {
    std::error_code ec;
    if (!path.empty()) fs::remove_all(path, ec);
  }
};

}  // namespace

std::string reportHtml(const ReportInput& in, const std::vector<std::array<std::string, 2>>& figures, bool svg,
                       const std::string& videoFile, const std::string& posterFile) {
  const bool both = in.pathological != nullptr;
  std::ostringstream h;
  const std::string title = in.studyName.empty() ? "Gait study" : in.studyName;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << esc(title)
    << " - gait report</title>\n<style>\n"
       "body{font-family:DejaVu Sans,Helvetica,Arial,sans-serif;max-width:1400px;margin:2em auto;padding:0 1em;"
       "color:#222}\ntable{border-collapse:collapse}td,th{padding:.3em .9em;border-bottom:1px solid #ccc;"
       "text-align:right}td:first-child,th:first-child{text-align:left}\nfigure{margin:1.5em 0}"
       "img,video{max-width:100%;height:auto}\n</style>\n</head>\n<body>\n";
  h << "<h1>" << esc(title) << "</h1>\n";
  if (both) {
    std::string names;
    for (const std::string& m : in.weakenedMuscles) names += (names.empty() ? "" : ", ") + m;
    h << "<p>Normal gait vs pathological gait" << (names.empty() ? "" : " with weakened " + esc(names)) << ".</p>\n";
  }
  // An infeasible result says so first (docs/study.md, "Feasibility").
  if (!in.infeasibility.empty()) {
    h << "<div class=\"infeasible\" style=\"border:2px solid #c0392b;padding:.5em 1em;color:#c0392b\">\n"
         "<strong>Status: infeasible</strong> - the muscles or the ground cannot supply this gait:\n<ul>\n";
    for (const std::string& line : in.infeasibility) h << "<li>" << esc(line) << "</li>\n";
    h << "</ul>\n</div>\n";
  }
  // Headline table.
  h << "<h2>Headline</h2>\n<table>\n<tr><th></th><th>normal</th>" << (both ? "<th>pathological</th>" : "")
    << "</tr>\n";
  for (const auto& r : in.headline)
    h << "<tr><td>" << esc(r[0]) << "</td><td>" << esc(r[1]) << "</td>" << (both ? "<td>" + esc(r[2]) + "</td>" : "")
      << "</tr>\n";
  h << "</table>\n";
  // Video, figures, data.
  h << "<h2>Video</h2>\n<video controls loop muted playsinline preload=\"metadata\" width=\"" << in.options.width
    << "\" poster=\"" << href(posterFile) << "\">\n<source src=\"" << href(videoFile)
    << "\" type=\"video/mp4\">\n<a href=\"" << href(videoFile) << "\">" << esc(videoFile) << "</a>\n</video>\n";
  h << "<h2>Plots</h2>\n";
  for (const auto& f : figures) {
    h << "<figure>\n<img src=\"" << href(f[0] + ".png") << "\" alt=\"" << esc(f[1]) << "\">\n<figcaption>" << esc(f[1]);
    if (svg) h << " (<a href=\"" << href(f[0] + ".svg") << "\">SVG</a>)";
    h << "</figcaption>\n</figure>\n";
  }
  if (!in.dataFiles.empty()) {
    h << "<h2>Data files</h2>\n<ul>\n";
    for (const std::string& d : in.dataFiles) {
      const std::string link = fs::path(d).is_absolute() ? d : "../" + d;
      h << "<li><a href=\"" << href(link) << "\">" << esc(d) << "</a></li>\n";
    }
    h << "</ul>\n";
  }
  h << "<p><small>Made by " << esc(versionLine()) << "</small></p>\n";
  h << "</body>\n</html>\n";
  return h.str();
}

ReportStats writeReport(const ReportInput& in, const std::string& outDir) {
  const auto tStart = Clock::now();
  validateGaitResult(in.normal, "normal gait");
  if (in.pathological) validateGaitResult(*in.pathological, "pathological gait");
  for (const std::string& m : in.weakenedMuscles)
    if (in.model.muscleIndex(m) < 0) throw InputError("report: weakened muscle '" + m + "' is not in the model");

  // Everything goes into a fresh sibling of <outDir>/report first.
  OutputDir out(outDir);
  const std::string finalDir = out.file("report");
  const std::string stage = out.file(".report.tmp" + randomSuffix());
  fs::create_directory(stage);
  RemoveOnExit cleanup{stage};
  auto file = [&](const std::string& name) { return (fs::path(stage) / name).string(); };
  ReportStats stats;

  // Figures: PNG (memcairo) and SVG (svgcairo).
  GaitPair gaits;
  gaits.normal = &in.normal;
  gaits.pathological = in.pathological;
  gaits.panels = in.panels;
  auto t0 = Clock::now();
  std::vector<std::array<std::string, 2>> captions;
  for (const ReportFigure& f : reportFigures(gaits, in.weakenedMuscles)) {
    writeFigurePng(file(f.stem + ".png"), f.figure, f.width, f.height, f.textScale);
    stats.files.push_back(f.stem + ".png");
    if (in.options.svg) {
      writeFigureSvg(file(f.stem + ".svg"), f.figure, f.width, f.height, f.textScale);
      stats.files.push_back(f.stem + ".svg");
    }
    captions.push_back({f.stem, f.caption});
  }
  stats.plotsMs = msSince(t0);

  // Video and its poster frame.
  GaitVideoText text{in.studyName, in.weakenedMuscles, in.headline};
  Image poster;
  stats.video = writeGaitVideo(file("gait.mp4"), in.model, gaits, text, in.options, &poster);
  stats.files.push_back("gait.mp4");
  writePng(file("poster.png"), poster);
  stats.files.push_back("poster.png");

  writeTextAtomically(file("index.html"), reportHtml(in, captions, in.options.svg, "gait.mp4", "poster.png"));
  stats.files.push_back("index.html");

  // Swap the finished folder in; an earlier report is removed only after that.
  std::error_code ec;
  std::string old;
  if (fs::exists(finalDir)) {
    old = out.file(".report.old" + randomSuffix());
    fs::rename(finalDir, old, ec);
    if (ec) throw InputError(SourceLoc{finalDir, 0, ""}, "cannot replace the earlier report: " + ec.message());
  }
  fs::rename(stage, finalDir, ec);
  if (ec) {
    std::error_code ignored;
    if (!old.empty()) fs::rename(old, finalDir, ignored);
    throw InputError(SourceLoc{finalDir, 0, ""}, "cannot move the report into place: " + ec.message());
  }
  cleanup.path = old;
  stats.totalMs = msSince(tStart);
  return stats;
}

}  // namespace gaitapp
