#include "plugins/muscles/thelen2003_muscle.h"

#include <cmath>

#include <gtest/gtest.h>

#include "plugins/builtin/register_builtins.h"
#include "max_error.h"
#include "test_support.h"
#include "tests/plugins/muscles/muscle_golden.h"

namespace gaitapp {
namespace {

const test::MuscleGolden& golden() {
  static const test::MuscleGolden g =
      test::readMuscleGolden(test::dataPath("muscles/thelen_golden.tsv"), "Thelen2003Muscle");
  return g;
}

// Relative error, with an absolute floor of 1e-12 F0 for values near zero.
double relErr(double got, double want, double f0) {
  return std::abs(got - want) / std::max(std::abs(want), 1e-12 * f0);
}

TEST(Thelen2003Muscle, GoldenHasEnoughMusclesAndStates) {
  EXPECT_GE(golden().specs.size(), 12u);
  EXPECT_GE(golden().states.size(), 400u);
}

TEST(Thelen2003Muscle, ActiveMaxMatchesOpenSim) {
  test::MaxError worst;
  int nonzero = 0;
  for (const auto& st : golden().states) {
    Thelen2003Muscle m(golden().specs.at(st.muscle));
    const double got = m.rigidTendonForce(st.lMT, st.vMT).activeMax;
    worst.add(relErr(got, st.activeMax, m.params().maxIsometricForce));
    nonzero += st.activeMax > 0;
  }
  EXPECT_GT(nonzero, 100);
  EXPECT_TRUE(worst.within(1e-9));
  std::cout << "[ thelen activeMax max rel err " << worst << " ]\n";
}

TEST(Thelen2003Muscle, PassiveMatchesOpenSimPennation) {
  test::MaxError worst;
  for (const auto& st : golden().states) {
    Thelen2003Muscle m(golden().specs.at(st.muscle));
    worst.add(relErr(m.rigidTendonForce(st.lMT, st.vMT).passive, st.passive,
                                   m.params().maxIsometricForce));
  }
  EXPECT_TRUE(worst.within(1e-12));
}

TEST(Thelen2003Muscle, ActivationRateMatchesOpenSim) {
  ASSERT_FALSE(golden().activations.empty());
  for (const auto& a : golden().activations) {
    Thelen2003Muscle m(golden().specs.at(a.muscle));
    EXPECT_NEAR(m.activationRate(a.excitation, a.activation), a.rate,
                1e-12 * std::max(1.0, std::abs(a.rate)))
        << a.muscle << " u=" << a.excitation << " a=" << a.activation;
  }
}

TEST(Thelen2003Muscle, CurvesHavePublishedProperties) {
  const ForceSpec& spec = golden().specs.at("soleus_r");
  Thelen2003Muscle m(spec);
  const double e0 = spec.properties.requireDouble("FmaxMuscleStrain");
  const double eT = spec.properties.requireDouble("FmaxTendonStrain");
  EXPECT_DOUBLE_EQ(m.activeForceLength(1.0), 1.0);
  EXPECT_NEAR(m.passiveForceLength(1 + e0), 1.0, 1e-14);
  EXPECT_EQ(m.passiveForceLength(0.99), 0.0);
  EXPECT_NEAR(m.tendonForceLength(1 + eT), 1.0, 1e-14);
  EXPECT_EQ(m.tendonForceLength(1.0), 0.0);
  EXPECT_NEAR(m.forceVelocity(1.0, 1.0, 0.0), 1.0, 1e-12);
  // At a = 1 the concentric asymptote (zero force) is reached at dlceN = -1.
  EXPECT_NEAR(m.normFiberVelocity(1.0, 1.0, 0.0), -1.0, 1e-15);
  EXPECT_NEAR(m.forceVelocity(1.0, 1.0, -1.0), 0.0, 1e-9);
}

TEST(Thelen2003Muscle, ForceVelocityIsMonotoneAndInvertsTheVelocityRelation) {
  Thelen2003Muscle m(golden().specs.at("vas_int_r"));
  for (double a : {0.05, 0.4, 1.0}) {
    double prev = -1;
    for (double v = -1.2; v <= 1.2; v += 0.01) {
      const double fv = m.forceVelocity(a, 0.8, v);
      EXPECT_GT(fv, prev - 1e-15) << "a=" << a << " v=" << v;
      prev = fv;
      if (fv > 0) {
        EXPECT_NEAR(m.normFiberVelocity(a, 0.8, a * 0.8 * fv), v, 1e-9);
      }
    }
  }
}

TEST(Thelen2003Muscle, TendonCurveIsC1AtToe) {
  Thelen2003Muscle m(golden().specs.at("soleus_r"));
  const double e0 = 0.033, e3 = std::exp(3.0);
  const double xToe = 1 + 99 * e0 * e3 / (166 * e3 - 67), h = 1e-7;
  EXPECT_NEAR(m.tendonForceLength(xToe - 1e-12), m.tendonForceLength(xToe + 1e-12), 1e-9);
  const double left = (m.tendonForceLength(xToe) - m.tendonForceLength(xToe - h)) / h;
  const double right = (m.tendonForceLength(xToe + h) - m.tendonForceLength(xToe)) / h;
  EXPECT_NEAR(left, right, 1e-4 * right);
}

TEST(Thelen2003Muscle, FiberVelocityBalancesTheTendon) {
  Thelen2003Muscle m(golden().specs.at("soleus_r"));
  const auto& p = m.params();
  const double lMT = 0.31, a = 0.4;
  for (double lN : {0.8, 1.0, 1.15}) {
    const double lM = lN * p.optimalFiberLength;
    const double v = m.fiberVelocity(lMT, 0.0, a, lM);
    const double cosPhi = std::sqrt(1 - std::pow(p.optimalFiberLength * std::sin(p.pennationAngleAtOptimal) / lM, 2));
    const double fal = m.activeForceLength(lN);
    const double fv = m.forceVelocity(a, fal, v / (p.maxContractionVelocity * p.optimalFiberLength));
    const double fiber = p.maxIsometricForce * (a * fal * fv + m.passiveForceLength(lN)) * cosPhi;
    EXPECT_NEAR(fiber, m.tendonForce(lMT, lM), 1e-6 * p.maxIsometricForce) << lN;
  }
}

TEST(Thelen2003Muscle, NonPositiveForceThrowsAtItsLine) {
  ForceSpec spec = golden().specs.at("soleus_r");
  spec.properties.values["max_isometric_force"] = PropertyValue{"-5", 42};
  try {
    Thelen2003Muscle m(spec);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, 42);
    EXPECT_NE(std::string(e.what()).find("max_isometric_force"), std::string::npos) << e.what();
  }
  spec = golden().specs.at("soleus_r");
  spec.properties.values["pennation_angle_at_optimal"] = PropertyValue{"1.6", 7};
  EXPECT_THROW(Thelen2003Muscle{spec}, InputError);
}

TEST(Thelen2003Muscle, RegisteredWithDocumentedParameters) {
  Registry reg;
  registerBuiltins(reg);
  ASSERT_TRUE(reg.muscles.has("Thelen2003Muscle"));
  const auto& info = reg.muscles.info("Thelen2003Muscle");
  EXPECT_GE(info.params.size(), 15u);
  for (const auto& d : info.params) {
    EXPECT_FALSE(d.meaning.empty()) << d.name;
    EXPECT_FALSE(d.unit.empty()) << d.name;
    EXPECT_FALSE(d.defaultValue.empty()) << d.name;
  }
  auto m = reg.muscles.create("Thelen2003Muscle", {}, golden().specs.at("rect_fem_r"));
  EXPECT_EQ(m->typeName(), "Thelen2003Muscle");
  EXPECT_DOUBLE_EQ(m->params().maxIsometricForce, 1169);
}

}  // namespace
}  // namespace gaitapp
