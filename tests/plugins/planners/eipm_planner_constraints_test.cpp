// The eipm planner's constraints g(p) >= 0 (docs/eipm.md 3.6-3.7) on the GMED study's planner:
// hard ones are exactly where plan(p) throws, the ZMP support margin matches the EIPM's own ZMP,
// and the pelvis residual moment of the pipeline appears where the ZMP margin goes negative.
#include <cmath>
#include <cstdio>
#include <random>

#include "core/common/error.h"
#include "core/gait/gait_pipeline.h"
#include "core/gait/plan_targets.h"
#include "core/plan/eipm.h"
#include "core/study/study_spec.h"
#include "core/study/study_compile.h"
#include "example_study.h"
#include "max_error.h"
#include "test_support.h"

namespace gaitapp {
namespace {

struct EipmConstraintsTest : ::testing::Test {
  static void SetUpTestSuite() {
    const test::ExampleStudy& e = test::exampleStudy("gmed_weakness");
    study = &e.study;
    model = e.model.get();
    planner = e.planner.get();
  }
  static Eigen::VectorXd initialP() { return test::exampleStudy("gmed_weakness").p0; }
  static int index(const std::string& name) {
    for (size_t j = 0; j < planner->constraints().size(); ++j)
      if (planner->constraints()[j].name == name) return static_cast<int>(j);
    ADD_FAILURE() << "no constraint " << name;
    return 0;
  }
  static bool plans(const Eigen::VectorXd& p) {
    try {
      planner->plan(p);
      return true;
    } catch (const InputError&) {
      return false;
    }
  }
  static const StudySpec* study;
  static const Model* model;
  static const Planner* planner;
};
const StudySpec* EipmConstraintsTest::study = nullptr;
const Model* EipmConstraintsTest::model = nullptr;
const Planner* EipmConstraintsTest::planner = nullptr;

TEST_F(EipmConstraintsTest, HardMarginsArePositiveExactlyWhereThePlannerPlans) {
  const auto& info = planner->constraints();
  ASSERT_EQ(info.size(), 7u);  // no arc profile in this study
  std::mt19937 rng(3);
  int fail = 0;
  for (int n = 0; n < 600; ++n) {
    // Anywhere within the planner's bounds, widened by half their range.
    Eigen::VectorXd p = initialP();
    for (size_t i = 0; i < planner->parameters().size(); ++i) {
      const auto& q = planner->parameters()[i];
      const double w = q.upper - q.lower;
      p[i] = std::uniform_real_distribution<double>(std::max(q.lower - 0.5 * w, i >= 3 ? 0.05 : -1.0), q.upper + 0.5 * w)(rng);
    }
    Eigen::VectorXd g;
    planner->constraintValues(p, g);
    ASSERT_EQ(g.size(), 7);
    bool hardOk = true;
    for (int j = 0; j < 7; ++j) {
      ASSERT_TRUE(std::isfinite(g[j])) << info[j].name;
      if (info[j].hard) hardOk = hardOk && g[j] + info[j].clearance > 0;
    }
    const bool ok = plans(p);
    EXPECT_EQ(ok, hardOk) << p.transpose();
    fail += !ok;
  }
  EXPECT_GT(fail, 50);
  EXPECT_LT(fail, 550);
  std::printf("600 p around the bounds: %d without a plan, all flagged by a hard margin <= 0\n", fail);
}

// With constant height and c_y = 1 the ZMP implied by the planned force and moment is the
// EIPM's own (sampleEipm's zmp): the margin from it, over a fine grid, is the constraint's.
TEST_F(EipmConstraintsTest, ZmpSupportMarginIsTheEipmZmpsDistanceFromTheFootLine) {
  StudySpec s = *study;
  s.planner.values.erase("vertical_amplitude");
  auto flat = makeStudyPlanner(s, *model, test::builtinRegistry());
  const Eigen::VectorXd p = initialP();
  Eigen::VectorXd g;
  flat->constraintValues(p, g);
  // The same settings through the core EIPM.
  EipmParams e;
  e.height = s.planner.getDouble("height", e.height);
  e.stepLength = s.planner.getDouble("step_length", e.stepLength);
  e.pivotHeight = s.planner.getDouble("pivot_height", e.pivotHeight);
  // Foot points, mass and gravity as the study sets them (core/study/study_compile.cpp).
  const FootMeasures fm = measureFoot(*model);
  e.heel = fm.heel + 0.01;
  e.toe = fm.ball + 0.25 * (fm.tip - fm.ball);
  e.metatarsal = fm.ball + 0.005;
  e.mass = model->totalMass();
  e.gravity = model->spec().gravity.norm();
  e.xOto = p[0], e.xHr = p[1], e.xOic = p[2], e.vOto = p[3], e.s = p[4], e.cY = p[5];
  const EipmPlan plan = planEipm(e);
  const double lateral = 0.5 * plan.stepWidth, back = e.toe, front = e.stepLength + e.heel;
  test::MaxError worst;
  for (int k = 0; k < 20000; ++k) {
    const double t = plan.events[2] + (plan.events[4] - plan.events[2]) * k / 20000.0;
    const EipmSample smp = sampleEipm(plan, t);
    // EIPM frame: the right (stance) foot at y = -lateral, the left one at +lateral.
    const double u = std::min(1.0, std::max(0.0, (smp.zmp.x() - back) / (front - back)));
    worst.add(std::abs(smp.zmp.y() - (-lateral + 2 * lateral * u)));
  }
  const double halfWidth = PipelineSettings{}.footHalfWidth;
  const int j = index("zmp_support");
  EXPECT_NEAR(g[j] + 0.01, halfWidth - worst.value(), 5e-5);
  std::printf("zmp_support margin %.5f m (plugin, 2 x 24 samples of the implied ZMP) vs %.5f m (EIPM ZMP, 20000)\n",
              g[j] + 0.01, halfWidth - worst.value());
}

// The pelvis residual moment of the pipeline: ~0 where the ZMP stays 1 cm inside the
// double-support polygon, several N m where it leaves it (the session-4 GMED optimum).
TEST_F(EipmConstraintsTest, PelvisResidualMomentAppearsWhereTheZmpLeavesTheSupport) {
  GaitPipeline pipeline(*model, *planner, makePipelineSettings(*study, {}));
  PipelineWorkspace ws(pipeline);
  const int j = index("zmp_support");
  // Two waddling gaits (wide steps, c_y < 1) on the 0.52 m step: the GMED study's optimum
  // (session 4, after the retune), and a nearby p whose double-support ZMP leaves the support.
  Eigen::VectorXd inside(6), outside(6);
  inside << -0.12038, 0.14944, 0.25538, 1.16064, 0.11874, 0.50088;
  outside << -0.14376, 0.1362, 0.26617, 1.2725, 0.11223, 0.46044;
  for (const Eigen::VectorXd& p : {inside, outside}) {
    Eigen::VectorXd g;
    planner->constraintValues(p, g);
    const GaitResult r = pipeline.evaluate(p, ws);
    std::printf("zmp_support margin %+.4f m: pelvis residual %.3f N, %.3f N m\n", g[j] + 0.01,
                r.maxPelvisResidualForce, r.maxPelvisResidualMoment);
    if (g[j] >= 0) EXPECT_LT(r.maxPelvisResidualMoment, 0.5);
    else EXPECT_GT(r.maxPelvisResidualMoment, 2.0);
  }
  Eigen::VectorXd g;
  planner->constraintValues(inside, g);
  EXPECT_GE(g[j], 0.0);
  planner->constraintValues(outside, g);
  EXPECT_LT(g[j] + 0.01, 0.0);
}

}  // namespace
}  // namespace gaitapp
