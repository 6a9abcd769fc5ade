// Multi-cycle whole-body motion of the default normal-gait study: with the sagittal angular
// momentum constant adapted (docs/whole_body_ik.md, "Periodic motion") three cycles stay in
// range and settle on a periodic motion; with the EIPM's zero-mean constant the trunk drifts.
#include <cmath>

#include "core/common/registry.h"
#include "core/gait/plan_targets.h"
#include "core/study/study_spec.h"
#include "core/study/study_compile.h"
#include "example_study.h"
#include "max_error.h"
#include "test_support.h"

namespace gaitapp {
namespace {

struct PeriodicMotionTest : ::testing::Test {
  static void SetUpTestSuite() {
    const test::ExampleStudy& e = test::exampleStudy("normal_gait");
    study = &e.study;
    model = e.model.get();
    planner = e.planner.get();
    plan = planner->plan(e.p0).release();
  }
  // Three cycles; adapt: the constant re-estimated every half cycle during the first two.
  static WholeBodyMotion run(bool adapt, bool checkRanges) {
    const PipelineSettings ps = makePipelineSettings(*study, {});
    const double T = plan->cycleTime();
    PlanTargets tg(*model, *plan, ps.foot, 0, 3 * T);
    WholeBodyIkSettings s = ps.ik;
    s.checkRanges = checkRanges;
    if (adapt) {
      s.sagittalPeriod = T / 2;
      s.sagittalFreeze = 2 * T;
    } else {
      s.maxPositionError = 1;
      s.maxOrientationError = 10;
    }
    return solveWholeBodyMotion(*model, tg, 0, 3 * T, s);
  }
  // q at time t by cubic Hermite interpolation of the samples (q, u).
  static double qAt(const WholeBodyMotion& mo, double t, int i, double rate) {
    const int j = std::min(static_cast<int>(std::floor(t * rate + 1e-9)), static_cast<int>(mo.time.size()) - 2);
    const double h = mo.time[j + 1] - mo.time[j], x = (t - mo.time[j]) / h;
    return (2 * x * x * x - 3 * x * x + 1) * mo.q(j, i) + (x * x * x - 2 * x * x + x) * h * mo.u(j, i) +
           (-2 * x * x * x + 3 * x * x) * mo.q(j + 1, i) + (x * x * x - x * x) * h * mo.u(j + 1, i);
  }
  // Trunk pitch (pelvis_tilt + lumbar_extension) at time t, rad.
  static double pitch(const WholeBodyMotion& mo, double t, double rate) {
    return qAt(mo, t, model->coordinateIndex("pelvis_tilt"), rate) +
           qAt(mo, t, model->coordinateIndex("lumbar_extension"), rate);
  }
  static const StudySpec* study;
  static const Model* model;
  static const Planner* planner;
  static GaitPlan* plan;
};
const StudySpec* PeriodicMotionTest::study = nullptr;
const Model* PeriodicMotionTest::model = nullptr;
const Planner* PeriodicMotionTest::planner = nullptr;
GaitPlan* PeriodicMotionTest::plan = nullptr;

TEST_F(PeriodicMotionTest, AdaptedConstantGivesAPeriodicThirdCycle) {
  const WholeBodyMotion mo = run(true, true);  // throws if a coordinate leaves its range
  const double T = plan->cycleTime(), rate = study->sampleRate, stride = 2 * plan->stepLength();
  const int itx = model->coordinateIndex("pelvis_tx");
  // max |q(t) - q(t - T)| over the third cycle (pelvis_tx advances by one stride).
  test::MaxError worst;
  for (int k = 0; k < static_cast<int>(mo.time.size()); ++k) {
    if (mo.time[k] < 2 * T - 1e-9) continue;
    for (int i = 0; i < model->ncoord(); ++i)
      worst.add(std::abs(mo.q(k, i) - qAt(mo, mo.time[k] - T, i, rate) - (i == itx ? stride : 0)));
  }
  EXPECT_TRUE(worst.within(0.03));  // rad or m; measured 0.019 (arm flexion, the slowest mode)
  // The constant is fixed in the reported cycle, nonzero (the legs' loops about the COG).
  const double cLast = mo.sagittalOffset.back();
  for (int k = 0; k < static_cast<int>(mo.time.size()); ++k)
    if (mo.time[k] >= 2 * T - 1e-9) {
      EXPECT_DOUBLE_EQ(mo.sagittalOffset[k], cLast);
    }
  EXPECT_LT(cLast, -0.1);
  EXPECT_GT(cLast, -1.0);
  // Trunk pitch per half cycle in the last cycle: no drift left (< 0.5 deg).
  EXPECT_LT(std::abs(pitch(mo, 3 * T - 0.011, rate) - pitch(mo, 2 * T - 0.011, rate)), 0.5 * M_PI / 180);
}

TEST_F(PeriodicMotionTest, ZeroMeanConstantMakesTheTrunkDrift) {
  // The EIPM's zero-mean L_z: the hard momentum task forces a steady trunk rotation
  // (measured +12 deg of pitch from the first cycle to the second; adapted: < 1 deg).
  const WholeBodyMotion fixed = run(false, false), adapted = run(true, true);
  const double T = plan->cycleTime(), rate = study->sampleRate;
  const double driftFixed = pitch(fixed, 1.5 * T, rate) - pitch(fixed, 0.5 * T, rate);
  const double driftAdapted = pitch(adapted, 2.5 * T, rate) - pitch(adapted, 1.5 * T, rate);
  EXPECT_GT(std::abs(driftFixed), 5 * M_PI / 180);
  EXPECT_LT(std::abs(driftAdapted), 1 * M_PI / 180);
}

}  // namespace
}  // namespace gaitapp
