#include "core/report/report.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <tinyxml2.h>

#include "core/common/error.h"
#include "core/common/version.h"
#include "core/render/mp4_writer.h"
#include "core/render/render_fixture.h"
#include "small_report_options.h"
#include "synthetic_gait.h"
#include "test_support.h"

namespace gaitapp {
namespace {

namespace fs = std::filesystem;

// 320 x 180, 8 fps, 0.5 s title + 1 s walk: 12 frames.
ReportOptions smallOptions() { return test::smallReportOptions(); }

struct Gaits {
  GaitResult normal = test::syntheticGait(test::bundledModel(), false);
  GaitResult weak = test::syntheticGait(test::bundledModel(), true);
};

ReportInput smallInput(const Gaits& g, bool pathological) {
  ReportInput in(test::bundledModel(), g.normal, pathological ? &g.weak : nullptr);
  in.studyName = "Weak gluteus medius";
  in.weakenedMuscles = {"glut_med1_r", "glut_med2_r", "glut_med3_r"};
  in.headline = {{"walking speed (m/s)", "1.25", "1.25"}, {"peak GMED force (N)", "1200", "480"}};
  in.dataFiles = {"normal/so_forces.sto", "weak/so_forces.sto"};
  in.options = smallOptions();
  return in;
}

// Fraction of pixels of an image region within `tol` of colour c.
double fractionNear(const Image& img, int x0, int y0, int x1, int y1, const Rgba& c, int tol) {
  int n = 0, hit = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x, ++n) {
      const uint8_t* p = img.pixel(x, y);
      hit += std::abs(p[0] - c.r * 255) <= tol && std::abs(p[1] - c.g * 255) <= tol && std::abs(p[2] - c.b * 255) <= tol;
    }
  return n ? static_cast<double>(hit) / n : 0;
}

TEST(Report, SmallReportHasVideoPlotsAndIndex) {
  const Gaits g;
  const std::string out = test::tempDir("report_small");
  const ReportStats stats = writeReport(smallInput(g, true), out);
  std::printf("[report] 320x180 12 frames: plots %.0f ms, video %.0f ms (scene %.0f, render %.0f, compose %.0f, "
              "encode %.0f), total %.0f ms\n",
              stats.plotsMs, stats.video.totalMs, stats.video.sceneMs, stats.video.renderMs, stats.video.composeMs,
              stats.video.encodeMs, stats.totalMs);
  const std::string dir = out + "/report";

  // The video: H.264, yuv420p, 4 title + 8 walking frames.
  const VideoInfo v = probeVideo(dir + "/gait.mp4");
  EXPECT_EQ(v.codec, "h264");
  EXPECT_EQ(v.pixelFormat, "yuv420p");
  EXPECT_EQ(v.width, 320);
  EXPECT_EQ(v.height, 180);
  EXPECT_EQ(v.frames, 12);
  EXPECT_EQ(stats.video.titleFrames, 4);

  // Plots: PNG and SVG of each figure, non-trivial, SVG parses as XML.
  const std::vector<std::string> stems{"fig4_cog_zmp", "fig5_angular_momentum", "fig6_support_leg_forces", "fig7_weakened",
                                       "trunk_tilt"};
  const std::string html = test::slurp(dir + "/index.html");
  for (const std::string& s : stems) {
    EXPECT_GT(fs::file_size(dir + "/" + s + ".png"), 10000u) << s;
    EXPECT_GT(fs::file_size(dir + "/" + s + ".svg"), 10000u) << s;
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.LoadFile((dir + "/" + s + ".svg").c_str()), tinyxml2::XML_SUCCESS) << s;
    EXPECT_STREQ(doc.RootElement()->Name(), "svg");
    EXPECT_NE(html.find("src=\"" + s + ".png\""), std::string::npos) << s;
    EXPECT_NE(html.find("href=\"" + s + ".svg\""), std::string::npos) << s;
  }
  // index.html: the video, the headline rows, the data links (relative to the out folder).
  EXPECT_NE(html.find("<video"), std::string::npos);
  EXPECT_NE(html.find("<source src=\"gait.mp4\" type=\"video/mp4\">"), std::string::npos);
  EXPECT_NE(html.find("<td>peak GMED force (N)</td><td>1200</td><td>480</td>"), std::string::npos);
  EXPECT_NE(html.find("href=\"../weak/so_forces.sto\""), std::string::npos);
  EXPECT_NE(html.find("Made by " + versionLine()), std::string::npos);  // which gaitapp made it
  for (const std::string& f : stats.files) EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
  // Only the finished folder is left in the output folder, and nothing temporary inside it.
  int entries = 0;
  for (const auto& e : fs::directory_iterator(out)) {
    ++entries;
    EXPECT_EQ(e.path().filename(), "report");
  }
  EXPECT_EQ(entries, 1);
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_NE(e.path().filename().string()[0], '.') << e.path();
}

