// The report follows the study (issue 18, point 5): Fig. 7 and its caption show the weakened
// group and its signature quantities; an infeasible result is marked in index.html.
#include <gtest/gtest.h>

#include "core/render/render_fixture.h"
#include "core/report/gait_figures.h"
#include "core/report/report.h"
#include "synthetic_gait.h"
#include "test_support.h"

namespace gaitapp {
namespace {

const ReportFigure& fig7(const std::vector<ReportFigure>& figures) {
  for (const ReportFigure& f : figures)
    if (f.stem == "fig7_weakened") return f;
  throw std::runtime_error("no fig7_weakened");
}

std::vector<std::string> titles(const Figure& f) {
  std::vector<std::string> t;
  for (const PlotPanel& p : f.panels) t.push_back(p.title);
  return t;
}

TEST(WeakenedFigure, Fig7ShowsTheWeakenedGroupAndItsSignature) {
  const GaitResult normal = test::syntheticGait(test::bundledModel(), false);
  const GaitResult weak = test::syntheticGait(test::bundledModel(), true);
  const GaitPair g{&normal, &weak};
  const ReportFigure vasti = fig7(reportFigures(g, {"vas_med_r", "vas_int_r", "vas_lat_r", "vas_med_l"}));
  EXPECT_NE(vasti.caption.find("Weakened vasti (VAS)"), std::string::npos) << vasti.caption;
  EXPECT_NE(vasti.caption.find("Knee extension moment (right)"), std::string::npos) << vasti.caption;
  EXPECT_EQ(titles(vasti.figure), (std::vector<std::string>{"VAS force (VAS, right)", "Knee flexion (right)",
                                                            "Knee extension moment (right)"}));
  const ReportFigure gmax = fig7(reportFigures(g, {"glut_max1_r", "glut_max2_r", "glut_max3_r"}));
  EXPECT_NE(gmax.caption.find("gluteus maximus"), std::string::npos) << gmax.caption;
  EXPECT_EQ(gmax.figure.panels.size(), 3u);
  EXPECT_EQ(gmax.figure.panels[1].title, "Trunk pitch (pelvis tilt + lumbar extension, + = back)");
  // The series of the signature panels are the gaits' (normal solid, weak second).
  EXPECT_EQ(gmax.figure.panels[2].series.size(), 2u);
  // Without a weakness: the paper's Fig. 7, gluteus medius.
  const ReportFigure none = fig7(reportFigures(GaitPair{&normal, nullptr}));
  EXPECT_NE(none.caption.find("Gluteus medius force"), std::string::npos) << none.caption;
  EXPECT_EQ(none.figure.panels.size(), 1u);
  EXPECT_NE(none.caption.find("Gluteus medius"), std::string::npos);
  // A set outside the five groups: its label, no signature.
  const ReportFigure rf = fig7(reportFigures(g, {"rect_fem_r"}));
  EXPECT_EQ(rf.figure.panels.size(), 1u);
  EXPECT_NE(rf.caption.find("Weakened muscles' (RF) force"), std::string::npos) << rf.caption;
}

TEST(WeakenedFigure, AnInfeasibleResultIsMarkedInTheIndex) {
  const GaitResult normal = test::syntheticGait(test::bundledModel(), false);
  ReportInput in(test::bundledModel(), normal, nullptr);
  const std::string feasible = reportHtml(in, {}, false, "gait.mp4", "poster.png");
  EXPECT_EQ(feasible.find("Status: infeasible"), std::string::npos);
  in.infeasibility = {"knee_angle_r: reserves 17.0 % of its peak torque 62.1 N m (limit 5 %)"};
  const std::string html = reportHtml(in, {}, false, "gait.mp4", "poster.png");
  EXPECT_NE(html.find("Status: infeasible"), std::string::npos);
  EXPECT_NE(html.find("<li>knee_angle_r: reserves 17.0 % of its peak torque 62.1 N m (limit 5 %)</li>"), std::string::npos);
}

}  // namespace
}  // namespace gaitapp
