#include "core/report/plots.h"

#include <plplot/plplot.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <mutex>
#include <random>
#include <sstream>
#include <stdexcept>

#include "core/common/error.h"

namespace fs = std::filesystem;

namespace gaitapp {

namespace {

// PLplot keeps its streams in global state: one figure at a time.
std::mutex& plplotMutex() {
  static std::mutex m;
  return m;
}

// Messages of PLplot's non-fatal errors (plabort) during the current figure.
thread_local std::string plplotErrors;

void onPlplotAbort(const char* message) {
  if (!plplotErrors.empty()) plplotErrors += "; ";
  plplotErrors += message ? message : "?";
}

// PLplot calls exit() after this handler returns; throwing is the only way to keep the
// process (the PLplot sources are C built with unwind tables on Debian x86_64/arm64).
int onPlplotExit(const char* message) {
  throw std::runtime_error(std::string("PLplot: ") + (message ? message : "fatal error"));
}

// Fixed cmap0 entries; series and polygons take the entries from kFirstFree on.
constexpr int kBackground = 0, kAxes = 1, kGrid = 2, kFirstFree = 3;

PLINT byte(float c) { return static_cast<PLINT>(std::lround(std::clamp(c, 0.0f, 1.0f) * 255)); }

void setColor(int index, const Rgba& c) { plscol0a(index, byte(c.r), byte(c.g), byte(c.b), c.a); }

// Checks sizes and finiteness of everything a panel draws.
void validate(const Figure& figure) {
  if (figure.panels.empty()) throw InternalError("validate(Figure)", "figure", "figure has no panels");
  if (figure.columns < 1) throw InternalError("validate(Figure)", "figure", "columns must be >= 1");
  for (const PlotPanel& p : figure.panels) {
    auto finite = [&](const std::vector<double>& v, const std::string& what) {
      for (double x : v)
        if (!std::isfinite(x)) throw InternalError("validate(Figure)", "panel '" + p.title + "'", "non-finite value in " + what);
    };
    for (const PlotSeries& s : p.series) {
      if (s.x.size() != s.y.size() || s.x.empty())
        throw InternalError("validate(Figure)", "panel '" + p.title + "'", "series '" + s.label + "' has " + std::to_string(s.x.size()) +
                         " x and " + std::to_string(s.y.size()) + " y values");
      finite(s.x, "series '" + s.label + "'");
      finite(s.y, "series '" + s.label + "'");
    }
    for (const PlotPolygon& g : p.polygons) {
      if (g.x.size() != g.y.size() || g.x.size() < 3)
        throw InternalError("validate(Figure)", "panel '" + p.title + "'", "polygon needs >= 3 vertices with x and y");
      finite(g.x, "polygon");
      finite(g.y, "polygon");
    }
  }
}

// The data's extent with 5 % margins (or the panel's fixed range).
std::array<double, 4> panelRange(const PlotPanel& p) {
  if (p.range) return *p.range;
  double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
  auto grow = [&](const std::vector<double>& x, const std::vector<double>& y) {
    for (size_t i = 0; i < x.size(); ++i) {
      lo[0] = std::min(lo[0], x[i]), hi[0] = std::max(hi[0], x[i]);
      lo[1] = std::min(lo[1], y[i]), hi[1] = std::max(hi[1], y[i]);
    }
  };
  for (const PlotSeries& s : p.series) grow(s.x, s.y);
  for (const PlotPolygon& g : p.polygons) grow(g.x, g.y);
  std::array<double, 4> r{};
  for (int a = 0; a < 2; ++a) {
    if (!(lo[a] <= hi[a])) lo[a] = 0, hi[a] = 1;
    double span = hi[a] - lo[a];
    if (span <= 1e-12 * std::max(1.0, std::abs(hi[a]))) span = std::max(1e-3, 0.2 * std::abs(hi[a])), lo[a] -= span / 2,
                                                         hi[a] += span / 2;
    r[2 * a] = lo[a] - 0.05 * span;
    r[2 * a + 1] = hi[a] + 0.05 * span;
  }
  return r;
}

// Widens the smaller range so that one unit has the same length on both axes.
void equalizeAspect(std::array<double, 4>& r, double widthPx, double heightPx) {
  const double sx = (r[1] - r[0]) / widthPx, sy = (r[3] - r[2]) / heightPx;
  if (sx > sy) {
    const double c = 0.5 * (r[2] + r[3]), h = 0.5 * sx * heightPx;
    r[2] = c - h, r[3] = c + h;
  } else {
    const double c = 0.5 * (r[0] + r[1]), h = 0.5 * sy * widthPx;
    r[0] = c - h, r[1] = c + h;
  }
}

// Draws one panel into the current subpage; returns where its axes are (pixels of a
// width x height page).
PanelFrame drawPanel(const PlotPanel& p, int width, int height) {
  plvsta();
  PLFLT nx0, nx1, ny0, ny1;
  plgvpd(&nx0, &nx1, &ny0, &ny1);
  std::array<double, 4> r = panelRange(p);
  if (p.equalAspect) equalizeAspect(r, (nx1 - nx0) * width, (ny1 - ny0) * height);
  plwind(r[0], r[1], r[2], r[3]);

  // Grid, then frame, ticks and labels.
  plwidth(0.5);
  pllsty(1);
  plcol0(kGrid);
  plbox("g", p.xTick, 0, "g", 0, 0);
  plwidth(1);
  plcol0(kAxes);
  plbox("bcnst", p.xTick, 0, "bcnstv", 0, 0);
  pllab(p.xLabel.c_str(), p.yLabel.c_str(), p.title.c_str());

  // Polygons beneath the curves, then the curves.
  int color = kFirstFree;
  for (const PlotPolygon& g : p.polygons) {
    setColor(color, g.color);
    plcol0(color++);
    plfill(static_cast<PLINT>(g.x.size()), g.x.data(), g.y.data());
  }
  std::vector<PLINT> legendColors, legendStyles, legendOpts;
  std::vector<PLFLT> legendWidths;
  std::vector<const char*> legendText;
  for (const PlotSeries& s : p.series) {
    setColor(color, s.color);
    plcol0(color);
    pllsty(s.lineStyle);
    plwidth(s.width);
    if (s.x.size() == 1)
      plpoin(1, s.x.data(), s.y.data(), 17);
    else
      plline(static_cast<PLINT>(s.x.size()), s.x.data(), s.y.data());
    if (!s.label.empty()) {
      legendColors.push_back(color);
      legendStyles.push_back(s.lineStyle);
      legendWidths.push_back(s.width);
      legendOpts.push_back(PL_LEGEND_LINE);
      legendText.push_back(s.label.c_str());
    }
    ++color;
  }
  pllsty(1);
  plwidth(1);

  // Legend of the labelled series, inside the upper right corner.
  if (p.legend && !legendText.empty()) {
    const PLINT n = static_cast<PLINT>(legendText.size());
    std::vector<PLINT> textColors(n, kAxes);
    PLFLT lw, lh;
    pllegend(&lw, &lh, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, PL_POSITION_TOP | PL_POSITION_RIGHT | PL_POSITION_INSIDE,
             0.02, 0.02, 0.08, kBackground, kGrid, 1, 0, 0, n, legendOpts.data(), 0.6, 0.75, 1.6, 1.0,
             textColors.data(), legendText.data(), nullptr, nullptr, nullptr, nullptr, legendColors.data(),
             legendStyles.data(), legendWidths.data(), nullptr, nullptr, nullptr, nullptr);
  }

  PanelFrame f;
  f.px0 = nx0 * width, f.px1 = nx1 * width;
  f.py0 = (1 - ny0) * height, f.py1 = (1 - ny1) * height;
  f.x0 = r[0], f.x1 = r[1], f.y0 = r[2], f.y1 = r[3];
  return f;
}

// Opens a PLplot stream on `device` (already configured by `setup`), draws the figure,
// closes the stream. Serialized; PLplot's own errors are internal errors (the figure was
// validated: a failure is a bug here or in PLplot).
void drawWithPlplot(const char* device, const std::function<void()>& setup, const Figure& figure, int width,
                    int height, double textScale, std::vector<PanelFrame>* frames) {
  validate(figure);
  if (width < 16 || height < 16)
    throw InternalError("drawWithPlplot", "image size", "must be >= 16 x 16 pixels, got " + std::to_string(width) + " x " +
                                                            std::to_string(height));
  std::lock_guard<std::mutex> lock(plplotMutex());
  static std::once_flag handlers;
  std::call_once(handlers, [] {
    plsabort(onPlplotAbort);
    plsexit(onPlplotExit);
  });
  plplotErrors.clear();
  PLINT stream;
  plmkstrm(&stream);
  if (stream < 0) throw InternalError("drawWithPlplot", "PLplot stream", "none free");
  struct EndStream {
    ~EndStream() { plend1(); }
  };
  std::vector<PanelFrame> out;
  try {
    plsdev(device);
    setup();
    const int ncol = figure.columns;
    const int nrow = (static_cast<int>(figure.panels.size()) + ncol - 1) / ncol;
    plscmap0n(kFirstFree + 64);
    setColor(kBackground, Rgba{1, 1, 1, 1});
    setColor(kAxes, Rgba{0.1f, 0.1f, 0.1f, 1});
    setColor(kGrid, Rgba{0.85f, 0.85f, 0.85f, 1});
    plssub(ncol, nrow);
    plinit();
    EndStream end;
    plschr(0, textScale);
    for (size_t k = 0; k < figure.panels.size(); ++k) {
      pladv(static_cast<PLINT>(k + 1));
      const PlotPanel& p = figure.panels[k];
      if (p.series.size() + p.polygons.size() > 64)
        throw InternalError("drawWithPlplot", "panel '" + p.title + "'", "more than 64 curves");
      PanelFrame f = drawPanel(p, width, height);
      out.push_back(f);
    }
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const InternalError*>(&e)) throw;
    throw InternalError("drawWithPlplot", "PLplot", e.what());
  }
  if (!plplotErrors.empty()) throw InternalError("drawWithPlplot", "PLplot", plplotErrors);
  if (frames) *frames = std::move(out);
}

}  // namespace

