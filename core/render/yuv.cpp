#include "core/render/yuv.h"

#include "core/common/error.h"

namespace gaitapp {

namespace {

// BT.601 limited range in 8-bit fixed point (coefficients x 256, rounded).
inline uint8_t lumaOf(int r, int g, int b) { return static_cast<uint8_t>(((66 * r + 129 * g + 25 * b + 128) >> 8) + 16); }
inline uint8_t cbOf(int r, int g, int b) { return static_cast<uint8_t>(((-38 * r - 74 * g + 112 * b + 128) >> 8) + 128); }
inline uint8_t crOf(int r, int g, int b) { return static_cast<uint8_t>(((112 * r - 94 * g - 18 * b + 128) >> 8) + 128); }

}  // namespace

void rgbToYuv420(const Image& rgb, const YuvPlanes& out) {
  const int w = rgb.width, h = rgb.height;
  GAITAPP_DEMAND(w % 2 == 0 && h % 2 == 0, "rgbToYuv420: width and height must be even");
  for (int y = 0; y < h; y += 2) {
    const uint8_t* __restrict a = rgb.pixel(0, y);
    const uint8_t* __restrict b = rgb.pixel(0, y + 1);
    uint8_t* __restrict ya = out.y + static_cast<size_t>(y) * out.yStride;
    uint8_t* __restrict yb = ya + out.yStride;
    uint8_t* __restrict u = out.u + static_cast<size_t>(y / 2) * out.uStride;
    uint8_t* __restrict v = out.v + static_cast<size_t>(y / 2) * out.vStride;
    // Luma of both rows.
    for (int x = 0; x < w; ++x) {
      ya[x] = lumaOf(a[3 * x], a[3 * x + 1], a[3 * x + 2]);
      yb[x] = lumaOf(b[3 * x], b[3 * x + 1], b[3 * x + 2]);
    }
    // Chroma of the mean colour of each 2 x 2 block (rounded).
    for (int x = 0; x < w / 2; ++x) {
      const uint8_t* p = a + 6 * x;
      const uint8_t* q = b + 6 * x;
      const int r = (p[0] + p[3] + q[0] + q[3] + 2) >> 2;
      const int g = (p[1] + p[4] + q[1] + q[4] + 2) >> 2;
      const int bl = (p[2] + p[5] + q[2] + q[5] + 2) >> 2;
      u[x] = cbOf(r, g, bl);
      v[x] = crOf(r, g, bl);
    }
  }
}

}  // namespace gaitapp
