#include "core/render/fxaa.h"

#include <algorithm>
#include <cmath>

namespace gaitapp {

namespace {

// Bilinear sample of the bottom-up RGBA frame at top-down pixel coordinates (x, y)
// (pixel centres at integers), clamped to the frame, in 8-bit fixed point: c receives RGB
// in 0..255 x 65536 (the four pixels weighted by products of 8-bit fractions, exact).
inline void bilinear(const uint8_t* rgba, int w, int h, float x, float y, int c[3]) {
  const int xi = std::clamp(static_cast<int>(x * 256 + 0.5f), 0, (w - 1) * 256);
  const int yi = std::clamp(static_cast<int>(y * 256 + 0.5f), 0, (h - 1) * 256);
  const int x0 = xi >> 8, y0 = yi >> 8, fx = xi & 255, fy = yi & 255;
  const int dx = x0 + 1 < w ? 4 : 0;
  const uint8_t* p0 = rgba + (static_cast<size_t>(h - 1 - y0) * w + x0) * 4;
  const uint8_t* p1 = y0 + 1 < h ? p0 - static_cast<size_t>(w) * 4 : p0;
  const int w00 = (256 - fx) * (256 - fy), w01 = fx * (256 - fy), w10 = (256 - fx) * fy, w11 = fx * fy;
  for (int k = 0; k < 3; ++k) c[k] = p0[k] * w00 + p0[dx + k] * w01 + p1[k] * w10 + p1[dx + k] * w11;
}

// The FXAA blend of pixel (x, y), given its luma range [lo, hi] (0..255) and the lumas of
// its diagonal neighbours.
inline void blendPixel(const uint8_t* rgba, int w, int h, int x, int y, int lo, int hi, int nw, int ne, int sw, int se,
                uint8_t* out) {
  // Edge direction (perpendicular to the luma gradient), scaled so that its shorter
  // component is about one pixel, at most 8 pixels.
  const float fnw = nw / 255.0f, fne = ne / 255.0f, fsw = sw / 255.0f, fse = se / 255.0f;
  float dx = -((fnw + fne) - (fsw + fse)), dy = (fnw + fsw) - (fne + fse);
  const float reduce = std::max(0.03125f * (fnw + fne + fsw + fse), 1.0f / 128);
  const float scale = 1 / (std::min(std::abs(dx), std::abs(dy)) + reduce);
  dx = std::clamp(dx * scale, -8.0f, 8.0f);
  dy = std::clamp(dy * scale, -8.0f, 8.0f);
  // Two taps at 1/6, four adding 1/2; the four-tap result unless it leaves the local luma
  // range (it crossed another edge). Sums in 0..255 x 65536 per tap.
  int a1[3], a2[3], b1[3], b2[3];
  bilinear(rgba, w, h, x - dx / 6, y - dy / 6, a1);
  bilinear(rgba, w, h, x + dx / 6, y + dy / 6, a2);
  bilinear(rgba, w, h, x - dx / 2, y - dy / 2, b1);
  bilinear(rgba, w, h, x + dx / 2, y + dy / 2, b2);
  int a[3], b[3];
  for (int k = 0; k < 3; ++k) {
    a[k] = (a1[k] + a2[k] + (1 << 16)) >> 17;                  // mean of 2, 0..255
    b[k] = (a1[k] + a2[k] + b1[k] + b2[k] + (1 << 17)) >> 18;  // mean of 4
  }
  const int lb = (77 * b[0] + 150 * b[1] + 29 * b[2]) >> 8;
  const int* c = lb < lo || lb > hi ? a : b;
  for (int k = 0; k < 3; ++k) out[k] = static_cast<uint8_t>(c[k]);
}

}  // namespace

void fxaa(const uint8_t* rgba, const Viewport& rect, Image& out, FxaaWorkspace& work) {
  const int w = out.width, h = out.height;
  const int x0 = std::max(rect.x, 0), x1 = std::min(rect.x + rect.width, w);
  const int y0 = std::max(rect.y, 0), y1 = std::min(rect.y + rect.height, h);
  if (x0 >= x1 || y0 >= y1) return;
  // Luma and mark planes of the rectangle with a one-pixel border (edge pixels repeated).
  const int pw = x1 - x0 + 2, ph = y1 - y0 + 2;
  work.luma.resize(static_cast<size_t>(pw) * ph);
  work.mark.resize(work.luma.size());
  work.edge.resize(pw);
  for (int j = 0; j < ph; ++j) {
    const int y = std::clamp(y0 - 1 + j, 0, h - 1);
    const uint8_t* row = rgba + static_cast<size_t>(h - 1 - y) * w * 4;
    uint8_t* l = &work.luma[static_cast<size_t>(j) * pw];
    uint8_t* m = &work.mark[static_cast<size_t>(j) * pw];
    auto put = [&](int i, const uint8_t* s) {
      l[i] = static_cast<uint8_t>((77 * s[0] + 150 * s[1] + 29 * s[2]) >> 8);
      m[i] = s[3] != 0;
    };
    put(0, row + 4 * std::max(x0 - 1, 0));
    const uint8_t* s = row + 4 * x0;
    for (int i = 1; i + 1 < pw; ++i, s += 4) put(i, s);
    put(pw - 1, row + 4 * std::min(x1, w - 1));
  }
  for (int j = 1; j + 1 < ph; ++j) {
    const uint8_t *up = &work.luma[static_cast<size_t>(j - 1) * pw], *cur = up + pw, *dn = cur + pw;
    const uint8_t *mu = &work.mark[static_cast<size_t>(j - 1) * pw], *mc = mu + pw, *md = mc + pw;
    uint8_t* edge = work.edge.data();
    // Edge pixels of this row: marked, with a luma range over max(8, hi / 8) among the
    // pixel and its diagonal neighbours (branch-free, so that it vectorizes).
    for (int i = 1; i + 1 < pw; ++i) {
      const uint8_t lo = std::min({cur[i], up[i - 1], up[i + 1], dn[i - 1], dn[i + 1]});
      const uint8_t hi = std::max({cur[i], up[i - 1], up[i + 1], dn[i - 1], dn[i + 1]});
      const uint8_t any = mc[i] | mu[i - 1] | mu[i + 1] | md[i - 1] | md[i + 1];
      edge[i] = (static_cast<uint8_t>(hi - lo) >= std::max<uint8_t>(8, hi >> 3)) & any;
    }
    const int y = y0 - 1 + j;
    for (int i = 1; i + 1 < pw; ++i) {
      if (!edge[i]) continue;
      const uint8_t lo = std::min({cur[i], up[i - 1], up[i + 1], dn[i - 1], dn[i + 1]});
      const uint8_t hi = std::max({cur[i], up[i - 1], up[i + 1], dn[i - 1], dn[i + 1]});
      const int x = x0 - 1 + i;
      blendPixel(rgba, w, h, x, y, lo, hi, up[i - 1], up[i + 1], dn[i - 1], dn[i + 1], out.pixel(x, y));
    }
  }
}

}  // namespace gaitapp
