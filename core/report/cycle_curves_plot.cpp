#include "core/report/cycle_curves_plot.h"

#include "core/common/error.h"
#include "core/report/plots.h"

namespace gaitapp {

void writeCycleCurvesPlot(const Table& curves, const std::string& gaitLabel, const std::string& referenceLabel,
                          const std::string& pngPath) {
  Figure fig;
  fig.columns = 3;
  const std::vector<double> x(curves.time.data(), curves.time.data() + curves.nrow());
  for (int c = 0; c < curves.ncol(); ++c) {
    const std::string& label = curves.labels[c];
    if (label.rfind("gait:", 0) != 0) continue;
    const std::string coord = label.substr(5);
    const int r = curves.findColumn("reference:" + coord);
    if (r < 0) continue;
    PlotPanel p;
    p.title = coord;
    p.xLabel = "% of the cycle (right heel strike)";
    p.yLabel = "deg";
    p.xTick = 20;
    p.legend = fig.panels.empty();
    PlotSeries g, m;
    g.x = m.x = x;
    g.y.assign(curves.data.col(c).data(), curves.data.col(c).data() + curves.nrow());
    m.y.assign(curves.data.col(r).data(), curves.data.col(r).data() + curves.nrow());
    g.color = {0.85f, 0.15f, 0.12f, 1};
    m.color = {0.2f, 0.2f, 0.2f, 1};
    m.lineStyle = 2;
    g.label = gaitLabel;
    m.label = referenceLabel;
    p.series = {m, g};
    fig.panels.push_back(p);
  }
  if (fig.panels.empty())
    throw InputError(SourceLoc{curves.source, 0, ""}, "cycle curves: no pair of gait:<name> and reference:<name> columns");
  const int rows = (static_cast<int>(fig.panels.size()) + fig.columns - 1) / fig.columns;
  writeFigurePng(pngPath, fig, 1800, 520 * rows, 0.8);
  std::string svg = pngPath;
  if (svg.size() > 4 && svg.compare(svg.size() - 4, 4, ".png") == 0) svg.replace(svg.size() - 4, 4, ".svg");
  else svg += ".svg";
  writeFigureSvg(svg, fig, 1800, 520 * rows, 0.8);
}

}  // namespace gaitapp
