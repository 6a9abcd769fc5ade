// `gaitapp render`: any motion file to an H.264 MP4 (the bundled model with a small
// self-made motion; an OpenSim user's ik.mot on gait2392 when ../shared is present).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "core/render/mp4_writer.h"
#include "tests/core/render/vtp_fixture.h"
#include "test_support.h"

namespace gaitapp {
namespace {

namespace fs = std::filesystem;

std::string bundledModel() { return test::sourceDir() + "/models/osim/komura2004_29dof86.osim"; }

// 0.5 s (11 samples) of a hip and knee swing on the bundled model, every coordinate listed.
void writeSwingOfEveryCoordinate(const std::string& path) {
  auto s = test::runGaitapp({"inspect", bundledModel()});
  std::vector<std::string> coords;
  std::istringstream is(s.out.substr(s.out.find("coordinates (")));
  std::string line;
  std::getline(is, line);
  while (std::getline(is, line) && !line.empty()) coords.push_back(line.substr(2, line.find(' ', 2) - 2));
  std::ofstream m(path);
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
  writeSwingOfEveryCoordinate(dir + "/all.mot");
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

TEST(RenderCommand, GeometryFolderOfVtpMeshesInEveryEncoding) {
  // The bundled model names 19 gait2392 meshes (sacrum.vtp, femur_r.vtp, ...): a folder with
  // each as a box 30 cm long below its body's origin, the encodings taken in turn.
  const std::string dir = test::tempDir("render_geometry");
  const std::string text = test::slurp(bundledModel());
  std::vector<std::string> meshes;
  for (size_t at = text.find("<mesh_file>"); at != std::string::npos; at = text.find("<mesh_file>", at + 1))
    meshes.push_back(text.substr(at + 11, text.find("</mesh_file>", at) - at - 11));
  ASSERT_EQ(meshes.size(), 19u);
  fs::create_directories(dir + "/Geometry");
  const auto& encodings = test::allVtpEncodings();
  for (size_t i = 0; i < meshes.size(); ++i)
    test::writeVtp(dir + "/Geometry/" + meshes[i], test::boxMesh(0.04f, 0.15f, 0.04f, 0, -0.15f, 0),
                   encodings[i % encodings.size()]);
  writeSwingOfEveryCoordinate(dir + "/all.mot");
  auto render = [&](const std::vector<std::string>& extra, const std::string& out) {
    std::vector<std::string> a = {"render", "--model", bundledModel(), "--motion", dir + "/all.mot", "--out", out,
                                  "--width", "160", "--height", "96", "--fps", "20"};
    a.insert(a.end(), extra.begin(), extra.end());
    return test::runGaitapp(a);
  };
  auto r = render({"--geometry", dir + "/Geometry"}, dir + "/meshes.mp4");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  // stderr is a pipe here: plain progress lines, one per tenth of the 11 frames, no '\r'.
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << r.err;
  EXPECT_EQ(test::occurrences(r.err, "gaitapp render: frame "), 10) << r.err;
  EXPECT_NE(r.err.find("gaitapp render: frame 11/11 (100 %)\n"), std::string::npos) << r.err;
  auto a = render({}, dir + "/analytic.mp4");
  ASSERT_EQ(a.exitCode, 0) << a.err;
  // The boxes draw differently from the analytic bone shapes.
  const std::vector<Image> m = decodeVideoFrames(dir + "/meshes.mp4", {0});
  const std::vector<Image> s = decodeVideoFrames(dir + "/analytic.mp4", {0});
  ASSERT_EQ(m.size(), 1u);
  ASSERT_EQ(s.size(), 1u);
  int differ = 0;
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 160; ++x)
      differ += std::abs(int(m[0].pixel(x, y)[1]) - int(s[0].pixel(x, y)[1])) > 40;
  std::printf("[render] meshes vs analytic bones: %d of %d pixels differ\n", differ, 160 * 96);
  EXPECT_GT(differ, 100);
  // A mesh the folder lacks: the model's line; a --geometry that is no folder: usage.
  fs::remove(dir + "/Geometry/" + meshes[3]);
  r = render({"--geometry", dir + "/Geometry"}, dir + "/missing.mp4");
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("mesh file '" + meshes[3] + "' not found"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("komura2004_29dof86.osim:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/missing.mp4"));
  r = render({"--geometry", dir + "/all.mot"}, dir + "/nofolder.mp4");
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("is not a folder"), std::string::npos) << r.err;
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
