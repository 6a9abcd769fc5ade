#pragma once
// RGB -> yuv420p for the MP4 encoder (core/render/mp4_writer.h): ITU-R BT.601 limited range
// (Y 16..235, Cb/Cr 16..240, what libswscale produces by default and what players assume
// for untagged H.264), chroma the mean of each 2 x 2 block. Integer arithmetic, written so
// that the compiler vectorizes it: about 4x cheaper than sws_scale's RGB24 path here.
#include <cstdint>

#include "core/render/image.h"

namespace gaitapp {

/// Planes of a yuv420p picture (not owned): y is width x height, u and v are
/// width/2 x height/2, each row `stride` bytes apart.
struct YuvPlanes {
  uint8_t* y = nullptr;
  uint8_t* u = nullptr;
  uint8_t* v = nullptr;
  int yStride = 0, uStride = 0, vStride = 0;  // bytes
};

/// Converts `rgb` (even width and height) into `out`.
void rgbToYuv420(const Image& rgb, const YuvPlanes& out);

}  // namespace gaitapp
