// weaknessSignature: which group a weakness is and the numbers of its clinical criteria,
// checked against the same quantities computed here from the synthetic gait's columns.
#include "core/gait/weakness_signature.h"

#include <gtest/gtest.h>

#include "core/render/render_fixture.h"
#include "core/report/synthetic_gait.h"
#include "test_support.h"

namespace gaitapp {
namespace {

TEST(WeaknessSignature, TheFiveGroupsAreRecognisedByTheirMuscles) {
  EXPECT_EQ(weaknessSignature({"glut_med1_r", "glut_med2_r", "glut_min1_l"}).group, "hip abductors");
  EXPECT_EQ(weaknessSignature({"glut_max1_r", "glut_max2_l"}).group, "gluteus maximus");
  EXPECT_EQ(weaknessSignature({"vas_med_r", "vas_lat_l"}).group, "vasti");
  EXPECT_EQ(weaknessSignature({"soleus_r", "med_gas_l"}).group, "plantarflexors");
  EXPECT_EQ(weaknessSignature({"iliacus_r", "psoas_l"}).group, "hip flexors");
  // The majority decides; no group: no signature.
  EXPECT_EQ(weaknessSignature({"vas_med_r", "vas_int_r", "glut_max1_r"}).group, "vasti");
  EXPECT_EQ(weaknessSignature({"rect_fem_r"}).group, "");
  EXPECT_TRUE(weaknessSignature({}).quantities.empty());
  // The right-leg muscles that are weakened (those of the group when only the left ones are).
  EXPECT_EQ(weaknessSignature({"vas_med_r", "vas_lat_l"}).rightMuscles, std::vector<std::string>{"vas_med_r"});
  EXPECT_EQ(weaknessSignature({"psoas_l"}).rightMuscles, (std::vector<std::string>{"iliacus_r", "psoas_r"}));
}

TEST(WeaknessSignature, LoadingResponseIsTheDoubleSupportAfterRightContact) {
  // Synthetic stance: right 0..60 %, left 50..110 %: right contact at frame 0, left toe off
  // at 10 % (the last frame with both feet down).
  const GaitResult r = test::syntheticGait(test::bundledModel(), false, 100);
  int leftOff = 0;
  while (r.stance[leftOff + 1][1]) ++leftOff;
  ASSERT_GE(leftOff, 9);
  ASSERT_LE(leftOff, 10);
  EXPECT_FALSE(r.stance[99][0]);
  const std::vector<int> lr = loadingResponseFrames(r);
  ASSERT_EQ(static_cast<int>(lr.size()), leftOff + 1);
  EXPECT_EQ(lr.front(), 0);
  EXPECT_EQ(lr.back(), leftOff);
}

TEST(WeaknessSignature, CriteriaNumbersAreTheGaitsOwn) {
  GaitResult r = test::syntheticGait(test::bundledModel(), false, 100);
  const Model& model = test::bundledModel();
  r.tau.setZero(r.nframe(), model.ncoord());
  const int knee = model.coordinateIndex("knee_angle_r"), hipAdd = model.coordinateIndex("hip_adduction_r");
  for (int i = 0; i < r.nframe(); ++i) r.tau(i, knee) = 50.0 * std::sin(0.1 * i), r.tau(i, hipAdd) = -0.7 * i;
  // Vasti: peak knee flexion (deg) and extension moment over the first double support.
  double flex = -1e9, ext = -1e9;
  for (int i = 0; r.stance[i][0] && r.stance[i][1]; ++i)
    flex = std::max(flex, -r.motion.q(i, knee) * 180 / M_PI), ext = std::max(ext, r.tau(i, knee));
  const WeaknessSignature vasti = weaknessSignature({"vas_med_r"});
  ASSERT_EQ(vasti.quantities.size(), 2u);
  EXPECT_EQ(vasti.quantities[0].key, "loading_response_peak_knee_flexion_deg");
  EXPECT_NEAR(vasti.quantities[0].value(r), flex, 1e-12);
  EXPECT_NEAR(vasti.quantities[1].value(r), ext, 1e-12);
  EXPECT_GT(ext, 30);  // the window is not the whole cycle's peak (50)
  EXPECT_LT(ext, 49);
  // Hip abductors: the tilt range (deg) and the peak abduction moment (-hip_adduction_r).
  const WeaknessSignature abd = weaknessSignature({"glut_med1_r"});
  ASSERT_EQ(abd.quantities.size(), 3u);
  EXPECT_NEAR(abd.quantities[0].value(r), (r.thoraxTilt.maxCoeff() - r.thoraxTilt.minCoeff()) * 180 / M_PI, 1e-12);
  EXPECT_NEAR(abd.quantities[2].value(r), 0.7 * (r.nframe() - 1), 1e-9);
  // Plantarflexors: step length and speed are the plan's.
  const WeaknessSignature pf = weaknessSignature({"soleus_r"});
  EXPECT_EQ(pf.quantities[1].value(r), r.stepLength);
  EXPECT_EQ(pf.quantities[2].value(r), r.speed);
}

}  // namespace
}  // namespace gaitapp
