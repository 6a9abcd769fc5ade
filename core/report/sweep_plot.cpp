#include "core/report/sweep_plot.h"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "core/report/plots.h"
#include "core/sweep/feasibility_thresholds.h"

namespace gaitapp {

namespace {

std::vector<std::string> splitTabs(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream is(line);
  while (std::getline(is, cell, '\t')) out.push_back(cell);
  return out;
}

const Rgba kColors[] = {{0.85f, 0.15f, 0.12f, 1}, {0.10f, 0.25f, 0.60f, 1}, {0.15f, 0.55f, 0.20f, 1},
                        {0.55f, 0.30f, 0.65f, 1}, {0.90f, 0.55f, 0.10f, 1}, {0.30f, 0.30f, 0.30f, 1}};

// The figure as pngPath and as the .svg beside it.
void writePngAndSvg(const std::string& pngPath, const Figure& fig, int width, int height, double textScale) {
  writeFigurePng(pngPath, fig, width, height, textScale);
  std::string svg = pngPath;
  if (svg.size() > 4 && svg.compare(svg.size() - 4, 4, ".png") == 0) svg.replace(svg.size() - 4, 4, ".svg");
  else svg += ".svg";
  writeFigureSvg(svg, fig, width, height, textScale);
}

}  // namespace

bool writeStrengthPlot(const std::string& sweepTsv, const std::string& pngPath) {
  std::ifstream in(sweepTsv);
  std::string line;
  if (!std::getline(in, line)) return false;
  const auto header = splitTabs(line);
  auto col = [&](const std::string& name) {
    auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  };
  const int kCol = col("k"), statusCol = col("status");
  if (kCol < 0 || statusCol < 0) return false;
  const char* quantities[3] = {"gait_thorax_frontal_range_deg", "gait_frontal_angular_momentum_p2p",
                               "gait_weak_force_integral_ns"};
  // The other axes are the columns between id and status (except k): one curve each.
  std::map<std::string, std::vector<std::array<double, 4>>> curves;
  int rows = 0;
  while (std::getline(in, line)) {
    const auto c = splitTabs(line);
    if (static_cast<int>(c.size()) != static_cast<int>(header.size()) || c[statusCol] != "ok") continue;
    std::string key;
    for (int i = 1; i < statusCol; ++i)
      if (i != kCol) key += (key.empty() ? "" : " ") + c[i];
    std::array<double, 4> v{std::atof(c[kCol].c_str()), 0, 0, 0};
    bool ok = true;
    for (int q = 0; q < 3; ++q) {
      const int qc = col(quantities[q]);
      ok = ok && qc >= 0 && c[qc] != "-";
      if (ok) v[q + 1] = std::atof(c[qc].c_str());
    }
    if (!ok) continue;
    curves[key].push_back(v);
    ++rows;
  }
  if (rows < 2) return false;
  Figure fig;
  fig.columns = 3;
  const char* titles[3] = {"Trunk lateral tilt range", "Frontal angular momentum", "Weakened muscles' force"};
  const char* ylabels[3] = {"range (deg)", "peak-to-peak (kg m#u2#d/s)", "integral over the cycle (N s)"};
  for (int q = 0; q < 3; ++q) {
    PlotPanel p;
    p.title = titles[q];
    p.xLabel = "strength k";
    p.yLabel = ylabels[q];
    p.legend = q == 0 && curves.size() > 1;
    p.xTick = 0.2;
    int ci = 0;
    for (auto& [key, pts] : curves) {
      std::sort(pts.begin(), pts.end());
      PlotSeries s;
      for (const auto& v : pts) s.x.push_back(v[0]), s.y.push_back(v[q + 1]);
      s.color = kColors[ci++ % 6];
      s.label = key;
      p.series.push_back(s);
    }
    if (q == 0) {
      PlotSeries limit;
      limit.x = {0, 1};
      limit.y = {6, 6};
      limit.color = {0.4f, 0.4f, 0.4f, 1};
      limit.lineStyle = 2;
      limit.width = 1;
      limit.label = curves.size() > 1 ? "healthy limit" : "";
      p.series.push_back(limit);
    }
    fig.panels.push_back(p);
  }
  writePngAndSvg(pngPath, fig, 1800, 520, 0.8);
  return true;
}

bool writeThresholdPlot(const std::string& sweepTsv, const std::string& pngPath) {
  std::ifstream in(sweepTsv);
  std::stringstream text;
  text << in.rdbuf();
  const std::vector<FeasibilityThreshold> groups = feasibilityThresholds(text.str());
  if (groups.empty()) return false;
  PlotPanel p;
  p.title = "Strength below which no feasible gait is found";
  for (size_t g = 0; g < groups.size(); ++g)
    p.xLabel += (g ? "   " : "") + std::to_string(g + 1) + " " + (groups[g].group.empty() ? "-" : groups[g].group);
  p.yLabel = "strength k";
  p.range = std::array<double, 4>{0.4, groups.size() + 0.6, 0, 1.05};
  p.xTick = 1;
  // Each study a small square: failed black, infeasible red, feasible green.
  const Rgba dotColor[3] = {{0, 0, 0, 1}, {0.85f, 0.15f, 0.12f, 1}, {0.15f, 0.55f, 0.20f, 1}};
  for (size_t g = 0; g < groups.size(); ++g) {
    const FeasibilityThreshold& t = groups[g];
    const double x = static_cast<double>(g + 1);
    PlotPolygon bar;
    bar.color = t.feasible ? kColors[g % 6] : Rgba{0.6f, 0.6f, 0.6f, 1};
    bar.color.a = 0.45f;
    const double top = t.feasible ? t.threshold : 1.0;
    bar.x = {x - 0.3, x + 0.3, x + 0.3, x - 0.3};
    bar.y = {0, 0, top, top};
    p.polygons.push_back(bar);
    for (const auto& [k, state] : t.studies) {
      PlotPolygon dot;
      dot.color = dotColor[state + 1];
      dot.x = {x - 0.05, x + 0.05, x + 0.05, x - 0.05};
      dot.y = {k - 0.012, k - 0.012, k + 0.012, k + 0.012};
      p.polygons.push_back(dot);
    }
  }
  // The healthy end, k = 1, as a line (a panel needs a series).
  PlotSeries one;
  one.x = {0.4, groups.size() + 0.6};
  one.y = {1, 1};
  one.color = {0.4f, 0.4f, 0.4f, 1};
  one.lineStyle = 2;
  one.width = 1;
  p.series.push_back(one);
  p.legend = false;
  Figure fig;
  fig.panels.push_back(p);
  writePngAndSvg(pngPath, fig, 900, 560, 0.9);
  return true;
}

}  // namespace gaitapp
