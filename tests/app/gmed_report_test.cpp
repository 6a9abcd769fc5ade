// The report of the default study (examples/gmed_weakness: the README's main command,
// scripts/run.sh) at the report's default 1280x720, made once by the ctest fixture
// gmed_report.setup (tests/CMakeLists.txt) and checked here: the MP4 stream and container,
// decoded frames (the model in every view and moving, the normal and pathological panels
// differ, the plot cursors advance), the plot files, and that index.html links only files
// that exist. No motion values are assumed: times are fractions of the cycle periods in
// summary.json. Run alone: ctest -R gmed_report (the fixture runs the study).
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <tinyxml2.h>

#include "core/render/mp4_writer.h"
#include "core/report/gait_video.h"
#include "test_support.h"

namespace gaitapp {
namespace {

namespace fs = std::filesystem;

// <out> of the fixture's study run, or "" when not run through ctest's fixture.
std::string outDir() {
  const char* d = std::getenv("GAITAPP_GMED_REPORT_DIR");
  return d ? d : "";
}

#define GAITAPP_REQUIRE_GMED_REPORT()                                                          \
  const std::string out = outDir();                                                            \
  if (out.empty()) GTEST_SKIP() << "GAITAPP_GMED_REPORT_DIR is not set (run through ctest: "   \
                                   "the gmed_report fixture makes the report)";               \
  [[maybe_unused]] const std::string dir = out + "/report"

int luma(const uint8_t* p) { return (77 * p[0] + 150 * p[1] + 29 * p[2]) >> 8; }
int distance(const uint8_t* p, const Rgba& c) {
  return std::abs(p[0] - static_cast<int>(c.r * 255)) + std::abs(p[1] - static_cast<int>(c.g * 255)) +
         std::abs(p[2] - static_cast<int>(c.b * 255));
}

// The part of a view above the floor and below its label: only the model is drawn there.
struct Region {
  int x0, y0, x1, y1;
  int pixels() const { return (x1 - x0) * (y1 - y0); }
};
Region bodyRegion(const Viewport& v) {
  return {v.x + 2, v.y + static_cast<int>(0.12 * v.height), v.x + v.width - 2, v.y + static_cast<int>(0.66 * v.height)};
}

// Pixels of region r whose luma differs by more than 40 between a (at r) and b (at r shifted
// by dx).
int changedPixels(const Image& a, const Image& b, const Region& r, int dx = 0) {
  int n = 0;
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) n += std::abs(luma(a.pixel(x, y)) - luma(b.pixel(x + dx, y))) > 40;
  return n;
}

// The report's video: frames decoded once for all the checks below.
struct Video {
  VideoInfo info;
  ReportOptions options;  // the study command writes the report with the defaults
  GaitVideoLayout layout = gaitVideoLayout(options.width, options.height, 2);
  int titleFrames = static_cast<int>(std::lround(options.titleSeconds * options.fps));
  double periodNormal = 0, periodPathological = 0;  // s, from summary.json
  std::map<std::string, Image> frames;               // "early", "late" (same cycle), "title"
};

const Video& video(const std::string& out) {
  static std::map<std::string, Video> cache;
  auto it = cache.find(out);
  if (it != cache.end()) return it->second;
  Video& v = cache[out];
  const auto summary = nlohmann::json::parse(test::slurp(out + "/summary.json"));
  v.periodNormal = summary["normal"]["cycle_time_s"].get<double>();
  v.periodPathological = summary["pathological"]["cycle_time_s"].get<double>();
  // Two walking times in the first cycle of both gaits: 20 % and 60 % of 0.9 x the shorter period.
  const double span = 0.9 * std::min(v.periodNormal, v.periodPathological);
  auto walking = [&](double t) { return v.titleFrames + static_cast<int>(std::lround(t * v.options.fps)); };
  const std::vector<Image> f =
      decodeVideoFrames(out + "/report/gait.mp4", {walking(0.2 * span), walking(0.6 * span), 0}, &v.info);
  v.frames["early"] = f[0];
  v.frames["late"] = f[1];
  v.frames["title"] = f[2];
  return v;
}

TEST(GmedReport, VideoIsH264Yuv420pAt720pWithDurationTimesRateFrames) {
  GAITAPP_REQUIRE_GMED_REPORT();
  const Video& v = video(out);
  std::printf("[gmed report] %s %s %dx%d, %d frames, %.3f s, %.2f fps\n", v.info.codec.c_str(),
              v.info.pixelFormat.c_str(), v.info.width, v.info.height, v.info.frames, v.info.duration, v.info.fps);
  EXPECT_EQ(v.info.codec, "h264");
  EXPECT_EQ(v.info.pixelFormat, "yuv420p");
  EXPECT_GE(v.info.width, 1280);
  EXPECT_GE(v.info.height, 720);
  EXPECT_NEAR(v.info.frames, v.info.duration * v.info.fps, 1.0);
  EXPECT_EQ(v.info.frames, v.titleFrames + static_cast<int>(std::lround(v.options.seconds * v.options.fps)));
}

// The same container checks through ffprobe (the criterion), when it is installed.
TEST(GmedReport, FfprobeSeesH264Yuv420pAndDurationTimesRateFrames) {
  GAITAPP_REQUIRE_GMED_REPORT();
  GAITAPP_SKIP_UNLESS(std::system("command -v ffprobe >/dev/null 2>&1") == 0, "ffprobe is not installed");
  const std::string cmd = "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
                          "stream=codec_name,pix_fmt,width,height,nb_read_frames,avg_frame_rate:format=duration "
                          "-of default=noprint_wrappers=1 '" + dir + "/gait.mp4'";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::map<std::string, std::string> kv;
  char line[256];
  while (std::fgets(line, sizeof line, p)) {
    std::string s(line);
    const size_t eq = s.find('=');
    if (eq != std::string::npos) kv[s.substr(0, eq)] = s.substr(eq + 1, s.find_last_not_of("\r\n") - eq);
  }
  ASSERT_EQ(pclose(p), 0) << cmd;
  EXPECT_EQ(kv["codec_name"], "h264");
  EXPECT_EQ(kv["pix_fmt"], "yuv420p");
  EXPECT_GE(std::stoi(kv["width"]), 1280);
  EXPECT_GE(std::stoi(kv["height"]), 720);
  const std::string rate = kv["avg_frame_rate"];
  const double fps = std::stod(rate.substr(0, rate.find('/'))) / std::stod(rate.substr(rate.find('/') + 1));
  std::printf("[gmed report] ffprobe: %s frames, %s s, %s fps\n", kv["nb_read_frames"].c_str(), kv["duration"].c_str(),
              rate.c_str());
  EXPECT_NEAR(std::stod(kv["nb_read_frames"]), std::stod(kv["duration"]) * fps, 1.0);
}

// Each of the 4 views shows the model above the floor, and it moves between two times.
TEST(GmedReport, EveryViewShowsTheModelMoving) {
  GAITAPP_REQUIRE_GMED_REPORT();
  const Video& v = video(out);
  const Rgba background = Scene{}.background;
  const Image &a = v.frames.at("early"), &b = v.frames.at("late");
  for (size_t k = 0; k < v.layout.views.size(); ++k) {
    const Region r = bodyRegion(v.layout.views[k]);
    int ink = 0, flat = 0;
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x) {
        ink += distance(a.pixel(x, y), background) > 60;
        flat += distance(a.pixel(x, y), background) < 8;
      }
    const int moved = changedPixels(a, b, r);
    std::printf("[gmed report] view %zu: %d model pixels of %d, %d changed between the two times\n", k, ink, r.pixels(),
                moved);
    EXPECT_GT(ink, r.pixels() / 100) << "view " << k;    // the model is there
    EXPECT_GT(flat, r.pixels() / 3) << "view " << k;     // and the background around it
    EXPECT_GT(moved, r.pixels() / 200) << "view " << k;  // and it moves
  }
}