Image renderFigure(const Figure& figure, int width, int height, double textScale, std::vector<PanelFrame>* frames) {
  Image image(width, height);
  std::fill(image.rgb.begin(), image.rgb.end(), 255);
  drawWithPlplot(
      "memcairo", [&] { plsmem(width, height, image.rgb.data()); }, figure, width, height, textScale, frames);
  return image;
}

void writeFigurePng(const std::string& path, const Figure& figure, int width, int height, double textScale) {
  writePng(path, renderFigure(figure, width, height, textScale));
}

void writeFigureSvg(const std::string& path, const Figure& figure, int width, int height, double textScale) {
  static thread_local std::mt19937_64 rng(std::random_device{}());
  const fs::path target(path);
  std::ostringstream name;
  name << "." << target.filename().string() << ".tmp" << std::hex << rng();
  const std::string tmp = (target.parent_path() / name.str()).string();
  std::error_code ec;
  // An unusable folder is the caller's input, named before PLplot is asked to open a file there.
  const fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  if (!fs::is_directory(folder, ec)) throw InputError(SourceLoc{path, 0, ""}, "cannot write SVG: no folder " + folder.string());
  try {
    drawWithPlplot(
        "svgcairo",
        [&] {
          plsfnam(tmp.c_str());
          plspage(0, 0, width, height, 0, 0);
        },
        figure, width, height, textScale, nullptr);
    if (!fs::exists(tmp) || fs::file_size(tmp) == 0)
      throw InputError(SourceLoc{path, 0, ""}, "PLplot wrote no SVG");
    fs::rename(tmp, target, ec);
    if (ec) throw InputError(SourceLoc{path, 0, ""}, "cannot write SVG: " + ec.message());
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
}

}  // namespace gaitapp
