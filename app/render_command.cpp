// `gaitapp render`: the command line of core/report/motion_video.h.
#include <cstdio>

#include "app/commands.h"
#include "app/options.h"
#include "core/dynamics/kinematics_input.h"
#include "core/io/table.h"
#include "core/report/report_module.h"

namespace gaitapp::app {

int runRender(Registry& registry, const std::vector<std::string>& args) {
  Options o("render", {{"model"}, {"motion"}, {"forces"}, {"out"}, {"width"}, {"height"}, {"fps"}, {"samples"}}, args);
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
  if (o.has("forces")) forces = readStorage(o.require("forces"));
  MotionVideoSettings vs;
  vs.out = o.require("out");
  vs.width = width;
  vs.height = height;
  vs.fps = fps;
  vs.samples = o.getInt("samples", 1);
  // The render library (GL, libav) is loaded for this command only.
  const MotionVideoInfo info = reportModule().renderMotionVideo(*model, m, o.has("forces") ? &forces : nullptr, vs);
  std::printf("wrote %s (%d frames, %dx%d, %d fps, %s)\n", vs.out.c_str(), info.frames, width, height, fps,
              info.encoder.c_str());
  return 0;
}

}  // namespace gaitapp::app