// The normal (left) and pathological (right) panels show different gaits.
TEST(GmedReport, NormalAndPathologicalPanelsDiffer) {
  GAITAPP_REQUIRE_GMED_REPORT();
  const Video& v = video(out);
  for (const char* when : {"early", "late"}) {
    const Image& f = v.frames.at(when);
    for (int k = 0; k < 2; ++k) {  // frontal, sagittal
      const Region r = bodyRegion(v.layout.views[k]);
      const int dx = v.layout.views[k + 2].x - v.layout.views[k].x;
      const int differ = changedPixels(f, f, r, dx);
      std::printf("[gmed report] %s, %s: %d pixels differ between normal and pathological\n", when,
                  k ? "sagittal" : "frontal", differ);
      EXPECT_GT(differ, r.pixels() / 200) << when << " view " << k;
    }
  }
}

// Between the two times, the cursors of the first plot panel move to the right: the columns
// where the earlier frame is darker (its cursors) lie left of those where the later one is.
TEST(GmedReport, PlotCursorsAdvance) {
  GAITAPP_REQUIRE_GMED_REPORT();
  const Video& v = video(out);
  const Image &a = v.frames.at("early"), &b = v.frames.at("late");
  const int panelWidth = a.width / 3;
  double sumA = 0, sumB = 0, nA = 0, nB = 0;
  for (int y = v.layout.stripTop; y < a.height; ++y)
    for (int x = 0; x < panelWidth; ++x) {
      const int d = luma(b.pixel(x, y)) - luma(a.pixel(x, y));
      if (d > 40) sumA += x, ++nA;
      if (d < -40) sumB += x, ++nB;
    }
  ASSERT_GT(nA, 50) << "no cursor in the earlier frame's strip";
  ASSERT_GT(nB, 50) << "no cursor in the later frame's strip";
  std::printf("[gmed report] cursor columns: %.0f -> %.0f (%.0f, %.0f pixels)\n", sumA / nA, sumB / nB, nA, nB);
  // 0.4 x 0.9 of the shorter period apart: at least a tenth of the panel for either gait.
  EXPECT_GT(sumB / nB - sumA / nA, 0.1 * panelWidth);
}

