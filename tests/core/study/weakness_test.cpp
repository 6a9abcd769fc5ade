// Resolving a <weakness> against the bundled model's muscles.
#include "core/study/weakness.h"

#include <algorithm>

#include "core/common/registry.h"
#include "test_support.h"

namespace gaitapp {
namespace {

struct WeaknessTest : ::testing::Test {
  static void SetUpTestSuite() {
    model = loadModel(test::sourceDir() + "/models/osim/komura2004_29dof86.osim", test::builtinRegistry()).release();
  }
  static std::vector<std::string> names() {
    std::vector<std::string> n;
    for (const auto& m : model->muscles()) n.push_back(m.name);
    return n;
  }
  static Model* model;
};
Model* WeaknessTest::model = nullptr;

WeaknessSpec spec(std::vector<std::string> patterns, WeaknessMode mode, double strength) {
  WeaknessSpec w;
  w.patterns = std::move(patterns);
  w.mode = mode;
  w.strength = strength;
  w.loc = SourceLoc{"waddle.xml", 12, "weakness"};
  return w;
}

TEST_F(WeaknessTest, WeakenScalesTheMaxIsometricForceOfTheMatchedMusclesOnly) {
  const Weakness w = resolveWeakness(spec({"glut_med*_r"}, WeaknessMode::kWeaken, 0.4), names());
  EXPECT_EQ(w.names, (std::vector<std::string>{"glut_med1_r", "glut_med2_r", "glut_med3_r"}));
  ASSERT_EQ(static_cast<int>(w.forceScale.size()), model->nmuscle());
  for (int m = 0; m < model->nmuscle(); ++m) {
    const bool weak = std::count(w.muscles.begin(), w.muscles.end(), m) > 0;
    EXPECT_EQ(w.forceScale[m], weak ? 0.4 : 1.0) << model->muscles()[m].name;
  }
  EXPECT_EQ(w.soForceScale(), w.forceScale);
  EXPECT_NE(w.describe().find("40 % (F0 x 0.4"), std::string::npos) << w.describe();
}

TEST_F(WeaknessTest, DeactivateKeepsFullStrength) {
  const Weakness w = resolveWeakness(spec({"glut_med1_?", "glut_med2_l"}, WeaknessMode::kDeactivate, 1), names());
  EXPECT_EQ(w.names, (std::vector<std::string>{"glut_med1_r", "glut_med1_l", "glut_med2_l"}));
  for (double a : w.forceScale) EXPECT_EQ(a, 1.0);
  EXPECT_TRUE(w.soForceScale().empty());
}

TEST_F(WeaknessTest, APatternMatchingNothingNamesThePatternAndTheLine) {
  try {
    resolveWeakness(spec({"glut_med*_r", "gluteus_medius*"}, WeaknessMode::kWeaken, 0.5), names());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("waddle.xml:12"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'gluteus_medius*'"), std::string::npos) << e.what();
  }
}

// The gluteus medius crosses the hip only: three hip coordinates of its side.
TEST_F(WeaknessTest, CoordinatesCrossedByTheGluteusMedius) {
  const Weakness w = resolveWeakness(spec({"glut_med*_r"}, WeaknessMode::kDeactivate, 1), names());
  const ObjectiveContext c = objectiveContext(*model, w);
  EXPECT_EQ(c.weakenedMuscles, w.muscles);
  EXPECT_EQ(c.weakenedCoordinates, (std::vector<std::string>{"hip_flexion_r", "hip_adduction_r", "hip_rotation_r"}));
  // The soleus crosses the ankle and subtalar joints, not the knee.
  const auto sol = weaknessCoordinates(*model, {model->muscleIndex("soleus_r")});
  EXPECT_EQ(sol, (std::vector<std::string>{"ankle_angle_r", "subtalar_angle_r"}));
}

}  // namespace
}  // namespace gaitapp
