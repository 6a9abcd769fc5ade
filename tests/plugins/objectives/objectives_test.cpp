// The objective plugins against integrals computed by hand.
#include <cmath>

#include "core/common/registry.h"
#include "core/objective/objective.h"
#include "test_support.h"

namespace gaitapp {
namespace {

// Four muscles, two driven rows, nframe samples on [0, T].
GaitResult gait(int nframe, double T) {
  GaitResult r;
  r.motion.time = Eigen::VectorXd::LinSpaced(nframe, 0.0, T);
  r.muscleNames = {"glut_med1_r", "glut_med2_r", "glut_med1_l", "soleus_r"};
  r.maxIsometricForce = Eigen::Vector4d(800, 700, 800, 3500);
  r.muscleForce = Eigen::MatrixXd::Zero(nframe, 4);
  r.drivenCoordinates = {"hip_adduction_r", "knee_angle_r"};
  r.reserve = Eigen::MatrixXd::Zero(nframe, 2);
  return r;
}

ObjectiveContext context(std::vector<int> weakened = {0, 1}) {
  ObjectiveContext c;
  c.muscleNames = {"glut_med1_r", "glut_med2_r", "glut_med1_l", "soleus_r"};
  c.weakenedMuscles = std::move(weakened);
  c.weakenedCoordinates = {"pelvis_tilt", "hip_flexion_r", "hip_adduction_r"};
  return c;
}

PropertyMap props(std::map<std::string, std::string> kv) {
  PropertyMap p;
  p.loc = SourceLoc{"study.xml", 40, "objective"};
  int line = 41;
  for (auto& [k, v] : kv) p.values[k] = PropertyValue{v, line++};
  return p;
}

std::unique_ptr<Objective> make(const std::string& type, const PropertyMap& p, const ObjectiveContext& c = context()) {
  auto o = test::builtinRegistry().objectives.create(type, p.loc, p);
  o->bind(c);
  return o;
}

// F(t) = a + b t^2 on a uniform grid of step h over [0, T]: the trapezoidal rule gives
// a T + b (T^3/3 + h^2 T/6) (the rule's error for t^2 is h^2 T / 6, by hand).
TEST(MuscleForceIntegral, TrapezoidOfAQuadraticInTimeMatchesTheHandFormula) {
  const int n = 11;
  const double T = 1.2, h = T / (n - 1), a = 150, b = 40;
  GaitResult r = gait(n, T);
  for (int i = 0; i < n; ++i) {
    const double t = r.motion.time[i];
    r.muscleForce(i, 0) = a + b * t * t;
    r.muscleForce(i, 1) = 2 * (a + b * t * t);
    r.muscleForce(i, 3) = 1e4;  // not selected
  }
  const double one = a * T + b * (T * T * T / 3 + h * h * T / 6);
  EXPECT_NEAR(make("muscle_force_integral", props({}))->evaluate(r), 3 * one, 1e-10);
  EXPECT_NEAR(make("muscle_force_integral", props({{"muscles", "glut_med1_r"}}))->evaluate(r), one, 1e-10);
  EXPECT_NEAR(make("muscle_force_integral", props({{"normalize", "true"}}))->evaluate(r), 3 * one / T, 1e-10);
}

TEST(MuscleForceIntegral, GlobPatternsSelectMusclesOnce) {
  GaitResult r = gait(3, 1.0);
  r.muscleForce.col(0).setConstant(1);
  r.muscleForce.col(1).setConstant(10);
  r.muscleForce.col(2).setConstant(100);
  r.muscleForce.col(3).setConstant(1000);
  EXPECT_DOUBLE_EQ(make("muscle_force_integral", props({{"muscles", "glut_med*_r"}}))->evaluate(r), 11);
  EXPECT_DOUBLE_EQ(make("muscle_force_integral", props({{"muscles", "glut_med* glut_med1_?"}}))->evaluate(r), 111);
  EXPECT_DOUBLE_EQ(make("muscle_force_integral", props({{"muscles", "*_r"}}))->evaluate(r), 1011);
}

TEST(MuscleForceIntegral, PatternMatchingNothingIsAnErrorAtItsLine) {
  PropertyMap p = props({{"muscles", "glut_med*_r gmed_x*"}});
  try {
    make("muscle_force_integral", p);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("study.xml:41"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'gmed_x*'"), std::string::npos) << e.what();
  }
}

TEST(MuscleForceIntegral, WithoutMusclesOrWeaknessIsAnError) {
  EXPECT_THROW(make("muscle_force_integral", props({}), context({})), InputError);
}

// sum (F/F0)^2 with F = k F0 constant: the integral is sum k^2 T.
TEST(MuscleStress, ConstantStressIntegratesToSumOfSquaresTimesT) {
  GaitResult r = gait(5, 0.8);
  const double k[4] = {0.1, 0.2, 0.3, 0.4};
  for (int m = 0; m < 4; ++m) r.muscleForce.col(m).setConstant(k[m] * r.maxIsometricForce[m]);
  EXPECT_NEAR(make("muscle_stress", props({}))->evaluate(r), (0.01 + 0.04 + 0.09 + 0.16) * 0.8, 1e-14);
  EXPECT_NEAR(make("muscle_stress", props({{"muscles", "soleus_r"}}))->evaluate(r), 0.16 * 0.8, 1e-14);
}

// Reserve ramp tau(t) = 5 t on row 0, -3 on row 1 over [0, 1], 3 samples (h = 0.5):
// trapezoid of (5t)^2 = 0.25 (0 + 2*6.25 + 25) = 9.375; of |5t| = 2.5; row 1: 9 and 3.
TEST(ReservePenalty, SquaredAndAbsoluteAgainstHandTrapezoids) {
  GaitResult r = gait(3, 1.0);
  for (int i = 0; i < 3; ++i) {
    r.reserve(i, 0) = 5 * r.motion.time[i];
    r.reserve(i, 1) = -3;
  }
  EXPECT_NEAR(make("reserve_penalty", props({}))->evaluate(r), 9.375 + 9, 1e-12);
  EXPECT_NEAR(make("reserve_penalty", props({{"norm", "abs"}}))->evaluate(r), 2.5 + 3, 1e-12);
  EXPECT_NEAR(make("reserve_penalty", props({{"scale", "2"}}))->evaluate(r), (9.375 + 9) / 4, 1e-12);
  EXPECT_THROW(make("reserve_penalty", props({{"norm", "cubic"}})), InputError);
}

// Only the rows the weakened muscles cross (hip_adduction_r here, not knee_angle_r).
TEST(MuscleCapacityPenalty, CountsOnlyTheWeakenedMusclesCoordinates) {
  GaitResult r = gait(3, 1.0);
  r.reserve.col(0).setConstant(2);
  r.reserve.col(1).setConstant(7);
  EXPECT_NEAR(make("muscle_capacity_penalty", props({}))->evaluate(r), 4, 1e-14);
  EXPECT_THROW(make("muscle_capacity_penalty", props({}), context({})), InputError);
}

// The pelvis coordinates' generalized forces only, moments / moment_scale and forces /
// force_scale, squared; hip torques do not count.
TEST(PelvisResidualPenalty, SquaredPelvisMomentsAndForcesOverTheirScales) {
  GaitResult r = gait(3, 1.0);
  r.motion.coordinates = {"pelvis_tilt", "pelvis_tx", "hip_flexion_r"};
  r.tau = Eigen::MatrixXd::Zero(3, 3);
  r.tau.col(0).setConstant(2);    // N m
  r.tau.col(1).setConstant(7.4);  // N
  r.tau.col(2).setConstant(100);  // a joint torque, not a residual
  EXPECT_NEAR(make("pelvis_residual_penalty", props({}))->evaluate(r), 4 + 4, 1e-12);
  EXPECT_NEAR(make("pelvis_residual_penalty", props({{"moment_scale", "2"}, {"force_scale", "7.4"}}))->evaluate(r), 2,
              1e-12);
  EXPECT_THROW(make("pelvis_residual_penalty", props({{"force_scale", "0"}})), InputError);
}

TEST(ObjectivePlugins, AreRegisteredWithDocumentedParameters) {
  for (const char* name :
       {"muscle_force_integral", "muscle_stress", "reserve_penalty", "muscle_capacity_penalty", "pelvis_residual_penalty"}) {
    ASSERT_TRUE(test::builtinRegistry().objectives.has(name)) << name;
    const PluginInfo& info = test::builtinRegistry().objectives.info(name);
    EXPECT_FALSE(info.summary.empty());
    EXPECT_FALSE(info.params.empty());
    for (const auto& d : info.params) {
      EXPECT_FALSE(d.meaning.empty()) << name << "." << d.name;
      EXPECT_FALSE(d.unit.empty()) << name << "." << d.name;
      EXPECT_FALSE(d.defaultValue.empty()) << name << "." << d.name;
    }
  }
}

}  // namespace
}  // namespace gaitapp