TEST(GmedReport, TitleCardComesFirst) {
  GAITAPP_REQUIRE_GMED_REPORT();
  const Image& t = video(out).frames.at("title");
  // Mostly the card's dark background, with light text.
  int dark = 0, light = 0;
  for (size_t i = 0; i < t.rgb.size(); i += 3) {
    const int l = luma(&t.rgb[i]);
    dark += l < 70;
    light += l > 180;
  }
  EXPECT_GT(dark, static_cast<int>(0.8 * t.width * t.height));
  EXPECT_GT(light, 500);
}

// PNG files start with the PNG signature and an IHDR of positive size; SVG files parse with an
// <svg> root.
TEST(GmedReport, PlotFilesAreValidPngAndSvg) {
  GAITAPP_REQUIRE_GMED_REPORT();
  int png = 0, svg = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string(), ext = e.path().extension().string();
    if (ext == ".png") {
      const std::string s = test::slurp(e.path().string());
      ASSERT_GT(s.size(), 24u) << name;
      EXPECT_EQ(s.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << name;
      EXPECT_EQ(s.substr(12, 4), "IHDR") << name;
      auto be32 = [&](size_t o) {
        return (static_cast<unsigned char>(s[o]) << 24) | (static_cast<unsigned char>(s[o + 1]) << 16) |
               (static_cast<unsigned char>(s[o + 2]) << 8) | static_cast<unsigned char>(s[o + 3]);
      };
      EXPECT_GT(be32(16), 0) << name;
      EXPECT_GT(be32(20), 0) << name;
      ++png;
    } else if (ext == ".svg") {
      tinyxml2::XMLDocument doc;
      ASSERT_EQ(doc.LoadFile(e.path().c_str()), tinyxml2::XML_SUCCESS) << name;
      EXPECT_STREQ(doc.RootElement()->Name(), "svg") << name;
      ++svg;
    }
  }
  EXPECT_EQ(png, 6);  // 5 figures + the poster
  EXPECT_EQ(svg, 5);
}

// Every src= and href= of index.html names a file that exists (relative to the report).
TEST(GmedReport, IndexHtmlLinksOnlyExistingFiles) {
  GAITAPP_REQUIRE_GMED_REPORT();
  const std::string html = test::slurp(dir + "/index.html");
  const std::regex ref("(src|href|poster)=\"([^\"]*)\"");
  int links = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), ref); it != std::sregex_iterator(); ++it) {
    std::string target = (*it)[2];
    for (size_t p; (p = target.find("%20")) != std::string::npos;) target.replace(p, 3, " ");
    for (size_t p; (p = target.find("&amp;")) != std::string::npos;) target.replace(p, 5, "&");
    ASSERT_FALSE(target.empty());
    EXPECT_EQ(target.find("://"), std::string::npos) << target;
    EXPECT_TRUE(fs::is_regular_file(fs::path(dir) / target)) << target;
    ++links;
  }
  std::printf("[gmed report] index.html: %d links, all to existing files\n", links);
  // The video, its poster, 5 figures as PNG and SVG, and the data files.
  EXPECT_GE(links, 2 + 10 + 6);
}

// The README shows a frame of the report: a PNG of the report's frame size.
TEST(GmedReport, ReadmeFrameIsAReportFrame) {
  GAITAPP_REQUIRE_GMED_REPORT();
  const std::string readme = test::slurp(test::sourceDir() + "/README.md");
  const std::string image = "docs/images/gmed_weakness_frame.png";
  ASSERT_NE(readme.find("](" + image + ")"), std::string::npos);
  const std::string s = test::slurp(test::sourceDir() + "/" + image);
  const std::string poster = test::slurp(dir + "/poster.png");
  ASSERT_GT(s.size(), 24u);
  ASSERT_GT(poster.size(), 24u);
  EXPECT_EQ(s.substr(0, 8), poster.substr(0, 8));
  EXPECT_EQ(s.substr(16, 8), poster.substr(16, 8)) << "README frame and report poster differ in size";
}

}  // namespace
}  // namespace gaitapp
