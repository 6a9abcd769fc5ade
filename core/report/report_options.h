#pragma once
// Knobs of the report (core/report/report.h): video size, rate, length, antialiasing and
// encoder speed. The defaults keep a whole report at about half a minute on a shared
// 2-core machine (docs/report.md has the timings).
#include <string>

namespace gaitapp {

struct ReportOptions {
  int width = 1280, height = 720;   // video frame, pixels (even)
  int fps = 24;                     // frames per second
  double seconds = 5;               // walking part of the video, s (the cycle loops)
  double titleSeconds = 1.5;        // title card before it, s
  int samples = 1;                  // MSAA samples of the 3D views (1 = none, 4 = 4x)
  bool fxaa = true;                 // FXAA post-pass on the 3D views (when samples = 1)
  std::string preset = "ultrafast";  // x264 preset (docs/report.md: speed vs file size)
  int crf = 23;                     // x264 constant rate factor
  int encoderThreads = 1;           // x264 threads (1: the frame pipeline's encoder thread alone; docs/report.md)
  std::string fontPath;             // TrueType font of the video text; "" = findDefaultFont()
  std::string forwardCoordinate = "pelvis_tx";  // advanced by the walking distance each cycle
  double fovy = 35;                 // vertical field of view of the views, deg
  double viewHeight = 2.3;          // m of the scene seen top to bottom at the subject
  bool svg = true;                  // also write each plot as SVG
};

}  // namespace gaitapp
