#pragma once
// Fast approximate antialiasing (after T. Lottes' FXAA) on the CPU, for the OSMesa
// renderer's frames: where a pixel and its four diagonal neighbours span a visible luma
// contrast, the pixel is replaced by a blend of samples along the edge (perpendicular to
// the luma gradient, up to 8 pixels away); flat pixels, most of a frame, are left as they
// are, so the cost is one luma pass plus the edge pixels. The renderer writes alpha 0 where
// a surface is antialiased by its own shader (the floor grid): a pixel whose neighbourhood
// is all alpha 0 is left alone too.
#include <cstdint>
#include <vector>

#include "core/render/image.h"
#include "core/render/scene.h"

namespace gaitapp {

/// Reused buffers of fxaa(): planes of the rectangle with a one-pixel border.
struct FxaaWorkspace {
  std::vector<uint8_t> luma;  // 0..255 (Rec. 601 weights)
  std::vector<uint8_t> mark;  // 1 where alpha != 0
  std::vector<uint8_t> edge;  // one row: 1 = the pixel is blended
};

/// Antialiases the pixels of `rect` (top-left origin) of `out`, reading the unfiltered
/// frame from `rgba` (width x height x 4 bytes, rows bottom-up as glReadPixels returns
/// them; out holds the same frame as RGB, top row first).
void fxaa(const uint8_t* rgba, const Viewport& rect, Image& out, FxaaWorkspace& work);

}  // namespace gaitapp
