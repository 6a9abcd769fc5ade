#pragma once
// `gaitapp render`: an offscreen MP4 of any motion (e.g. an OpenSim user's .mot) on a model,
// frontal and sagittal views side by side, muscles coloured by force / F0 when forces are
// given; bones as the model's meshes when a geometry folder is given. Progress on stderr.
#include <string>

#include "core/dynamics/motion.h"
#include "core/io/table.h"
#include "core/model/model.h"

namespace gaitapp {

struct MotionVideoSettings {
  std::string out;    // the .mp4 written
  int width = 1280, height = 720;  // pixels, even, >= 64
  int fps = 30;
  int samples = 1;    // 1: FXAA; 4: 4x MSAA
  std::string geometryDir;  // the model's .vtp bone meshes; "" = analytic bone shapes
  bool progressInPlace = true;  // one progress line rewritten with \r (a terminal), else a
                                // plain line per tenth of the frames (a log, a pipe)
};

struct MotionVideoInfo {
  int frames = 0;
  std::string encoder;
};

/// Renders the motion; `forces` (optional) holds muscle forces by muscle name (N).
MotionVideoInfo renderMotionVideo(const Model& model, const Motion& motion, const Table* forces,
                                  const MotionVideoSettings& settings);

}  // namespace gaitapp
