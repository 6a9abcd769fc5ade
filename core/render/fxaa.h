#pragma once
// Fast approximate antialiasing (after T. Lottes' FXAA) on the CPU, for the OSMesa
// renderer's frames: where a pixel and its four diagonal neighbours span a visible luma
// contrast, the pixel is replaced by a blend of samples along the edge (perpendicular to
// the luma gradient, up to 8 pixels away); flat pixels, most of a frame, are left as they
// are, so the cost is one luma pass plus the edge pixels.
#include <cstdint>
#include <vector>

#include "core/render/image.h"
#include "core/render/scene.h"

namespace gaitapp {

/// Antialiases the pixels of `rect` (top-left origin) of `out`, reading the unfiltered
/// frame from `rgba` (width x height x 4 bytes, rows bottom-up as glReadPixels returns
/// them; out holds the same frame as RGB, top row first). `luma` is a reused workspace.
void fxaa(const uint8_t* rgba, const Viewport& rect, Image& out, std::vector<uint8_t>& luma);

}  // namespace gaitapp
