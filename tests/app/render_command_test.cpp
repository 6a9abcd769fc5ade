// `gaitapp render`: any motion file to an H.264 MP4 (the bundled model with a small
// self-made motion; an OpenSim user's ik.mot on gait2392 when ../shared is present).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "core/render/mp4_writer.h"
#include "test_support.h"

namespace gaitapp {
namespace {

namespace fs = std::filesystem;

TEST(RenderCommand, SelfMadeMotionBecomesH264Video) {
  std::string dir = test::tempDir("render");
  {
    // 0.5 s of a knee and hip swing on the bundled model, radians, 11 samples.
    std::ofstream m(dir + "/swing.mot");
    m << "Coordinates\nversion=1\nnRows=11\nnColumns=4\ninDegrees=no\nendheader\n"
         "time\tpelvis_ty\thip_flexion_r\tknee_angle_r\n";
    for (int i = 0; i <= 10; ++i) {
      double t = 0.05 * i;
      m << t << '\t' << 0.95 << '\t' << 0.5 * std::sin(6 * t) << '\t' << -0.8 * std::sin(3 * t) << '\n';
    }
  }
  // The bundled model's other coordinates are not locked: the motion file must list them.
  auto r = test::runGaitapp({"render", "--model", test::sourceDir() + "/models/osim/komura2004_29dof86.osim",
                             "--motion", dir + "/swing.mot", "--out", dir + "/swing.mp4"});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("pelvis_tilt"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/swing.mp4"));
  // With every coordinate: a 320x180 video of 0.5 s at 20 fps.
  auto s = test::runGaitapp({"inspect", test::sourceDir() + "/models/osim/komura2004_29dof86.osim"});
  std::vector<std::string> coords;
  std::istringstream is(s.out.substr(s.out.find("coordinates (")));
  std::string line;
  std::getline(is, line);
  while (std::getline(is, line) && !line.empty()) coords.push_back(line.substr(2, line.find(' ', 2) - 2));
  {
    std::ofstream m(dir + "/all.mot");
    m << "Coordinates\nversion=1\nnRows=11\nnColumns=" << coords.size() + 1 << "\ninDegrees=no\nendheader\ntime";
    for (const auto& c : coords) m << '\t' << c;
    m << '\n';
    for (int i = 0; i <= 10; ++i) {
      double t = 0.05 * i;
      m << t;
      for (const auto& c : coords)
        m << '\t' << (c == "pelvis_ty" ? 0.95 : c == "hip_flexion_r" ? 0.5 * std::sin(6 * t) : c == "knee_angle_r" ? -0.8 * std::sin(3 * t) : 0.0);
      m << '\n';
    }
  }
  r = test::runGaitapp({"render", "--model", test::sourceDir() + "/models/osim/komura2004_29dof86.osim", "--motion",
                        dir + "/all.mot", "--out", dir + "/all.mp4", "--width", "320", "--height", "180", "--fps", "20"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("frame 11/11"), std::string::npos) << r.err;  // the progress line
  VideoInfo v;
  const std::vector<Image> f = decodeVideoFrames(dir + "/all.mp4", {0, 5}, &v);
  EXPECT_EQ(v.codec, "h264");
  EXPECT_EQ(v.width, 320);
  EXPECT_EQ(v.height, 180);
  EXPECT_EQ(v.frames, 11);
  ASSERT_EQ(f.size(), 2u);
  ASSERT_EQ(f[0].width, 320);
  // The decoded frames show the model (pixels unlike the background, the top-left corner)
  // and its leg moving (t = 0: hip and knee straight; t = 0.25 s: hip 0.50 rad, knee -0.55 rad).
  auto luma = [](const uint8_t* p) { return (77 * p[0] + 150 * p[1] + 29 * p[2]) >> 8; };
  const int background = luma(f[0].pixel(0, 0));
  int model = 0, moved = 0;
  for (int y = 0; y < f[0].height; ++y)
    for (int x = 0; x < f[0].width; ++x) {
      model += std::abs(luma(f[0].pixel(x, y)) - background) > 40;
      moved += std::abs(luma(f[0].pixel(x, y)) - luma(f[1].pixel(x, y))) > 40;
    }
  std::printf("[render] model pixels %d of %d, changed by the swing %d\n", model, 320 * 180, moved);
  EXPECT_GT(model, 320 * 180 / 200);
  EXPECT_LT(model, 320 * 180 / 2);
  EXPECT_GT(moved, 50);
  fs::remove_all(dir);
}

TEST(RenderCommand, OpenSimUsersIkMotion) {
  GAITAPP_REQUIRE_REFERENCE(ik, "subject01_walk1/subject01_walk1_ik.mot");
  GAITAPP_REQUIRE_REFERENCE(model, "models/subject01_simbody_adjusted.osim");
  std::string dir = test::tempDir("render_ik");
  auto r = test::runGaitapp({"render", "--model", model, "--motion", ik, "--out", dir + "/ik.mp4", "--width", "160",
                             "--height", "96", "--fps", "10"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  VideoInfo v = probeVideo(dir + "/ik.mp4");
  EXPECT_EQ(v.codec, "h264");
  EXPECT_GE(v.frames, 20);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gaitapp
