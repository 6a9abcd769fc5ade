#pragma once
// A report small enough for a unit test: 320 x 180, 8 fps, 0.5 s title + 1 s walk (12 frames).
#include "core/report/report_options.h"

namespace gaitapp::test {

inline ReportOptions smallReportOptions() {
  ReportOptions o;
  o.width = 320;
  o.height = 180;
  o.fps = 8;
  o.seconds = 1;
  o.titleSeconds = 0.5;
  o.preset = "ultrafast";
  return o;
}

}  // namespace gaitapp::test
