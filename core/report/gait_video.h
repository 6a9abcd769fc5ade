#pragma once
// The report's video: a title card, then the looped gait cycle(s) walking forward seen
// from the front and the side (normal | pathological side by side), muscles coloured by
// activation, ground forces, COG, ZMP, footprints, and a strip of PLplot panels (frontal
// angular momentum, force of the weakened muscle, trunk tilt) with moving time cursors.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/model/model.h"
#include "core/render/image.h"
#include "core/render/scene.h"
#include "core/report/gait_figures.h"
#include "core/report/report_options.h"

namespace gaitapp {

/// What the video shows besides the gaits.
struct GaitVideoText {
  std::string studyName;
  std::vector<std::string> weakMuscles;                // names of the weakened muscles
  std::vector<std::array<std::string, 3>> headline;    // label, normal, pathological
};

/// Where the time went, ms (totals over the video). Rendering and encoding run at the same
/// time (encodeMs is on the encoder's thread), so totalMs < the sum of the parts.
struct GaitVideoStats {
  int frames = 0, titleFrames = 0;
  double sceneMs = 0, renderMs = 0, composeMs = 0, encodeMs = 0, totalMs = 0;
  double waitMs = 0;         // time rendering waited for the encoder (a full frame queue)
  long triangles = 0;        // triangles of one walking frame (all views)
  int draws = 0;             // draw calls of one walking frame
  std::string encoder;
};

/// Where things are in a walking frame (pixels, top-left origin): the header line (study
/// name, time), the row of 3D views (per gait: frontal, then sagittal) and the plot strip.
struct GaitVideoLayout {
  int header = 0, viewTop = 0, viewHeight = 0, stripTop = 0, stripHeight = 0;
  std::vector<Viewport> views;  // 2 per gait
};
GaitVideoLayout gaitVideoLayout(int width, int height, int ngaits);

/// The video's frames one at a time: the title card, then the walk. Owns the renderer, the
/// text renderer and the plot strip (drawn by PLplot once). Usable alone to render without
/// encoding (benchmarks, tests).
class GaitVideoFrames {
 public:
  /// Throws InputError on bad options or gait results.
  GaitVideoFrames(const Model& model, const GaitPair& gaits, const GaitVideoText& text, const ReportOptions& options);
  ~GaitVideoFrames();
  GaitVideoFrames(const GaitVideoFrames&) = delete;
  GaitVideoFrames& operator=(const GaitVideoFrames&) = delete;

  int titleFrames() const;
  int walkFrames() const;
  int frames() const;        // titleFrames() + walkFrames()
  int posterFrame() const;   // the walking frame at one second (or the middle of a shorter walk)
  /// Draws frame f (0 <= f < frames()) into `out` (resized on first use only).
  void draw(int f, Image& out);
  /// Times so far (scene, render, compose) and the last walking frame's triangles and draws.
  const GaitVideoStats& stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Writes the MP4 to `path` (atomically, core/render/mp4_writer.h): frames are drawn on this
/// thread and encoded on another (core/render/frame_pipeline.h). If `poster` is given it
/// receives the poster frame. Throws InputError on bad options or gait results.
GaitVideoStats writeGaitVideo(const std::string& path, const Model& model, const GaitPair& gaits,
                              const GaitVideoText& text, const ReportOptions& options, Image* poster = nullptr);

}  // namespace gaitapp
