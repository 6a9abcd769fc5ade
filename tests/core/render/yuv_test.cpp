#include "core/render/yuv.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <gtest/gtest.h>

#include "core/render/mp4_writer.h"
#include "test_support.h"

namespace gaitapp {
namespace {

// A yuv420p picture with its own planes.
struct Yuv {
  int w, h;
  std::vector<uint8_t> y, u, v;
  Yuv(int w_, int h_) : w(w_), h(h_), y(w_ * h_), u(w_ * h_ / 4), v(w_ * h_ / 4) {}
  YuvPlanes planes() { return YuvPlanes{y.data(), u.data(), v.data(), w, w / 2, w / 2}; }
};

Image solid(int w, int h, uint8_t r, uint8_t g, uint8_t b) {
  Image img(w, h);
  for (int i = 0; i < w * h; ++i) img.rgb[3 * i] = r, img.rgb[3 * i + 1] = g, img.rgb[3 * i + 2] = b;
  return img;
}

// Rec. ITU-R BT.601 in 8-bit studio range: the published Y'CbCr of white, black and the primaries.
TEST(RgbToYuv420, PrimariesGiveTheBt601StudioRangeValues) {
  struct Case {
    uint8_t r, g, b;
    int y, cb, cr;
  };
  for (const Case& c : {Case{255, 255, 255, 235, 128, 128}, Case{0, 0, 0, 16, 128, 128}, Case{255, 0, 0, 81, 90, 240},
                        Case{0, 255, 0, 145, 54, 34}, Case{0, 0, 255, 41, 240, 110}}) {
    Yuv out(4, 2);
    rgbToYuv420(solid(4, 2, c.r, c.g, c.b), out.planes());
    for (uint8_t y : out.y) EXPECT_NEAR(y, c.y, 1) << int(c.r) << " " << int(c.g) << " " << int(c.b);
    for (uint8_t u : out.u) EXPECT_NEAR(u, c.cb, 1);
    for (uint8_t v : out.v) EXPECT_NEAR(v, c.cr, 1);
  }
}

// Chroma is that of the mean colour of each 2 x 2 block; luma stays per pixel.
TEST(RgbToYuv420, ChromaIsTheBlockMean) {
  Image img = solid(2, 2, 255, 255, 255);
  img.pixel(1, 1)[0] = img.pixel(1, 1)[1] = img.pixel(1, 1)[2] = 0;  // one black pixel of four
  Image mean = solid(2, 2, 191, 191, 191);                          // (3 * 255 + 0 + 2) / 4
  Yuv a(2, 2), b(2, 2);
  rgbToYuv420(img, a.planes());
  rgbToYuv420(mean, b.planes());
  EXPECT_EQ(a.y[0], 235);
  EXPECT_EQ(a.y[3], 16);
  EXPECT_EQ(a.u[0], b.u[0]);
  EXPECT_EQ(a.v[0], b.v[0]);
}

// End to end through lossless x264 (crf 0) and libswscale's yuv420p -> RGB of the decoder:
// frames of 2 x 2 blocks of pseudo-random colours come back to within the studio range's
// quantization.
TEST(RgbToYuv420, LosslessRoundTripThroughTheDecoderIsWithinQuantization) {
  const int w = 64, h = 48;
  Image img(w, h);
  std::srand(7);
  for (int by = 0; by < h; by += 2)
    for (int bx = 0; bx < w; bx += 2) {
      const uint8_t c[3] = {static_cast<uint8_t>(std::rand() % 256), static_cast<uint8_t>(std::rand() % 256),
                            static_cast<uint8_t>(std::rand() % 256)};
      for (int k = 0; k < 4; ++k) std::copy(c, c + 3, img.pixel(bx + k % 2, by + k / 2));
    }
  const std::string path = test::tempDir("yuv") + "/lossless.mp4";
  VideoOptions o;
  o.crf = 0;
  o.preset = "ultrafast";
  Mp4Writer writer(path, w, h, o);
  writer.addFrame(img);
  writer.finish();
  const Image back = decodeVideoFrames(path, {0})[0];
  int worst = 0;
  double sum = 0;
  for (size_t i = 0; i < img.rgb.size(); ++i) {
    const int d = std::abs(int(img.rgb[i]) - back.rgb[i]);
    worst = std::max(worst, d);
    sum += d;
  }
  std::printf("[yuv] lossless round trip: max |dRGB| %d, mean %.2f\n", worst, sum / img.rgb.size());
  EXPECT_LE(worst, 4);
}

}  // namespace
}  // namespace gaitapp
