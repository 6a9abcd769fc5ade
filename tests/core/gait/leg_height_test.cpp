// The COG height from the legs and the stance knee in single support (core/gait/leg_height.h,
// core/gait/stance_knee.h; docs/eipm.md "Height from the legs", docs/whole_body_ik.md "The
// stance knee in single support").
#include "core/gait/leg_height.h"

#include <cmath>

#include "core/gait/gait_pipeline.h"
#include "core/model/model_data.h"
#include "core/study/study_compile.h"
#include "example_study.h"
#include "test_support.h"
#include "tests/max_error.h"

namespace gaitapp {
namespace {

constexpr double kDeg = M_PI / 180;

TEST(StanceKnee, PassesItsKnotsWithZeroRateAndIsSmooth) {
  const StanceKnee k;
  EXPECT_NEAR(k.at(0.0), k.ic * kDeg, 1e-15);
  EXPECT_NEAR(k.at(k.peakAt), k.peak * kDeg, 1e-15);
  EXPECT_NEAR(k.at(k.minAt), k.min * kDeg, 1e-15);
  EXPECT_NEAR(k.at(1.0), k.to * kDeg, 1e-15);
  EXPECT_NEAR(k.at(-0.3), k.ic * kDeg, 1e-15);  // before the contact: the contact's flexion
  double th, thd, thdd;
  for (double s : {0.0, k.peakAt, k.minAt, 1.0}) {
    k.at(s, th, thd, thdd);
    EXPECT_NEAR(thd, 0.0, 1e-12) << s;
    EXPECT_NEAR(thdd, 0.0, 1e-9) << s;
  }
  // Rates are the derivatives of the angle (central differences), across the knots too.
  const double d = 1e-6;
  test::MaxError e1, e2;
  for (double s = 0.003; s < 1; s += 0.0071) {
    double a, ad, add, b, bd, bdd;
    k.at(s - d, a, ad, add);
    k.at(s + d, b, bd, bdd);
    k.at(s, th, thd, thdd);
    e1.add(std::abs((b - a) / (2 * d) - thd));
    e2.add(std::abs((bd - ad) / (2 * d) - thdd));
    EXPECT_NEAR(th, k.at(s), 1e-15);
  }
  EXPECT_TRUE(e1.within(1e-6));
  EXPECT_TRUE(e2.within(1e-3));
}

TEST(LegLength, LongestNearStraightAndShorterWithFlexion) {
  const test::ExampleStudy& e = test::exampleStudy("normal_gait");
  const LegLength leg = measureLegLength(*e.model);
  // Straight: the hip-to-ankle distance of the default pose (measured here independently).
  ModelData d(*e.model);
  setCoordinates(*e.model, d, e.model->defaultCoordinates());
  auto origin = [&](const char* b) {
    return e.model->matter().getMobilizedBody(e.model->bodies()[e.model->bodyIndex(b)].mobod).getBodyOriginLocation(d.state);
  };
  EXPECT_NEAR(leg.at(0), (origin("femur_r") - origin("talus_r")).norm(), 1e-12);
  // The knee's moving centre (gait2392's tibia translation splines) puts the longest leg at
  // about 2 deg of flexion; beyond 3 deg it shortens monotonically.
  size_t longest = 0;
  for (size_t i = 1; i < leg.length.size(); ++i) {
    if (leg.length[i] > leg.length[longest]) longest = i;
    if (leg.flexion[i] > 3 * kDeg) {
      EXPECT_LT(leg.length[i], leg.length[i - 1]) << i;
    }
  }
  EXPECT_LE(leg.flexion[longest], 3 * kDeg);
  // Near extension the length hardly changes (why the stance knee is a task of its own).
  std::printf("leg length: straight %.4f m, 8 deg %.4f m, 20 deg %.4f m\n", leg.at(0), leg.at(8 * kDeg), leg.at(20 * kDeg));
  EXPECT_LT(leg.at(0) - leg.at(8 * kDeg), 0.002);
  EXPECT_GT(leg.at(0) - leg.at(20 * kDeg), 0.005);
}

// The normal gait with the height from the legs: the pipeline measures the height once,
// deterministically; in single support the stance knee follows its target.
TEST(HeightFromLegs, StanceKneeFollowsItsTargetInSingleSupport) {
  const test::ExampleStudy& e = test::exampleStudy("normal_gait");
  PipelineSettings ps = makePipelineSettings(e.study, {});
  ps.heightFromLegs = StanceKnee{};
  const GaitPipeline a(*e.model, *e.planner, ps), b(*e.model, *e.planner, ps);
  ASSERT_TRUE(a.heightFromLegs() && b.heightFromLegs());
  EXPECT_EQ(a.heightFromLegs()->mean, b.heightFromLegs()->mean);
  EXPECT_EQ(a.heightFromLegs()->cosines, b.heightFromLegs()->cosines);
  EXPECT_EQ(a.heightFromLegs()->sines, b.heightFromLegs()->sines);
  // A variant given the measured height reuses it instead of measuring again.
  PipelineSettings reuse = ps;
  reuse.measuredHeight = a.heightFromLegs();
  const GaitPipeline c(*e.model, *e.planner, reuse);
  EXPECT_EQ(c.heightFromLegs().get(), a.heightFromLegs().get());
  PipelineWorkspace ws(a);
  const GaitResult r = a.evaluate(e.p0, ws);
  // In mid single support (the middle third between other-toe-off and opposite contact, where
  // the knee row carries the height), the stance knee within 2 deg of its target; its smallest
  // stance flexion near the target's minimum.
  const StanceKnee k;
  const int knee[2] = {e.model->coordinateIndex("knee_angle_r"), e.model->coordinateIndex("knee_angle_l")};
  test::MaxError err;
  double smallest[2] = {1e9, 1e9};
  for (int s = 0; s < 2; ++s)
    for (const StanceKeyframes& ph : e.planner->plan(e.p0)->stancePhases(s, 0, r.cycleTime)) {
      for (int i = 0; i < r.motion.nframe(); ++i) {
        const double t = r.motion.time[i], sigma = (t - ph.tIc) / (ph.tTo - ph.tIc);
        if (sigma < 0.35 || sigma > 0.7) continue;
        const double flex = -r.motion.q(i, knee[s]);
        err.add(std::abs(flex - k.at(sigma)) / kDeg);
        smallest[s] = std::min(smallest[s], flex / kDeg);
      }
    }
  std::printf("stance knee vs target in mid single support: max %.2f deg; smallest flexion r %.1f l %.1f deg\n",
              err.value(), smallest[0], smallest[1]);
  EXPECT_TRUE(err.within(2.0));
  for (double m : smallest) EXPECT_LT(m, k.min + 2.0);
  // The knee carries the height only in single support: the COG height still follows the
  // plan (the measured height) to a few millimetres.
  EXPECT_LT(r.comMaxError, 0.005);
}

}  // namespace
}  // namespace gaitapp
