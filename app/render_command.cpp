// `gaitapp render`: the command line of core/report/motion_video.h.
#include <cstdio>
#include <filesystem>

#include <unistd.h>

#include "app/commands.h"
#include "app/options.h"
#include "core/dynamics/kinematics_input.h"
#include "core/common/interrupt.h"
#include "core/io/output_folder.h"
#include "core/io/table.h"
#include "core/report/report_module.h"

namespace gaitapp::app {

int runRender(Registry& registry, const std::vector<std::string>& args) {
  Options o("render", {{"model"}, {"motion"}, {"forces"}, {"out"}, {"width"}, {"height"}, {"fps"}, {"samples"}, {"geometry"}}, args);
  if (!o.positional().empty()) throw UsageError("render: unexpected argument '" + o.positional()[0] + "'");
  auto model = loadModel(o.require("model"), registry);
  KinematicsOptions k;
  k.coordinatesFile = o.require("motion");
  Motion m = readKinematics(*model, k);
  const int width = o.getInt("width", 1280), height = o.getInt("height", 720), fps = o.getInt("fps", 30);
  if (width < 64 || height < 64 || width % 2 || height % 2)
    throw UsageError("render: --width and --height must be even and >= 64");
  if (fps < 1 || fps > 120) throw UsageError("render: --fps must be in 1..120");
  Table forces;
  if (o.has("forces")) {
    forces = readStorage(o.require("forces"));
    requireTimeSeries(forces, 1, "--forces");
  }
  MotionVideoSettings vs;
  vs.out = o.require("out");
  vs.width = width;
  vs.height = height;
  vs.fps = fps;
  vs.samples = o.getInt("samples", 1);
  if (o.has("geometry")) {
    vs.geometryDir = o.require("geometry");
    if (!std::filesystem::is_directory(vs.geometryDir))
      throw UsageError("render: --geometry '" + vs.geometryDir + "' is not a folder");
  }
  // Progress rewritten in place on a terminal; plain lines in a log or a pipe.
  vs.progressInPlace = isatty(fileno(stderr)) != 0;
  // Ctrl-C / SIGTERM stop between frames: the temporary video is removed, exit 130 / 143.
  InterruptScope interrupts;
  removeStaleTemporaries(vs.out);  // a killed render's .<name>.tmp<pid>
  // The render library (GL, libav) is loaded for this command only.
  const MotionVideoInfo info = reportModule().renderMotionVideo(*model, m, o.has("forces") ? &forces : nullptr, vs);
  std::printf("wrote %s (%d frames, %dx%d, %d fps, %s)\n", vs.out.c_str(), info.frames, width, height, fps,
              info.encoder.c_str());
  return 0;
}

}  // namespace gaitapp::app
