#include "core/report/gait_series.h"

#include <algorithm>
#include <limits>

#include "core/common/error.h"
#include "core/render/render_fixture.h"
#include "synthetic_gait.h"
#include "tests/max_error.h"

namespace gaitapp {
namespace {

// The synthetic gait (tests/core/report/synthetic_gait.h): right foot centred at x = 0.1
// from 0 to 60 %, left at x = step + 0.1 from 50 % to 110 % (wrapping), step = 0.6875 m.
constexpr double kT = 1.1, kSpeed = 1.25, kStride = kSpeed * kT, kStep = kStride / 2;

TEST(GaitSeries, PeriodAdvanceAndFramesOfTheSyntheticCycle) {
  const GaitResult r = test::syntheticGait(test::bundledModel(), false);
  EXPECT_DOUBLE_EQ(cyclePeriod(r), kT);
  EXPECT_EQ(framesPerCycle(r), 110);  // frames at i T / n, none repeats the first
  EXPECT_NEAR(cycleAdvance(r).x(), kStride, 1e-12);
  // Without a speed the advance comes from the COG (which moves at the same speed).
  GaitResult noSpeed = r;
  noSpeed.speed = 0;
  EXPECT_NEAR(cycleAdvance(noSpeed).x(), kStride, 1e-9);
  // A cycle whose last frame repeats the first has one frame less per period.
  GaitResult closed = r;
  closed.cycleTime = r.motion.time[109] - r.motion.time[0];
  EXPECT_EQ(framesPerCycle(closed), 109);
  EXPECT_NEAR(cyclePercent(r)[55], 50.0, 1e-9);
}

TEST(GaitSeries, StepsSitAtTheMeanCentreOfPressureAndMergeAcrossTheCycleEnd) {
  const GaitResult r = test::syntheticGait(test::bundledModel(), false);
  const std::vector<Step> steps = cycleSteps(r);
  ASSERT_EQ(steps.size(), 2u);  // the left stance at 0-10 % is the end of the one from 50 %
  for (const Step& s : steps) {
    const double expected = s.print.right ? 0.1 : kStep + 0.1;
    // COP runs heel-to-toe (centre +- 0.1 m) linearly: its mean is the centre, to one sample.
    EXPECT_NEAR(s.print.center.x(), expected, 0.2 / 66) << (s.print.right ? "right" : "left");
    EXPECT_NEAR(s.print.center.z(), s.print.right ? 0.09 : -0.09, 1e-12);
    EXPECT_EQ(s.startFrame, s.print.right ? 0 : 55);
  }
}

TEST(GaitSeries, PlaybackLoopsTheCycleAndAdvancesByOneStridePerCycle) {
  const GaitResult r = test::syntheticGait(test::bundledModel(), false);
  const double dt = kT / 110;
  PlaybackFrame f = playbackAt(r, 2 * kT + 55 * dt + 0.3 * dt);
  EXPECT_EQ(f.cycle, 2);
  EXPECT_EQ(f.frame, 55);
  EXPECT_NEAR(f.shift.x(), 2 * kStride, 1e-12);
  EXPECT_NEAR(f.percent, 50, 1e-9);
  // Just before the end of a period the nearest frame is frame 0 of the next cycle.
  f = playbackAt(r, kT - 0.2 * dt);
  EXPECT_EQ(f.cycle, 1);
  EXPECT_EQ(f.frame, 0);
  // The body is moved by the shift: pelvis_tx of the state = sample + shift.
  const Model& model = test::bundledModel();
  const GaitModelMap map = mapToModel(model, r, "pelvis_tx");
  Eigen::VectorXd q, a;
  f = playbackAt(r, 3 * kT + 10 * dt);
  playbackState(model, r, map, f, q, a);
  EXPECT_NEAR(q[model.coordinateIndex("pelvis_tx")], r.motion.q(10, model.coordinateIndex("pelvis_tx")) + 3 * kStride,
              1e-12);
  EXPECT_EQ(a.size(), model.nmuscle());
  EXPECT_GE(a.minCoeff(), 0);
  EXPECT_LE(a.maxCoeff(), 1);
}

TEST(GaitSeries, OverlayHasOneForcePerStanceFootAndATrailOfFootprints) {
  const GaitResult r = test::syntheticGait(test::bundledModel(), true);
  const std::vector<Step> steps = cycleSteps(r);
  const double dt = kT / 110;
  // 55 % (frame 60... 0.55 T): double support, both feet loaded.
  PlaybackFrame f = playbackAt(r, kT + 60 * dt);
  SceneOverlay o = playbackOverlay(r, steps, f);
  EXPECT_EQ(o.forces.size(), 2u);
  ASSERT_TRUE(o.zmp.has_value());
  EXPECT_NEAR(o.zmp->x(), r.zmpPlan(60, 0) + kStride, 1e-12);
  // Footprints of cycles -1 and 0 (4) and this cycle's right and left (started at 0 and 50 %).
  EXPECT_EQ(o.footprints.size(), 6u);
  // At 20 % only the right foot is down, and this cycle's left step has not begun.
  f = playbackAt(r, kT + 22 * dt);
  o = playbackOverlay(r, steps, f);
  EXPECT_EQ(o.forces.size(), 1u);
  EXPECT_EQ(o.footprints.size(), 5u);
  EXPECT_NEAR(o.forces[0].cop.x(), r.feet[0].cop(22, 0) + kStride, 1e-12);
}

TEST(GaitSeries, GroupForceSumsTheNamedMuscles) {
  const GaitResult r = test::syntheticGait(test::bundledModel(), false);
  ASSERT_EQ(supportLegGroups(r).size(), 8u);
  EXPECT_EQ(supportLegGroups(r)[4].label, "GMED");
  const Eigen::VectorXd gmed = groupForce(r, supportLegGroups(r)[4].muscles);
  const auto col = [&](const char* name) {
    return r.muscleForce.col(std::find(r.muscleNames.begin(), r.muscleNames.end(), name) - r.muscleNames.begin());
  };
  EXPECT_NEAR(test::maxAbs(gmed - col("glut_med1_r") - col("glut_med2_r") - col("glut_med3_r")), 0, 1e-12);
  for (const MuscleGroup& g : supportLegGroups(r)) EXPECT_NO_THROW(groupForce(r, g.muscles)) << g.label;
  EXPECT_THROW(groupForce(r, {"no_such_muscle"}), InputError);
}

TEST(GaitSeries, ValidationNamesTheBadField) {
  GaitResult r = test::syntheticGait(test::bundledModel(), false);
  r.cog.conservativeResize(50, 3);
  try {
    validateGaitResult(r, "normal gait");
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("normal gait: cog is 50 x 3, expected 110 x 3"), std::string::npos) << e.what();
  }
  r = test::syntheticGait(test::bundledModel(), false);
  r.activation(3, 4) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(validateGaitResult(r, "x"), InputError);
  r = test::syntheticGait(test::bundledModel(), false);
  r.motion.coordinates[0] = "no_such_coordinate";
  EXPECT_THROW(mapToModel(test::bundledModel(), r, "pelvis_tx"), InputError);
}

}  // namespace
}  // namespace gaitapp

namespace gaitapp {
namespace {

TEST(GaitSeries, MuscleSetLabelNamesAGroupByItsMusclesInAnyOrder) {
  EXPECT_EQ(muscleSetLabel({"glut_med3_r", "glut_med1_r", "glut_med2_r"}), "GMED");
  EXPECT_EQ(muscleSetLabel({"glut_med1_r", "glut_med2_r"}), "glut_med1_r +1 more");
  EXPECT_EQ(muscleSetLabel({"soleus_r"}), "SOL");
  EXPECT_EQ(muscleSetLabel({"tib_ant_r"}), "tib_ant_r");
}

}  // namespace
}  // namespace gaitapp