// A walking frame shows both gaits: a body in each of the 4 views, the plot strip with a
// cursor of each gait's colour; the title card is the first frame of the video.
TEST(Report, VideoFrameShowsViewsAndCursors) {
  const Gaits g;
  const std::string dir = test::tempDir("report_frame");
  GaitPair pair;
  pair.normal = &g.normal;
  pair.pathological = &g.weak;
  ReportOptions o = smallOptions();
  o.width = 640;
  o.height = 360;
  GaitVideoText text{"Weak GMED", {"glut_med1_r"}, {{"speed", "1", "1"}}};
  Image poster, first;
  const GaitVideoStats stats = writeGaitVideo(dir + "/v.mp4", test::bundledModel(), pair, text, o, &poster);
  EXPECT_EQ(stats.frames, 12);
  ASSERT_EQ(poster.width, 640);
  if (const char* keep = std::getenv("GAITAPP_KEEP_PNG")) writePng(keep, poster);
  // Each quarter of the view row (y 19..242) shows background above the floor and a body:
  // dark muscle tubes (viridis at activation < 0.5 is dark blue-purple; the grid lines are
  // lighter, 140/255). At this size a tube is about 1 pixel wide and FXAA lightens it.
  const Rgba background{0.96f, 0.96f, 0.97f, 1};
  for (int k = 0; k < 4; ++k) {
    int dark = 0;
    for (int y = 25; y < 240; ++y)
      for (int x = k * 160 + 4; x < k * 160 + 156; ++x) {
        const uint8_t* p = poster.pixel(x, y);
        dark += std::max({p[0], p[1], p[2]}) < 110;
      }
    std::printf("[report] view %d: %d dark pixels\n", k, dark);
    EXPECT_GT(dark, 200) << "view " << k;
    EXPECT_GT(fractionNear(poster, k * 160 + 4, 25, k * 160 + 156, 120, background, 6), 0.3) << "view " << k;
  }
  // The strip (below y = 243) has both cursor colours; the header line is white.
  EXPECT_GT(fractionNear(poster, 0, 250, 640, 360, kPathologicalColor, 40), 0.001);
  EXPECT_GT(fractionNear(poster, 0, 250, 640, 360, kNormalColor, 40), 0.001);
  EXPECT_GT(fractionNear(poster, 0, 0, 640, 19, Rgba{1, 1, 1, 1}, 2), 0.7);
  probeVideo(dir + "/v.mp4", &first);
  EXPECT_GT(fractionNear(first, 0, 0, 640, 360, Rgba{0.12f, 0.14f, 0.19f, 1}, 12), 0.8);
}

TEST(Report, NormalGaitAloneMakesATwoViewReport) {
  const Gaits g;
  const std::string out = test::tempDir("report_normal");
  ReportInput in = smallInput(g, false);
  in.options.svg = false;
  in.options.titleSeconds = 0;
  const ReportStats stats = writeReport(in, out);
  EXPECT_EQ(probeVideo(out + "/report/gait.mp4").frames, 8);
  EXPECT_FALSE(fs::exists(out + "/report/fig7_weakened.svg"));
  const std::string html = test::slurp(out + "/report/index.html");
  EXPECT_EQ(html.find("pathological"), std::string::npos);
  EXPECT_NE(html.find("src=\"fig7_weakened.png\""), std::string::npos);
  EXPECT_EQ(stats.video.titleFrames, 0);
}

TEST(Report, ErrorLeavesNoPartialReportAndKeepsTheEarlierOne) {
  const Gaits g;
  const std::string out = test::tempDir("report_error");
  writeReport(smallInput(g, false), out);
  const auto before = fs::last_write_time(out + "/report/index.html");
  // A pathological result with a short activation table fails validation...
  GaitResult bad = g.weak;
  bad.activation.conservativeResize(10, bad.activation.cols());
  ReportInput in(test::bundledModel(), g.normal, &bad);
  in.options = smallOptions();
  EXPECT_THROW(writeReport(in, out), InputError);
  // ... an unknown weakened muscle too, and a failure half-way (odd video size) after the
  // plots were written.
  ReportInput unknown = smallInput(g, true);
  unknown.weakenedMuscles = {"no_such_muscle"};
  EXPECT_THROW(writeReport(unknown, out), InputError);
  ReportInput odd = smallInput(g, true);
  odd.options.width = 321;
  EXPECT_THROW(writeReport(odd, out), InputError);
  int entries = 0;
  for (const auto& e : fs::directory_iterator(out)) {
    ++entries;
    EXPECT_EQ(e.path().filename(), "report");
  }
  EXPECT_EQ(entries, 1);
  EXPECT_EQ(fs::last_write_time(out + "/report/index.html"), before);
  EXPECT_THROW(writeReport(smallInput(g, false), "/proc/no_such_dir/out"), InputError);
}

// Not run by default (~30 s): the default 1280x720 report, for the timing in docs/report.md.
// Run with --gtest_also_run_disabled_tests --gtest_filter=Report.DISABLED_DefaultOptionsTiming
TEST(Report, DISABLED_DefaultOptionsTiming) {
  const Gaits g;
  const std::string out = test::tempDir("report_default");
  ReportInput in = smallInput(g, true);
  in.options = ReportOptions{};
  if (const char* s = std::getenv("GAITAPP_REPORT_SAMPLES")) in.options.samples = std::atoi(s);
  const ReportStats stats = writeReport(in, out);
  const GaitVideoStats& v = stats.video;
  const int walk = v.frames - v.titleFrames;
  std::printf("[report] %dx%d, %d frames (%d walking), samples %d, preset %s: plots %.0f ms, scene %.1f ms/frame, "
              "render %.1f ms/frame, compose %.1f ms/frame, encode %.1f ms/frame, video %.1f s, total %.1f s\n",
              in.options.width, in.options.height, v.frames, walk, in.options.samples, in.options.preset.c_str(),
              stats.plotsMs, v.sceneMs / walk, v.renderMs / walk, v.composeMs / walk, v.encodeMs / v.frames,
              v.totalMs / 1000, stats.totalMs / 1000);
  EXPECT_EQ(probeVideo(out + "/report/gait.mp4").frames, v.frames);
  if (const char* keep = std::getenv("GAITAPP_KEEP_REPORT")) fs::copy(out + "/report", keep,
                                                                       fs::copy_options::recursive |
                                                                           fs::copy_options::overwrite_existing);
}

}  // namespace
}  // namespace gaitapp
