#include "core/report/plots.h"

#include <cmath>
#include <filesystem>
#include <limits>

#include <tinyxml2.h>

#include "core/common/error.h"
#include "test_support.h"

namespace gaitapp {
namespace {

namespace fs = std::filesystem;

// One panel with fixed axes 0..1 x 0..1 and a thick red diagonal y = x.
Figure diagonal() {
  PlotSeries s;
  s.x = {0, 1};
  s.y = {0, 1};
  s.color = Rgba{1, 0, 0, 1};
  s.width = 4;
  s.label = "y = x";
  PlotPanel p;
  p.title = "diagonal";
  p.xLabel = "x";
  p.yLabel = "y";
  p.series = {s};
  p.range = std::array<double, 4>{0, 1, 0, 1};
  p.legend = false;
  Figure f;
  f.panels = {p};
  return f;
}

bool isRed(const uint8_t* p) { return p[0] > 180 && p[1] < 90 && p[2] < 90; }

// The PanelFrame maps world to pixels where PLplot actually drew: the red diagonal passes
// through the mapped point (0.5, 0.5) and not through (0.5, 0.9).
TEST(Plots, PanelFrameLocatesTheDrawnCurve) {
  std::vector<PanelFrame> frames;
  const Image img = renderFigure(diagonal(), 400, 300, 1.0, &frames);
  ASSERT_EQ(frames.size(), 1u);
  const PanelFrame& f = frames[0];
  EXPECT_LT(f.px0, f.px1);
  EXPECT_GT(f.py0, f.py1);  // bottom below top (y down)
  for (double t : {0.25, 0.5, 0.75}) {
    const int x = static_cast<int>(std::lround(f.pixelX(t))), y = static_cast<int>(std::lround(f.pixelY(t)));
    bool found = false;
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) found |= isRed(img.pixel(x + dx, y + dy));
    EXPECT_TRUE(found) << "no red near the mapped point of (" << t << ", " << t << ")";
  }
  EXPECT_FALSE(isRed(img.pixel(static_cast<int>(f.pixelX(0.5)), static_cast<int>(f.pixelY(0.9)))));
  // Background is white; the axes are dark.
  EXPECT_EQ(img.pixel(2, 2)[0], 255);
  int dark = 0;
  for (int y = static_cast<int>(f.py1); y <= static_cast<int>(f.py0); ++y)
    for (int dx = -1; dx <= 1; ++dx) {
      if (img.pixel(static_cast<int>(std::lround(f.px0)) + dx, y)[0] < 200) {  // a 1-unit line on a pixel edge covers two columns at ~55 %
        ++dark;
        break;
      }
    }
  EXPECT_GT(dark, 0.8 * (f.py0 - f.py1));
}

TEST(Plots, GridOfPanelsGivesOneFramePerPanelInRowOrder) {
  Figure f = diagonal();
  f.panels = {f.panels[0], f.panels[0], f.panels[0]};
  f.columns = 2;
  std::vector<PanelFrame> frames;
  renderFigure(f, 600, 400, 0.8, &frames);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_LT(frames[0].px1, frames[1].px0);       // side by side
  EXPECT_LT(frames[0].py0, frames[2].py1);       // second row below the first
  EXPECT_NEAR(frames[0].px0, frames[2].px0, 1);  // same column
}

TEST(Plots, EqualAspectGivesTheSameScaleOnBothAxes) {
  Figure f = diagonal();
  f.panels[0].range = std::array<double, 4>{0, 4, 0, 1};
  f.panels[0].equalAspect = true;
  std::vector<PanelFrame> frames;
  renderFigure(f, 500, 500, 1.0, &frames);
  const PanelFrame& p = frames[0];
  const double sx = (p.px1 - p.px0) / (p.x1 - p.x0), sy = (p.py0 - p.py1) / (p.y1 - p.y0);
  EXPECT_NEAR(sx / sy, 1.0, 1e-9);
  EXPECT_LE(p.x0, 0);
  EXPECT_GE(p.x1, 4);
}

TEST(Plots, SvgIsWellFormedXmlAndWrittenAtomically) {
  const std::string dir = test::tempDir("plots_svg");
  writeFigureSvg(dir + "/d.svg", diagonal(), 400, 300);
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.LoadFile((dir + "/d.svg").c_str()), tinyxml2::XML_SUCCESS);
  ASSERT_NE(doc.RootElement(), nullptr);
  EXPECT_STREQ(doc.RootElement()->Name(), "svg");
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1);  // no temporary left
}

TEST(Plots, RejectsBadSeriesAndUnwritableTargets) {
  Figure f = diagonal();
  f.panels[0].series[0].y = {0, std::numeric_limits<double>::quiet_NaN()};
  // A bad figure is built by code, not read from a user: an internal error (exit status 1).
  EXPECT_THROW(renderFigure(f, 200, 200), InternalError);
  f = diagonal();
  f.panels[0].series[0].y = {0};
  EXPECT_THROW(renderFigure(f, 200, 200), InternalError);
  EXPECT_THROW(renderFigure(Figure{}, 200, 200), InternalError);
  EXPECT_THROW(writeFigurePng("/nonexistent_folder_xyz/a.png", diagonal(), 200, 200), InputError);
  // An unwritable target is the user's input, found before PLplot opens it.
  EXPECT_THROW(writeFigureSvg("/nonexistent_folder_xyz/a.svg", diagonal(), 200, 200), InputError);
  // PLplot still works afterwards.
  EXPECT_NO_THROW(renderFigure(diagonal(), 200, 200));
}

}  // namespace
}  // namespace gaitapp
