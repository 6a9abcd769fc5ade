#include "core/render/fxaa.h"

#include <algorithm>
#include <cmath>

namespace gaitapp {

namespace {

// Bilinear sample of the bottom-up RGBA frame at top-down pixel coordinates (x, y)
// (pixel centres at integers), clamped to the frame; c receives RGB in 0..255.
void bilinear(const uint8_t* rgba, int w, int h, float x, float y, float c[3]) {
  x = std::clamp(x, 0.0f, static_cast<float>(w - 1));
  y = std::clamp(y, 0.0f, static_cast<float>(h - 1));
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const int x1 = std::min(x0 + 1, w - 1), y1 = std::min(y0 + 1, h - 1);
  const float fx = x - x0, fy = y - y0;
  const uint8_t* p00 = rgba + (static_cast<size_t>(h - 1 - y0) * w + x0) * 4;
  const uint8_t* p10 = rgba + (static_cast<size_t>(h - 1 - y0) * w + x1) * 4;
  const uint8_t* p01 = rgba + (static_cast<size_t>(h - 1 - y1) * w + x0) * 4;
  const uint8_t* p11 = rgba + (static_cast<size_t>(h - 1 - y1) * w + x1) * 4;
  for (int k = 0; k < 3; ++k)
    c[k] = (1 - fy) * ((1 - fx) * p00[k] + fx * p10[k]) + fy * ((1 - fx) * p01[k] + fx * p11[k]);
}

// Luma in 0..1 with the weights of the 8-bit luma plane.
float luma(const float c[3]) { return (77 * c[0] + 150 * c[1] + 29 * c[2]) / (256.0f * 255); }

}  // namespace

void fxaa(const uint8_t* rgba, const Viewport& rect, Image& out, std::vector<uint8_t>& lumaPlane) {
  const int w = out.width, h = out.height;
  // The rectangle and a one-pixel border, clamped to the frame.
  const int x0 = std::max(rect.x, 0), x1 = std::min(rect.x + rect.width, w);
  const int y0 = std::max(rect.y, 0), y1 = std::min(rect.y + rect.height, h);
  if (x0 >= x1 || y0 >= y1) return;
  const int bx0 = std::max(x0 - 1, 0), bx1 = std::min(x1 + 1, w), by0 = std::max(y0 - 1, 0), by1 = std::min(y1 + 1, h);
  const int lw = bx1 - bx0;
  // Luma plane of the bordered rectangle, top-down, 0..255 (Rec. 601 weights).
  lumaPlane.resize(static_cast<size_t>(lw) * (by1 - by0));
  for (int y = by0; y < by1; ++y) {
    const uint8_t* s = rgba + (static_cast<size_t>(h - 1 - y) * w + bx0) * 4;
    uint8_t* l = &lumaPlane[static_cast<size_t>(y - by0) * lw];
    for (int x = 0; x < lw; ++x, s += 4) l[x] = static_cast<uint8_t>((77 * s[0] + 150 * s[1] + 29 * s[2]) >> 8);
  }
  auto L = [&](int x, int y) {
    x = std::clamp(x, bx0, bx1 - 1);
    y = std::clamp(y, by0, by1 - 1);
    return lumaPlane[static_cast<size_t>(y - by0) * lw + (x - bx0)];
  };
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      // Local contrast of the pixel and its diagonal neighbours; flat pixels stay.
      const int m = L(x, y), nw = L(x - 1, y - 1), ne = L(x + 1, y - 1), sw = L(x - 1, y + 1), se = L(x + 1, y + 1);
      const int lo = std::min({m, nw, ne, sw, se}), hi = std::max({m, nw, ne, sw, se});
      if (hi - lo < std::max(8, hi / 8)) continue;
      // Edge direction (perpendicular to the luma gradient), scaled so that its shorter
      // component is about one pixel, at most 8 pixels.
      const float fnw = nw / 255.0f, fne = ne / 255.0f, fsw = sw / 255.0f, fse = se / 255.0f;
      float dx = -((fnw + fne) - (fsw + fse)), dy = (fnw + fsw) - (fne + fse);
      const float reduce = std::max(0.03125f * (fnw + fne + fsw + fse), 1.0f / 128);
      const float scale = 1 / (std::min(std::abs(dx), std::abs(dy)) + reduce);
      dx = std::clamp(dx * scale, -8.0f, 8.0f);
      dy = std::clamp(dy * scale, -8.0f, 8.0f);
      // Two taps at 1/6, four taps adding 1/2; the four-tap result unless it leaves the
      // local luma range (it crossed another edge).
      float a1[3], a2[3], b1[3], b2[3], a[3], b[3];
      bilinear(rgba, w, h, x - dx / 6, y - dy / 6, a1);
      bilinear(rgba, w, h, x + dx / 6, y + dy / 6, a2);
      bilinear(rgba, w, h, x - dx / 2, y - dy / 2, b1);
      bilinear(rgba, w, h, x + dx / 2, y + dy / 2, b2);
      for (int k = 0; k < 3; ++k) {
        a[k] = 0.5f * (a1[k] + a2[k]);
        b[k] = 0.5f * a[k] + 0.25f * (b1[k] + b2[k]);
      }
      const float lb = luma(b);
      const float* c = lb < lo / 255.0f || lb > hi / 255.0f ? a : b;
      uint8_t* d = out.pixel(x, y);
      for (int k = 0; k < 3; ++k) d[k] = static_cast<uint8_t>(std::lround(std::clamp(c[k], 0.0f, 255.0f)));
    }
}

}  // namespace gaitapp
