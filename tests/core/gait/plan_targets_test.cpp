// PlanTargets: the planner's centroidal plan and the footstep keyframes as whole-body IK
// targets, on the eipm planner built as a study builds it (core/study/study_compile).
#include "core/gait/plan_targets.h"

#include <cstdio>

#include "core/common/error.h"
#include "core/study/study_spec.h"
#include "core/study/study_compile.h"
#include "max_error.h"
#include "test_support.h"

namespace gaitapp {
namespace {

struct PlanTargetsTest : ::testing::Test {
  static void SetUpTestSuite() {
    model = loadModel(test::sourceDir() + "/models/osim/komura2004_29dof86.osim", test::builtinRegistry()).release();
  }
  static Model* model;

  // The planner of a study with the given eipm settings (name -> value).
  static std::unique_ptr<Planner> planner(const std::vector<std::pair<std::string, double>>& settings) {
    StudySpec s;
    s.plannerType = "eipm";
    for (const auto& kv : settings) s.planner.values[kv.first] = PropertyValue{std::to_string(kv.second), 1};
    return makeStudyPlanner(s, *model, test::builtinRegistry());
  }
  static Eigen::VectorXd initialP(const Planner& pl) {
    Eigen::VectorXd p(pl.parameters().size());
    for (size_t i = 0; i < pl.parameters().size(); ++i) p[i] = pl.parameters()[i].value;
    return p;
  }
};
Model* PlanTargetsTest::model = nullptr;

// The default study's walk (examples/normal_gait/study.xml).
const std::vector<std::pair<std::string, double>> kWalk = {
    {"height", 0.93}, {"vertical_amplitude", 0.03}, {"step_length", 0.55}, {"pivot_height", 0.15},
    {"x_oto", -0.12}, {"x_hr", 0.12}, {"x_oic", 0.26}, {"v_oto", 1.2}, {"s", 0.065}, {"c_y", 1.0}};

TEST_F(PlanTargetsTest, CentroidalTargetsAreThePlansAndFeetFollowTheSupport) {
  auto pl = planner(kWalk);
  auto plan = pl->plan(initialP(*pl));
  const PlanTargets tg(*model, *plan, FootMotionParams{}, 0.0, plan->cycleTime());
  TaskTargets out;
  PlanSample s;
  for (double t : {0.05, 0.3, 0.7}) {
    tg.eval(t, out);
    plan->sample(t, s);
    EXPECT_EQ(out.cog, s.cog);
    EXPECT_EQ(out.cogAcc, s.cogAcc);
    EXPECT_EQ(out.angMom, s.angMom);
    EXPECT_EQ(out.angMomRate, s.angMomRate);
    EXPECT_EQ(out.feet[0].stance, s.stance[0]) << t;
    EXPECT_EQ(out.feet[1].stance, s.stance[1]) << t;
  }
  // Right foot in stance in the first half's single support, left in the second's.
  const double h = 0.5 * plan->cycleTime();
  tg.eval(0.1, out);
  EXPECT_TRUE(out.feet[0].stance);
  EXPECT_FALSE(out.feet[1].stance);
  tg.eval(h + 0.1, out);
  EXPECT_FALSE(out.feet[0].stance);
  EXPECT_TRUE(out.feet[1].stance);
}

TEST_F(PlanTargetsTest, WholeBodyIkFollowsAnEipmCycle) {
  auto pl = planner(kWalk);
  auto plan = pl->plan(initialP(*pl));
  const PlanTargets tg(*model, *plan, FootMotionParams{}, 0.0, plan->cycleTime());
  const WholeBodyMotion mo = solveWholeBodyMotion(*model, tg, 0.0, plan->cycleTime());
  WholeBodyIkData w(*model, WholeBodyIkSettings{});
  double hPeak = 0;
  test::MaxError cog;
  test::MaxError foot;
  test::MaxError h;
  for (int k = 0; k < mo.time.size(); ++k) {
    const TaskErrors e =
        wholeBodyTaskErrors(*model, w, tg, mo.time[k], mo.q.row(k).transpose(), mo.u.row(k).transpose());
    cog.add(e.cog.norm());
    foot.add(e.footPos[0].norm());
    foot.add(e.footPos[1].norm());
    h.add(std::abs(e.angMom.x()));
    h.add(std::abs(e.angMom.z()));
    hPeak = std::max({hPeak, std::abs(w.targets.angMom.x()), std::abs(w.targets.angMom.z())});
  }
  std::printf("EIPM cycle %.3f s (%.2f m/s): cog %.3g m, feet %.3g m, h %.3g of peak %.3g; %.1f ms\n",
              plan->cycleTime(), plan->speed(), cog.value(), foot.value(), h.value(), hPeak, 1e3 * mo.wallSeconds);
  EXPECT_TRUE(cog.within(1e-3));
  EXPECT_TRUE(foot.within(1e-3));
  EXPECT_TRUE(h.within(0.01 * hPeak));
}

// The EIPM's own defaults (H = 0.97 m, L = 0.68 m) are out of the bundled model's reach: a
// named error, not a NaN (docs/whole_body_ik.md, "COG height").
TEST_F(PlanTargetsTest, DefaultEipmPlanIsOutOfReachAndSaysWhere) {
  auto pl = planner({});
  auto plan = pl->plan(initialP(*pl));
  const PlanTargets tg(*model, *plan, FootMotionParams{}, 0.0, plan->cycleTime());
  try {
    solveWholeBodyMotion(*model, tg, 0.0, plan->cycleTime());
    FAIL() << "expected a NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("whole-body IK"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gaitapp
