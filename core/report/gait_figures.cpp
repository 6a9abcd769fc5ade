#include "core/report/gait_figures.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "core/common/error.h"
#include "core/gait/weakness_signature.h"
#include "core/report/gait_series.h"

namespace gaitapp {

const Rgba kNormalColor{0.10f, 0.25f, 0.60f, 1};
const Rgba kPathologicalColor{0.85f, 0.15f, 0.12f, 1};

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

std::vector<double> toVector(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

// y of one gait against % of its cycle, styled as normal or pathological.
PlotSeries cycleSeries(const GaitResult& r, const Eigen::VectorXd& y, bool pathological, const std::string& label) {
  PlotSeries s;
  s.x = cyclePercent(r);
  s.y = toVector(y);
  s.color = pathological ? kPathologicalColor : kNormalColor;
  s.lineStyle = pathological ? 2 : 1;
  s.label = label;
  return s;
}

// A panel of one quantity of each gait vs % of cycle.
PlotPanel cyclePanel(const GaitPair& g, const std::string& title, const std::string& yLabel,
                     const std::function<Eigen::VectorXd(const GaitResult&)>& quantity) {
  PlotPanel p;
  p.title = title;
  p.xLabel = "% of cycle";
  p.yLabel = yLabel;
  p.series.push_back(cycleSeries(*g.normal, quantity(*g.normal), false, g.normalLabel));
  if (g.pathological) p.series.push_back(cycleSeries(*g.pathological, quantity(*g.pathological), true, g.pathologicalLabel));
  p.range = std::array<double, 4>{0, 100, 0, 0};
  p.xTick = 25;
  // x is fixed to 0..100 %, y spans the data with 5 % margins.
  double lo = INFINITY, hi = -INFINITY;
  for (const PlotSeries& s : p.series)
    for (double v : s.y) lo = std::min(lo, v), hi = std::max(hi, v);
  double span = hi - lo;
  if (span <= 1e-12 * std::max(1.0, std::abs(hi))) span = std::max(1e-3, 0.2 * std::abs(hi)), lo -= span / 2, hi += span / 2;
  (*p.range)[2] = lo - 0.05 * span;
  (*p.range)[3] = hi + 0.05 * span;
  return p;
}

void checkPair(const GaitPair& g) {
  if (!g.normal) throw InputError("report: figures need the normal gait");
}

// Top view of one gait: COG and planned ZMP over two cycles, footprints under them.
PlotPanel topView(const GaitResult& r, const std::string& title) {
  const Eigen::Vector3d advance = cycleAdvance(r);
  const int nc = framesPerCycle(r);
  PlotSeries cog, zmp;
  cog.label = "COG";
  cog.color = Rgba{0.90f, 0.55f, 0.05f, 1};
  zmp.label = "ZMP (planned)";
  zmp.color = Rgba{0.70f, 0.10f, 0.70f, 1};
  zmp.lineStyle = 2;
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < nc; ++i) {
      cog.x.push_back(r.cog(i, 0) + k * advance.x());
      cog.y.push_back(-(r.cog(i, 2) + k * advance.z()));
      zmp.x.push_back(r.zmpPlan(i, 0) + k * advance.x());
      zmp.y.push_back(-(r.zmpPlan(i, 2) + k * advance.z()));
    }
  PlotPanel p;
  p.title = title;
  p.xLabel = "forward x (m)";
  p.yLabel = "left -z (m)";
  const auto [xmin, xmax] = std::minmax_element(cog.x.begin(), cog.x.end());
  // Footprints of the strides around the two cycles (right red, left blue).
  for (int k = -1; k <= 2; ++k)
    for (const Step& s : cycleSteps(r)) {
      const Footprint& f = s.print;
      const double cx = f.center.x() + k * advance.x(), cz = f.center.z() + k * advance.z();
      if (cx < *xmin - 0.3 || cx > *xmax + 0.3) continue;
      PlotPolygon poly;
      poly.color = f.right ? Rgba{0.85f, 0.33f, 0.20f, 0.35f} : Rgba{0.20f, 0.42f, 0.80f, 0.35f};
      const double hl = 0.5 * f.length, hw = 0.5 * f.width;
      poly.x = {cx - hl, cx + hl, cx + hl, cx - hl};
      poly.y = {-(cz - hw), -(cz - hw), -(cz + hw), -(cz + hw)};
      p.polygons.push_back(poly);
    }
  p.series = {cog, zmp};
  return p;
}

}  // namespace

Figure cogZmpFigure(const GaitPair& g) {
  checkPair(g);
  Figure f;
  f.panels.push_back(topView(*g.normal, "COG and ZMP, " + g.normalLabel));
  if (g.pathological) {
    f.panels.push_back(topView(*g.pathological, "COG and ZMP, " + g.pathologicalLabel));
    // Same axes for both, so the sway can be compared.
    std::array<double, 4> r{INFINITY, -INFINITY, INFINITY, -INFINITY};
    for (PlotPanel& p : f.panels) {
      for (const PlotSeries& s : p.series)
        for (size_t i = 0; i < s.x.size(); ++i)
          r = {std::min(r[0], s.x[i]), std::max(r[1], s.x[i]), std::min(r[2], s.y[i]), std::max(r[3], s.y[i])};
      for (const PlotPolygon& q : p.polygons)
        for (size_t i = 0; i < q.x.size(); ++i)
          r = {std::min(r[0], q.x[i]), std::max(r[1], q.x[i]), std::min(r[2], q.y[i]), std::max(r[3], q.y[i])};
    }
    const double mx = 0.03 * (r[1] - r[0]), my = 0.1 * (r[3] - r[2]);
    for (PlotPanel& p : f.panels) p.range = std::array<double, 4>{r[0] - mx, r[1] + mx, r[2] - my, r[3] + my};
  }
  return f;
}

