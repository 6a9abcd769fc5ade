#include "plugins/muscles/millard2012_muscle.h"

#include <cmath>

#include <gtest/gtest.h>

#include "plugins/builtin/register_builtins.h"
#include "max_error.h"
#include "test_support.h"
#include "tests/plugins/muscles/muscle_golden.h"

namespace gaitapp {
namespace {

const test::MuscleGolden& golden() {
  static const test::MuscleGolden g = test::readMuscleGolden(
      test::dataPath("muscles/millard_golden.tsv"), "Millard2012EquilibriumMuscle");
  return g;
}

double relErr(double got, double want, double scale) {
  return std::abs(got - want) / std::max(std::abs(want), 1e-12 * scale);
}

const SmoothSegmentedCurve& curveByName(const Millard2012Muscle& m, const std::string& n) {
  if (n == "fal") return m.activeForceLengthCurve();
  if (n == "fv") return m.forceVelocityCurve();
  if (n == "fpe") return m.fiberForceLengthCurve();
  return m.tendonForceLengthCurve();
}

TEST(Millard2012Muscle, CurvesMatchOpenSim) {
  Millard2012Muscle m(golden().specs.at("soleus_r"));
  ASSERT_GE(golden().curves.size(), 200u);
  test::MaxError worstV, worstD;
  for (const auto& c : golden().curves) {
    const SmoothSegmentedCurve& k = curveByName(m, c.curve);
    worstV.add(std::abs(k.value(c.x) - c.value));
    worstD.add(std::abs(k.derivative(c.x) - c.derivative) /
                                  std::max(1.0, std::abs(c.derivative)));
  }
  EXPECT_TRUE(worstV.within(1e-12));
  EXPECT_TRUE(worstD.within(1e-9));
  std::cout << "[ millard curves max abs err value " << worstV << ", derivative " << worstD
            << " ]\n";
}

TEST(Millard2012Muscle, ActiveMaxMatchesOpenSim) {
  test::MaxError worst;
  int nonzero = 0;
  for (const auto& st : golden().states) {
    Millard2012Muscle m(golden().specs.at(st.muscle));
    const double got = m.rigidTendonForce(st.lMT, st.vMT).activeMax;
    worst.add(relErr(got, st.activeMax, m.params().maxIsometricForce));
    nonzero += st.activeMax > 0;
  }
  EXPECT_GT(nonzero, 100);
  EXPECT_TRUE(worst.within(1e-9));
  std::cout << "[ millard activeMax max rel err " << worst << " ]\n";
}

TEST(Millard2012Muscle, PassiveMatchesOpenSimCurve) {
  test::MaxError worst;
  for (const auto& st : golden().states) {
    Millard2012Muscle m(golden().specs.at(st.muscle));
    worst.add(relErr(m.rigidTendonForce(st.lMT, st.vMT).passive, st.passive,
                                   m.params().maxIsometricForce));
  }
  EXPECT_TRUE(worst.within(1e-9));
}

TEST(Millard2012Muscle, ActivationRateMatchesOpenSim) {
  ASSERT_FALSE(golden().activations.empty());
  for (const auto& a : golden().activations) {
    Millard2012Muscle m(golden().specs.at(a.muscle));
    EXPECT_NEAR(m.activationRate(a.excitation, a.activation), a.rate,
                1e-12 * std::max(1.0, std::abs(a.rate)));
  }
}

// Default (empty) element: OpenSim 4.6 defaults, damped model.
ForceSpec defaultSpec() {
  ForceSpec s;
  s.type = "Millard2012EquilibriumMuscle";
  s.name = "m";
  return s;
}

TEST(Millard2012Muscle, CurvesHaveDocumentedValues) {
  Millard2012Muscle m(defaultSpec());
  const auto& fal = m.activeForceLengthCurve();
  const auto& fv = m.forceVelocityCurve();
  const auto& fpe = m.fiberForceLengthCurve();
  const auto& fse = m.tendonForceLengthCurve();
  EXPECT_NEAR(fal.value(1.0), 1.0, 1e-14);
  EXPECT_NEAR(fal.derivative(1.0), 0.0, 1e-12);
  EXPECT_NEAR(fal.value(0.4441), 0.0, 1e-14);  // damped model: minimum value 0
  EXPECT_NEAR(fal.value(1.8123), 0.0, 1e-14);
  EXPECT_NEAR(fv.value(0.0), 1.0, 1e-14);
  EXPECT_NEAR(fv.derivative(0.0), 5.0, 1e-10);  // isometric_slope
  EXPECT_NEAR(fv.value(-1.0), 0.0, 1e-14);
  EXPECT_NEAR(fv.value(1.0), 1.4, 1e-14);
  EXPECT_NEAR(fv.derivative(-0.9), 0.25, 1e-10);  // concentric_slope_near_vmax
  EXPECT_NEAR(fv.derivative(0.9), 0.15, 1e-10);   // eccentric_slope_near_vmax
  EXPECT_NEAR(fpe.value(1.0), 0.0, 1e-14);
  EXPECT_NEAR(fpe.value(1.7), 1.0, 1e-14);
  EXPECT_NEAR(fpe.derivative(1.7), 2.0 / 0.7, 1e-9);
  EXPECT_NEAR(fse.value(1.0), 0.0, 1e-14);
  EXPECT_NEAR(fse.value(1.049), 1.0, 1e-12);
  EXPECT_NEAR(fse.derivative(1.049), 1.375 / 0.049, 1e-9);
  EXPECT_NEAR(fse.value(1.049 - (1.0 / 3.0) / (1.375 / 0.049)), 2.0 / 3.0, 1e-12);  // toe end
}

TEST(Millard2012Muscle, CurvesAreMonotoneWhereTheyShouldBe) {
  Millard2012Muscle m(defaultSpec());
  auto increasing = [](const SmoothSegmentedCurve& c, double a, double b) {
    double prev = c.value(a);
    for (double x = a; x <= b; x += (b - a) / 500) {
      const double v = c.value(x);
      if (v < prev - 1e-14) return false;
      prev = v;
    }
    return true;
  };
  EXPECT_TRUE(increasing(m.forceVelocityCurve(), -1.5, 1.5));
  EXPECT_TRUE(increasing(m.fiberForceLengthCurve(), 0.8, 2.0));
  EXPECT_TRUE(increasing(m.tendonForceLengthCurve(), 0.95, 1.1));
  EXPECT_TRUE(increasing(m.activeForceLengthCurve(), 0.3, 1.0));
  EXPECT_TRUE(increasing(m.forceVelocityInverseCurve(), -0.1, 1.6));
}

TEST(Millard2012Muscle, DerivativesAreContinuousAtSegmentJoins) {
  Millard2012Muscle m(defaultSpec());
  for (const SmoothSegmentedCurve* c :
       {&m.activeForceLengthCurve(), &m.forceVelocityCurve(), &m.fiberForceLengthCurve(),
        &m.tendonForceLengthCurve()}) {
    std::vector<double> joins = {c->xBegin(), c->xEnd()};
    for (int i = 0; i + 1 < c->segments(); ++i) joins.push_back(c->join(i));
    for (double x : joins) {
      const double h = 1e-9;
      EXPECT_NEAR(c->value(x - h), c->value(x + h), 1e-7) << x;
      EXPECT_NEAR(c->derivative(x - h), c->derivative(x + h), 1e-5) << x;
    }
  }
}

TEST(Millard2012Muscle, DerivativeMatchesFiniteDifference) {
  Millard2012Muscle m(defaultSpec());
  const auto& fv = m.forceVelocityCurve();
  for (double x = -0.97; x < 0.97; x += 0.0731) {
    const double h = 1e-6;
    EXPECT_NEAR(fv.derivative(x), (fv.value(x + h) - fv.value(x - h)) / (2 * h), 1e-6) << x;
  }
}

TEST(Millard2012Muscle, InverseCurveInvertsItsOwnForceVelocityCurve) {
  // OpenSim builds the inverse from an fv curve whose end slopes are half the "near" slopes,
  // so it inverts that curve exactly and the muscle's fv curve only approximately.
  const SmoothSegmentedCurve f = makeForceVelocityCurve(0.125, 0.25, 5, 0.075, 0.15, 1.4, 0.6, 0.9);
  const SmoothSegmentedCurve inv = f.inverse();
  for (double v = -1.3; v <= 1.3; v += 0.05) EXPECT_NEAR(inv.value(f.value(v)), v, 1e-12) << v;
  Millard2012Muscle m(defaultSpec());
  for (double v = -0.85; v <= 0.85; v += 0.05) {
    EXPECT_NEAR(m.forceVelocityInverseCurve().value(f.value(v)), v, 1e-12);
    EXPECT_NEAR(m.forceVelocityInverseCurve().value(m.forceVelocityCurve().value(v)), v, 0.03);
  }
}

TEST(Millard2012Muscle, DampedFiberVelocityBalancesTheTendon) {
  Millard2012Muscle m(golden().specs.at("vas_int_r"));
  const auto& p = m.params();
  const double lMT = 0.26, a = 0.3;
  for (double lN : {0.7, 1.0, 1.2}) {
    const double lM = lN * p.optimalFiberLength;
    const double v = m.fiberVelocity(lMT, 0, a, lM);
    const double vN = v / (p.maxContractionVelocity * p.optimalFiberLength);
    const double h = p.optimalFiberLength * std::sin(p.pennationAngleAtOptimal);
    const double cosPhi = std::sqrt(1 - h * h / (lM * lM));
    const double fiber = p.maxIsometricForce * cosPhi *
                         (a * m.activeForceLengthCurve().value(lN) * m.forceVelocityCurve().value(vN) +
                          m.fiberForceLengthCurve().value(lN) + m.fiberDamping() * vN);
    EXPECT_NEAR(fiber, m.tendonForce(lMT, lM), 1e-8 * p.maxIsometricForce) << lN;
  }
}

TEST(Millard2012Muscle, UndampedModelUsesTheInverseCurve) {
  ForceSpec s = golden().specs.at("soleus_r");
  s.properties.values["fiber_damping"] = PropertyValue{"0", 3};
  Millard2012Muscle m(s);
  EXPECT_EQ(m.fiberDamping(), 0.0);
  // Undamped elastic-tendon model lifts the fal floor to 0.1.
  EXPECT_NEAR(m.activeForceLengthCurve().value(0.2), 0.1, 1e-14);
  const auto& p = m.params();
  const double lMT = 0.31, lM = p.optimalFiberLength, a = 0.5;
  const double vN = m.fiberVelocity(lMT, 0, a, lM) / (p.maxContractionVelocity * lM);
  const double cosPhi = std::cos(p.pennationAngleAtOptimal);
  const double fv = (m.tendonForce(lMT, lM) / p.maxIsometricForce / cosPhi -
                     m.fiberForceLengthCurve().value(1.0)) / (a * m.activeForceLengthCurve().value(1.0));
  EXPECT_NEAR(m.forceVelocityInverseCurve().value(fv), vN, 1e-12);
}

TEST(Millard2012Muscle, BadParametersThrowAtTheirLine) {
  ForceSpec s = golden().specs.at("soleus_r");
  s.properties.values["optimal_fiber_length"] = PropertyValue{"0", 17};
  try {
    Millard2012Muscle m(s);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, 17);
  }
  s = golden().specs.at("soleus_r");
  s.properties.values["tendon_slack_length"] = PropertyValue{"-0.1", 9};
  EXPECT_THROW(Millard2012Muscle{s}, InputError);
  s = golden().specs.at("soleus_r");
  s.properties.values["FiberForceLengthCurve.curviness"] = PropertyValue{"1.5", 11};
  EXPECT_THROW(Millard2012Muscle{s}, InputError);
}

TEST(Millard2012Muscle, RegisteredWithDocumentedParameters) {
  Registry reg;
  registerBuiltins(reg);
  ASSERT_TRUE(reg.muscles.has("Millard2012EquilibriumMuscle"));
  for (const auto& d : reg.muscles.info("Millard2012EquilibriumMuscle").params) {
    EXPECT_FALSE(d.meaning.empty()) << d.name;
    EXPECT_FALSE(d.unit.empty()) << d.name;
    EXPECT_FALSE(d.defaultValue.empty()) << d.name;
  }
  auto m = reg.muscles.create("Millard2012EquilibriumMuscle", {}, golden().specs.at("soleus_r"));
  EXPECT_EQ(m->typeName(), "Millard2012EquilibriumMuscle");
}

}  // namespace
}  // namespace gaitapp
