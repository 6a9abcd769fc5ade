// The renderer's frame assembly: the frame background around views (one clear for views
// sharing a background, per-view clears otherwise, with and without MSAA), and thin muscle
// tubes drawn as ribbons as wide as the tube.
#include <cmath>
#include <cstdlib>

#include <gtest/gtest.h>

#include "core/render/osmesa_renderer.h"

namespace gaitapp {
namespace {

int distance(const uint8_t* p, const Rgba& c) {
  return std::abs(p[0] - static_cast<int>(std::lround(c.r * 255))) +
         std::abs(p[1] - static_cast<int>(std::lround(c.g * 255))) +
         std::abs(p[2] - static_cast<int>(std::lround(c.b * 255)));
}

TEST(OsmesaRenderer, FrameBackgroundSurroundsTheViews) {
  const Rgba frameBg{0.2f, 0.4f, 0.9f, 1};
  const Viewport left{10, 20, 80, 60}, right{100, 20, 90, 60};
  for (int samples : {1, 4})
    for (bool sameBackground : {true, false}) {
      RendererOptions o;
      o.samples = samples;
      o.frameBackground = frameBg;
      OsmesaRenderer renderer(200, 120, o);
      Scene a, b;
      if (!sameBackground) b.background = Rgba{0.1f, 0.8f, 0.2f, 1};
      Image img;
      for (int frame = 0; frame < 2; ++frame)  // the second frame reuses the read-back buffers
        renderer.render({{&a, a.camera, left}, {&b, b.camera, right}}, img);
      SCOPED_TRACE(::testing::Message() << "samples " << samples << ", same background " << sameBackground);
      // Inside each view its scene's background; the rows above and below, the margins
      // and the gap between the views: the frame background.
      EXPECT_LE(distance(img.pixel(50, 50), a.background), 3);
      EXPECT_LE(distance(img.pixel(150, 50), b.background), 3);
      for (auto [x, y] : {std::pair{5, 50}, {95, 50}, {195, 50}, {50, 5}, {150, 100}, {0, 0}, {199, 119}, {90, 20}})
        EXPECT_LE(distance(img.pixel(x, y), frameBg), 3) << x << ", " << y;
      EXPECT_LE(distance(img.pixel(10, 20), a.background), 3);   // first pixel of the left view
      EXPECT_LE(distance(img.pixel(189, 79), b.background), 3);  // last pixel of the right view
    }
}

// Pixels of row y whose colour is not the background.
int coveredInRow(const Image& img, int y, const Rgba& bg) {
  int n = 0;
  for (int x = 0; x < img.width; ++x) n += distance(img.pixel(x, y), bg) > 40;
  return n;
}

TEST(OsmesaRenderer, ThinTubesAreAsWideAsTheirOutline) {
  RendererOptions o;
  o.samples = 1;
  OsmesaRenderer renderer(160, 120, o);
  Scene scene;
  scene.camera.eye = Eigen::Vector3d(0, 1, 4);
  scene.camera.target = Eigen::Vector3d(0, 1, 0);
  // Pixels per metre at 4 m: half the viewport height over tan(fovy / 2), over the distance.
  const double pxPerM = 60 / std::tan(0.5 * scene.camera.fovy * M_PI / 180) / 4;
  for (double radiusPx : {1.5, 6.0}) {  // a ribbon (coarsest level), an instanced cylinder
    scene.clear();
    LineStrip l;
    l.points = {Eigen::Vector3d(0, 0.6, 0), Eigen::Vector3d(0, 1.4, 0)};
    l.radius = radiusPx / pxPerM;
    l.color = Rgba{0.8f, 0.1f, 0.1f, 1};
    scene.lines.push_back(l);
    Image img;
    renderer.render({{&scene, scene.camera, Viewport{0, 0, 160, 120}}}, img);
    // The thin one is a ribbon: 2 triangles (a 6-sided prism would be 12).
    if (radiusPx < 2) EXPECT_EQ(renderer.lastStats().triangles, 2);
    if (radiusPx > 2) EXPECT_GT(renderer.lastStats().triangles, 12);
    const int width = coveredInRow(img, 60, scene.background);
    EXPECT_NEAR(width, 2 * radiusPx, 1.01) << "radius " << radiusPx << " px";
    // Lit like the tube: the middle is the muscle's red, not black or the background.
    const uint8_t* mid = img.pixel(80, 60);
    EXPECT_GT(mid[0], 120);
    EXPECT_LT(mid[1], 80);
  }
}

}  // namespace
}  // namespace gaitapp