Figure angularMomentumFigure(const GaitPair& g) {
  checkPair(g);
  Figure f;
  f.panels.push_back(cyclePanel(g, "Angular momentum about the anterior axis", "L#dx#u (kg m#u2#d/s)",
                                [](const GaitResult& r) -> Eigen::VectorXd { return r.angMom.col(0); }));
  return f;
}

namespace {

// The GMED group of the gaits (the paper's Fig. 7 without a weakness).
std::vector<std::string> gmedMuscles(const GaitPair& g) {
  for (const MuscleGroup& group : g.panels.empty() ? supportLegGroups(*g.normal) : g.panels)
    if (group.label == "GMED") return group.muscles;
  throw InputError("report: the gaits have no GMED group (declare <panel label=\"GMED\"> in <roles>)");
}

}  // namespace

Figure supportLegForcesFigure(const GaitPair& g) {
  checkPair(g);
  Figure f;
  f.columns = 4;
  const char* letters = "abcdefgh";
  int k = 0;
  for (const MuscleGroup& group : g.panels.empty() ? supportLegGroups(*g.normal) : g.panels) {
    PlotPanel p = cyclePanel(g, std::string("(") + letters[k++] + ") " + group.label, "force (N)",
                             [&](const GaitResult& r) { return groupForce(r, group.muscles); });
    p.legend = group.label == "GMED";  // its second half is quiet: room for the legend
    f.panels.push_back(p);
  }
  return f;
}

Figure weakenedGroupFigure(const GaitPair& g, const std::vector<std::string>& weakMuscles) {
  checkPair(g);
  const WeaknessSignature sig = weaknessSignature(weakMuscles);
  // The weakened group's right-leg force (GMED without a weakness: the paper's Fig. 7), then
  // its signature quantities.
  const std::vector<std::string> muscles =
      !sig.rightMuscles.empty() ? sig.rightMuscles : weakMuscles.empty() ? gmedMuscles(g) : weakMuscles;
  const std::string label = !sig.label.empty() ? sig.label : muscleSetLabel(muscles);
  Figure f;
  f.panels.push_back(cyclePanel(g, label + " force (" + muscleSetLabel(muscles) + (sig.label.empty() ? "" : ", right") + ")",
                                "force (N)", [&](const GaitResult& r) { return groupForce(r, muscles); }));
  for (const SignatureQuantity& q : sig.quantities)
    if (q.series) f.panels.push_back(cyclePanel(g, q.title, q.unit, q.series));
  f.columns = static_cast<int>(std::min<size_t>(f.panels.size(), 3));
  return f;
}

Figure trunkTiltFigure(const GaitPair& g) {
  checkPair(g);
  Figure f;
  f.panels.push_back(cyclePanel(g, "Trunk lateral tilt (+ = right)", "tilt (deg)",
                                [](const GaitResult& r) -> Eigen::VectorXd { return kRadToDeg * r.thoraxTilt; }));
  return f;
}

Figure videoPanelsFigure(const GaitPair& g, const std::vector<std::string>& weakMuscles) {
  checkPair(g);
  const std::vector<std::string> weak = weakMuscles.empty() ? gmedMuscles(g) : weakMuscles;
  const std::string names = muscleSetLabel(weak);
  Figure f;
  f.columns = 3;
  f.panels.push_back(angularMomentumFigure(g).panels[0]);
  f.panels.back().title = "Frontal angular momentum";
  f.panels.push_back(cyclePanel(g, "Force of " + names, "force (N)",
                                [&](const GaitResult& r) { return groupForce(r, weak); }));
  f.panels.push_back(trunkTiltFigure(g).panels[0]);
  f.panels.back().title = "Trunk lateral tilt";
  for (PlotPanel& p : f.panels) p.legend = false;
  return f;
}

std::vector<ReportFigure> reportFigures(const GaitPair& g, const std::vector<std::string>& weakMuscles) {
  std::vector<ReportFigure> out;
  out.push_back({"fig4_cog_zmp", "COG and planned ZMP paths with the footprints, top view (cf. Fig. 4)",
                 cogZmpFigure(g), 1000, g.pathological ? 700 : 400});
  if (g.pathological) out.back().figure.columns = 1;
  out.push_back({"fig5_angular_momentum", "Angular momentum about the anterior axis (cf. Fig. 5a)",
                 angularMomentumFigure(g), 900, 520});
  out.push_back({"fig6_support_leg_forces", "Support-leg (right) muscle-group forces over the cycle (cf. Fig. 6)",
                 supportLegForcesFigure(g), 1400, 720, 0.8});
  // Fig. 7 follows the study: the weakened group and its signature (gluteus medius without one).
  const WeaknessSignature sig = weaknessSignature(weakMuscles);
  std::string caption = sig.group.empty() ? (weakMuscles.empty() ? "Gluteus medius" : "Weakened muscles' (" + muscleSetLabel(weakMuscles) + ")")
                                          : "Weakened " + sig.group + " (" + sig.label + ")";
  caption += " force, normal vs weak (cf. Fig. 7)";
  for (size_t i = 0; i < sig.quantities.size(); ++i)
    if (sig.quantities[i].series) caption += (i == 0 ? "; signature: " : ", ") + sig.quantities[i].title;
  Figure f7 = weakenedGroupFigure(g, weakMuscles);
  out.push_back({"fig7_weakened", caption, f7, 600 * f7.columns, 520});
  out.push_back({"trunk_tilt", "Trunk lateral tilt over the cycle", trunkTiltFigure(g), 900, 520});
  return out;
}

}  // namespace gaitapp
