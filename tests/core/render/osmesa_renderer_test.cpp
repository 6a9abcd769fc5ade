#include "core/render/osmesa_renderer.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "core/render/text.h"
#include "render_fixture.h"

namespace gaitapp {
namespace {

int colorDistance(const uint8_t* p, const Rgba& c) {
  return std::abs(p[0] - static_cast<int>(c.r * 255 + 0.5f)) + std::abs(p[1] - static_cast<int>(c.g * 255 + 0.5f)) +
         std::abs(p[2] - static_cast<int>(c.b * 255 + 0.5f));
}

// The bundled model at the default pose.
Scene defaultPoseScene() {
  const Model& model = test::bundledModel();
  ModelData data(model);
  setCoordinates(model, data, model.defaultCoordinates());
  Scene scene;
  buildScene(model, data, Eigen::VectorXd::Constant(model.nmuscle(), 0.3), SceneOverlay{}, SceneOptions{}, scene);
  return scene;
}

Eigen::Vector3d pelvisCom() {
  const Model& model = test::bundledModel();
  ModelData data(model);
  setCoordinates(model, data, model.defaultCoordinates());
  const int pi = model.bodyIndex("pelvis");
  const SimTK::Vec3 p = model.matter().getMobilizedBody(model.bodies()[pi].mobod).getBodyTransform(data.state).p();
  return Eigen::Vector3d(p[0], p[1], p[2]) + model.bodies()[pi].massCenter;
}

TEST(OsmesaRenderer, DefaultPoseIsDrawnWhereThePelvisProjects) {
  OsmesaRenderer renderer(640, 360);
  EXPECT_NE(renderer.glVersion().find("Core Profile"), std::string::npos) << renderer.glVersion();
  Scene scene = defaultPoseScene();
  scene.camera = frontalCamera(Eigen::Vector3d(0, 0.9, 0), 3.2);
  const Image img = renderer.render(scene);
  ASSERT_EQ(img.width, 640);
  ASSERT_EQ(img.height, 360);
  const Viewport vp{0, 0, 640, 360};
  // Pelvis COM pixel shows the body, not the background; a point above the shoulder and
  // beside the head is background.
  const auto pelvis = projectToPixel(scene.camera, vp, pelvisCom());
  ASSERT_TRUE(pelvis);
  EXPECT_GT(colorDistance(img.pixel(int(pelvis->x()), int(pelvis->y())), scene.background), 30);
  const auto sky = projectToPixel(scene.camera, vp, Eigen::Vector3d(0, 1.8, 0.45));
  ASSERT_TRUE(sky && sky->y() >= 0 && sky->x() < 640);
  EXPECT_LE(colorDistance(img.pixel(int(sky->x()), int(sky->y())), scene.background), 3);
  // Not blank: the body's pixels (above the floor's horizon) are a few percent of the frame.
  int body = 0;
  const int horizon = static_cast<int>(projectToPixel(scene.camera, vp, Eigen::Vector3d(-50, 0, 0))->y());
  for (int y = 0; y < horizon; ++y)
    for (int x = 0; x < img.width; ++x) body += colorDistance(img.pixel(x, y), scene.background) > 30;
  EXPECT_GT(body, img.width * img.height / 50);
}

TEST(OsmesaRenderer, TwoViewportsShowDifferentViews) {
  OsmesaRenderer renderer(640, 360);
  const Scene scene = defaultPoseScene();
  const Eigen::Vector3d target(0, 0.9, 0);
  Image img;
  renderer.render({{&scene, frontalCamera(target, 3.2), Viewport{0, 0, 320, 360}},
                   {&scene, sagittalCamera(target, 3.2), Viewport{320, 0, 320, 360}}},
                  img);
  // Both halves show the body, and they differ.
  long diff = 0;
  int leftBody = 0, rightBody = 0;
  for (int y = 0; y < 360; ++y)
    for (int x = 0; x < 320; ++x) {
      const uint8_t *l = img.pixel(x, y), *r = img.pixel(x + 320, y);
      diff += std::abs(l[0] - r[0]) + std::abs(l[1] - r[1]) + std::abs(l[2] - r[2]);
      if (y < 150) {
        leftBody += colorDistance(l, scene.background) > 30;
        rightBody += colorDistance(r, scene.background) > 30;
      }
    }
  EXPECT_GT(diff / (320.0 * 360), 2.0);
  EXPECT_GT(leftBody, 500);
  EXPECT_GT(rightBody, 500);
}

TEST(OsmesaRenderer, MultisamplingGivesIntermediateEdgeValues) {
  // A slanted dark quad on the light background: with MSAA its edge pixels take values
  // between the two; without, (almost) none do.
  Scene scene;
  Quad q;
  q.center = Eigen::Vector3d(0, 1, 0);
  q.halfU = Eigen::Vector3d(0, 0.5, 0.2);
  q.halfV = Eigen::Vector3d(0, -0.2, 0.5);
  q.color = Rgba{0.1f, 0.1f, 0.1f, 1};
  scene.quads.push_back(q);
  scene.camera = frontalCamera(Eigen::Vector3d(0, 1, 0), 3);
  auto intermediate = [&](int samples) {
    RendererOptions o;
    o.samples = samples;
    OsmesaRenderer r(200, 150, o);
    const Image img = r.render(scene);
    int n = 0, dark = 0;
    for (size_t i = 0; i < img.rgb.size(); i += 3) {
      n += img.rgb[i + 1] > 80 && img.rgb[i + 1] < 200;
      dark += img.rgb[i + 1] <= 80;
    }
    EXPECT_GT(dark, 2000);
    return std::pair{n, r.samples()};
  };
  const auto [aa, s4] = intermediate(4);
  const auto [noAa, s1] = intermediate(1);
  std::printf("[render] edge pixels with intermediate values: %d with %d samples, %d with %d\n", aa, s4, noAa, s1);
  EXPECT_EQ(s4, 4);
  EXPECT_EQ(s1, 1);
  EXPECT_GT(aa, 200);
  EXPECT_LT(noAa, aa / 10);
}

// A slanted dark quad drawn with and without FXAA: FXAA gives the edge intermediate values,
// changes nothing away from the edge, and leaves the shader-antialiased floor grid alone.
TEST(OsmesaRenderer, FxaaSmoothsEdgesOnly) {
  Scene scene;
  Quad q;
  q.center = Eigen::Vector3d(0, 1, 0);
  q.halfU = Eigen::Vector3d(0, 0.5, 0.2);
  q.halfV = Eigen::Vector3d(0, -0.2, 0.5);
  q.color = Rgba{0.1f, 0.1f, 0.1f, 1};
  scene.quads.push_back(q);
  scene.camera = frontalCamera(Eigen::Vector3d(0, 1, 0), 3);
  auto draw = [&](const Scene& s, bool fxaa) {
    RendererOptions o;
    o.samples = 1;
    o.fxaa = fxaa;
    OsmesaRenderer r(200, 150, o);
    EXPECT_EQ(r.fxaa(), fxaa);
    return r.render(s);
  };
  const Image plain = draw(scene, false), smooth = draw(scene, true);
  int intermediatePlain = 0, intermediateSmooth = 0, changed = 0, changedFarFromEdge = 0;
  for (int y = 1; y + 1 < 150; ++y)
    for (int x = 1; x + 1 < 200; ++x) {
      const int g = plain.pixel(x, y)[1];
      intermediatePlain += g > 80 && g < 200;
      const int s = smooth.pixel(x, y)[1];
      intermediateSmooth += s > 80 && s < 200;
      const bool differs = std::abs(s - g) > 2;
      changed += differs;
      // Far from the edge: the 5x5 neighbourhood in the plain frame is uniform.
      bool uniform = x >= 2 && y >= 2 && x + 2 < 200 && y + 2 < 150;
      for (int dy = -2; uniform && dy <= 2; ++dy)
        for (int dx = -2; uniform && dx <= 2; ++dx) uniform = plain.pixel(x + dx, y + dy)[1] == g;
      changedFarFromEdge += differs && uniform;
    }
  std::printf("[render] FXAA: %d intermediate edge pixels (%d without), %d pixels changed\n", intermediateSmooth,
              intermediatePlain, changed);
  EXPECT_GT(intermediateSmooth, 150);
  EXPECT_LT(intermediatePlain, intermediateSmooth / 10);
  EXPECT_GT(changed, 150);
  EXPECT_EQ(changedFarFromEdge, 0);
  // A floor with grid lines only: FXAA changes no pixel.
  Scene floor;
  Quad f;
  f.center = Eigen::Vector3d(0, 0, 0);
  f.halfU = Eigen::Vector3d(20, 0, 0);
  f.halfV = Eigen::Vector3d(0, 0, 20);
  f.gridSpacing = 0.5;
  f.color = Rgba{0.86f, 0.87f, 0.89f, 1};
  f.gridColor = Rgba{0.3f, 0.3f, 0.3f, 1};
  floor.quads.push_back(f);
  floor.camera.eye = Eigen::Vector3d(3, 2, 0);  // looking down: the floor fills the frame
  floor.camera.target = Eigen::Vector3d::Zero();
  const Image a = draw(floor, false), b = draw(floor, true);
  int gridPixels = 0;
  for (size_t i = 1; i < a.rgb.size(); i += 3) gridPixels += a.rgb[i] < 180;
  EXPECT_GT(gridPixels, 300);
  EXPECT_EQ(a.rgb, b.rgb);
}

// The floor's grid program lights the plane per vertex; the surface program (no grid) per
// fragment: between the grid lines both give the same colours.
TEST(OsmesaRenderer, GridFloorIsLitLikeAPlainSurface) {
  Scene scene;
  Quad f;
  f.halfU = Eigen::Vector3d(6, 0, 0);
  f.halfV = Eigen::Vector3d(0, 0, 6);
  f.color = Rgba{0.8f, 0.6f, 0.4f, 1};
  f.gridColor = Rgba{0.1f, 0.1f, 0.3f, 1};
  scene.camera.eye = Eigen::Vector3d(2.5, 1.6, 3);  // oblique, looking down: the floor fills the frame
  scene.camera.target = Eigen::Vector3d(0, 0, 0);
  RendererOptions o;
  o.samples = 1;
  OsmesaRenderer r(240, 160, o);
  f.gridSpacing = 0;
  scene.quads = {f};
  const Image plain = r.render(scene);
  f.gridSpacing = 0.5;
  scene.quads = {f};
  const Image grid = r.render(scene);
  int same = 0, line = 0, floor = 0;
  for (int y = 0; y < 160; ++y)
    for (int x = 0; x < 240; ++x) {
      const uint8_t *p = plain.pixel(x, y), *g = grid.pixel(x, y);
      if (colorDistance(p, scene.background) < 10) continue;
      ++floor;
      const int d = std::abs(p[0] - g[0]) + std::abs(p[1] - g[1]) + std::abs(p[2] - g[2]);
      same += d <= 3;
      line += g[0] + 60 < p[0];  // towards the dark grid colour
    }
  std::printf("[render] grid floor: %d floor pixels, %d as the plain surface, %d on lines\n", floor, same, line);
  EXPECT_GT(floor, 240 * 160 * 3 / 4);
  EXPECT_GT(same, floor / 2);
  EXPECT_GT(line, floor / 20);
  EXPECT_GT(same + line, floor * 8 / 10);
}

TEST(OsmesaRenderer, FullHdTwoViewFrameTimingAndPng) {
  // 1280x720, frontal + sagittal, a mid-swing pose with titles; saved as PNG (set
  // GAITAPP_KEEP_PNG=<file> to keep a copy for humans).
  const Model& model = test::bundledModel();
  ModelData data(model);
  setCoordinates(model, data, test::syntheticPose(model, 0.2));
  Eigen::VectorXd act(model.nmuscle());
  for (int m = 0; m < model.nmuscle(); ++m) act[m] = 0.5 + 0.5 * std::sin(0.37 * m);
  SceneOverlay overlay;
  const Eigen::Vector3d cog = centerOfMass(model, data);
  overlay.forces.push_back({Eigen::Vector3d(cog.x() + 0.05, 0, 0.09), Eigen::Vector3d(60, 730, -20)});
  overlay.zmp = Eigen::Vector3d(cog.x() + 0.04, 0, 0.07);
  overlay.footprints.push_back({Eigen::Vector3d(cog.x() + 0.08, 0, 0.09), 0, 0.26, 0.1, true});
  overlay.footprints.push_back({Eigen::Vector3d(cog.x() - 0.5, 0, -0.09), 0, 0.26, 0.1, false});
  Scene scene;
  buildScene(model, data, act, overlay, SceneOptions{}, scene);
  const Eigen::Vector3d target(cog.x(), 0.85, 0);

  const auto t0 = std::chrono::steady_clock::now();
  OsmesaRenderer renderer(1280, 720);
  const auto t1 = std::chrono::steady_clock::now();
  Image img;
  const int n = 3;
  for (int i = 0; i < n; ++i)
    renderer.render({{&scene, frontalCamera(target, 3.4), Viewport{0, 0, 640, 720}},
                     {&scene, sagittalCamera(target, 3.4), Viewport{640, 0, 640, 720}}},
                    img);
  const auto t2 = std::chrono::steady_clock::now();
  TextRenderer text;
  text.draw(img, 24, 44, "Frontal", 28, Rgba{0.1f, 0.1f, 0.1f, 1});
  text.draw(img, 664, 44, "Sagittal", 28, Rgba{0.1f, 0.1f, 0.1f, 1});
  text.draw(img, 24, 700, "t = 0.20 s   komura2004_29dof86", 20, Rgba{0.2f, 0.2f, 0.2f, 1});
  const double ms = std::chrono::duration<double, std::milli>(t2 - t1).count() / n;
  std::printf("[render] context+FBO %.1f ms, 1280x720 two-view frame %.1f ms (%zu capsules, %zu tubes), %s\n",
              std::chrono::duration<double, std::milli>(t1 - t0).count(), ms, scene.capsules.size(),
              scene.lines.size(), renderer.glVersion().c_str());

  const std::string png = test::tempDir("render") + "/frame.png";
  writePng(png, img);
  std::ifstream in(png, std::ios::binary);
  char sig[8] = {0};
  in.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
  if (const char* keep = std::getenv("GAITAPP_KEEP_PNG")) writePng(keep, img);
  EXPECT_LT(ms, 5000);
}

}  // namespace
}  // namespace gaitapp
