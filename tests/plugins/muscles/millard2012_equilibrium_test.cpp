// Millard2012EquilibriumMuscle's fiber-tendon equilibrium for static optimization with
// compliant tendons (plugins/muscles/millard2012_equilibrium.cpp): against OpenSim 4.6's
// computeFiberEquilibrium on eight Rajagopal2016 muscles (tests/data/muscles/
// millard_equilibrium_golden.tsv, tools/make_millard_equilibrium_golden.py), the residual of
// the equilibrium at the root, and dF/da against a central difference.
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include <gtest/gtest.h>

#include "max_error.h"
#include "plugins/muscles/millard2012_muscle.h"
#include "test_support.h"
#include "tests/plugins/muscles/muscle_golden.h"

namespace gaitapp {
namespace {

struct EqRow {
  std::string muscle;
  double lMT = 0, a = 0, fiberLength = 0, tendonForce = 0, fiberForce = 0;
};

struct EqGolden {
  test::MuscleGolden params;
  std::vector<EqRow> rows;
};

const EqGolden& golden() {
  static const EqGolden g = [] {
    EqGolden out;
    const std::string path = test::dataPath("muscles/millard_equilibrium_golden.tsv");
    out.params = test::readMuscleGolden(path, "Millard2012EquilibriumMuscle");
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream is(line);
      std::string kind;
      is >> kind;
      if (kind != "eq") continue;
      EqRow r;
      is >> r.muscle >> r.lMT >> r.a >> r.fiberLength >> r.tendonForce >> r.fiberForce;
      out.rows.push_back(r);
    }
    return out;
  }();
  return g;
}

TEST(Millard2012Equilibrium, GoldenFileHoldsEightMuscles) {
  EXPECT_EQ(golden().params.specs.size(), 8u);
  EXPECT_EQ(golden().rows.size(), 320u);
}

// Our two sides of the equilibrium at OpenSim's fiber length equal OpenSim's (its
// getTendonForce; the static fiber force from its curves): this does not depend on OpenSim's
// solver tolerance. Our root is OpenSim's up to that tolerance: OpenSim's Newton stops at a
// static residual R_os of up to 3e-5 N (1e-8 F0), and the distance between the roots is
// R_os / (dr/dl) (a central difference of our residual) to 1e-11 F0.
TEST(Millard2012Equilibrium, MatchesOpenSimComputeFiberEquilibrium) {
  test::MaxError tendon, fiber, length, explained, osResidual;
  for (const EqRow& r : golden().rows) {
    const Millard2012Muscle m(golden().params.specs.at(r.muscle));
    const double f0 = m.params().maxIsometricForce, l0 = m.params().optimalFiberLength;
    const auto at = m.fiberTendonForces(r.lMT, 0, r.a, r.fiberLength);
    auto where = [&] { return r.muscle + " lMT " + std::to_string(r.lMT) + " a " + std::to_string(r.a); };
    tendon.add((at.tendon - r.tendonForce) / f0, where);
    fiber.add((at.fiberAlongTendon - r.fiberForce) / f0, where);
    const TendonEquilibrium e = m.tendonEquilibrium(r.lMT, 0, r.a, -1);
    ASSERT_FALSE(e.atMinFiberLength) << where();
    length.add((e.fiberLength - r.fiberLength) / l0, where);
    const double h = 1e-7 * l0;
    auto resid = [&](double l) {
      const auto x = m.fiberTendonForces(r.lMT, 0, r.a, l);
      return (x.fiberAlongTendon - x.tendon) / f0;
    };
    const double drdl = (resid(e.fiberLength + h) - resid(e.fiberLength - h)) / (2 * h);
    const double rOs = (r.fiberForce - r.tendonForce) / f0;
    osResidual.add(rOs, where);
    explained.add((r.fiberLength - e.fiberLength) * drdl - rOs, where);
  }
  std::cout << "vs OpenSim at its fiber length: tendon force / F0 " << tendon << ", static fiber force along tendon / F0 "
            << fiber << "\n  roots: fiber length / l0 " << length << "; OpenSim's residual / F0 " << osResidual
            << "; root distance x dr/dl - OpenSim's residual " << explained << "\n";
  EXPECT_TRUE(tendon.within(1e-9));
  EXPECT_TRUE(fiber.within(1e-9));
  EXPECT_TRUE(explained.within(1e-11));
  EXPECT_TRUE(length.within(1e-8));
}

// Residual at the root, and dF/da against a central difference of the solved F(a), at
// moving states (vMT != 0: the rigid-tendon fiber velocity enters fv and the damping).
TEST(Millard2012Equilibrium, ResidualAndDerivativeAtMovingStates) {
  test::MaxError residual, slope;
  int n = 0, slack = 0;
  for (const auto& [name, spec] : golden().params.specs) {
    const Millard2012Muscle m(spec);
    const auto& p = m.params();
    const double ca = std::cos(p.pennationAngleAtOptimal);
    for (double s : {0.7, 1.0, 1.25})
      for (double v : {-0.5, 0.0, 0.4})  // in l0 vmax
        for (double a : {0.03, 0.2, 0.55, 0.95}) {
          const double lMT = 1.01 * p.tendonSlackLength + s * p.optimalFiberLength * ca;
          const double vMT = v * p.optimalFiberLength * p.maxContractionVelocity;
          const TendonEquilibrium e = m.tendonEquilibrium(lMT, vMT, a, -1);
          if (e.atMinFiberLength) continue;
          ++n;
          auto where = [&] { return name + " s " + std::to_string(s) + " v " + std::to_string(v) + " a " + std::to_string(a); };
          const auto at = m.fiberTendonForces(lMT, vMT, a, e.fiberLength);
          EXPECT_NEAR(at.tendon, e.force, 1e-12 * p.maxIsometricForce);
          residual.add((at.fiberAlongTendon - at.tendon) / p.maxIsometricForce, where);
          const double da = 1e-5;
          const double fd = (m.tendonEquilibrium(lMT, vMT, a + da, -1).force -
                             m.tendonEquilibrium(lMT, vMT, a - da, -1).force) / (2 * da);
          slope.add((e.dForceDa - fd) / p.maxIsometricForce, where);
          EXPECT_GE(e.dForceDa, 0) << where();
          // Fast shortening: the damping force beta vN < 0 can exceed the active and passive
          // fiber force, so the tendon goes slack (F = 0, dF/da = 0) at low activation.
          slack += e.force == 0;
        }
  }
  std::cout << n << " states (" << slack << " with a slack tendon): equilibrium residual / F0 " << residual << ", dF/da - central difference / F0 " << slope
            << "\n";
  EXPECT_GT(n, 250);
  EXPECT_LT(slack, n / 4);
  EXPECT_TRUE(residual.within(1e-12));
  EXPECT_TRUE(slope.within(1e-6));
}

// A warm guess does not change the root; the force grows with activation.
TEST(Millard2012Equilibrium, GuessOnlySeedsTheSearch) {
  const Millard2012Muscle m(golden().params.specs.at("soleus_r"));
  const auto& p = m.params();
  const double lMT = 1.02 * p.tendonSlackLength + p.optimalFiberLength;
  const TendonEquilibrium cold = m.tendonEquilibrium(lMT, 0.05, 0.4, -1);
  for (double g : {0.6, 0.9, 1.1, 1.5}) {
    const TendonEquilibrium warm = m.tendonEquilibrium(lMT, 0.05, 0.4, g * p.optimalFiberLength);
    EXPECT_NEAR(warm.fiberLength, cold.fiberLength, 1e-14);
    EXPECT_NEAR(warm.force, cold.force, 1e-9);
  }
  EXPECT_GT(m.tendonEquilibrium(lMT, 0.05, 0.6, -1).force, cold.force);
  EXPECT_TRUE(m.hasCompliantTendon());
}

}  // namespace
}  // namespace gaitapp
