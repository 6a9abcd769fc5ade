// The tree-recursion system Jacobian against Simbody's calcSystemJacobian and against body
// velocities; its allocation count and timing next to Simbody's alternatives.
#include "core/model/system_jacobian.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>

#include <gtest/gtest.h>

#include "core/model/model_data.h"
#include "max_error.h"
#include "test_support.h"

namespace gaitapp {
namespace {

// Sets a seeded random pose (q in range, u in +-2) and realizes Velocity.
void randomPose(const Model& model, ModelData& d, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::VectorXd q(model.ncoord()), u(model.ncoord());
  for (int i = 0; i < model.ncoord(); ++i) {
    const CoordinateInfo& c = model.coordinates()[i];
    q[i] = c.rangeMax > c.rangeMin ? c.rangeMin + unit(rng) * (c.rangeMax - c.rangeMin) : c.defaultValue;
    u[i] = 4 * unit(rng) - 2;
  }
  setCoordinatesAndSpeeds(model, d, q, u);
}

double perCall(const std::function<void()>& fn) {
  double best = 1e300;
  for (int rep = 0; rep < 5; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < 200; ++i) fn();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / 200);
  }
  return best;
}

void compareWithSimbody(const std::string& path) {
  auto model = loadModel(path, test::builtinRegistry());
  ModelData d(*model);
  const SimTK::SimbodyMatterSubsystem& matter = model->matter();
  std::mt19937 rng(11);
  SimTK::Matrix_<SimTK::SpatialVec> J, Js;
  double scale = 0;
  test::MaxError velDiff;
  test::MaxError diff;
  for (int k = 0; k < 20; ++k) {
    randomPose(*model, d, rng);
    calcSystemJacobian(*model, d.state, J);
    matter.calcSystemJacobian(d.state, Js);
    ASSERT_EQ(J.nrow(), Js.nrow());
    ASSERT_EQ(J.ncol(), Js.ncol());
    for (int r = 0; r < J.nrow(); ++r) {
      // Every entry, and J u against the realized body velocity.
      SimTK::SpatialVec V(SimTK::Vec3(0), SimTK::Vec3(0));
      for (int c = 0; c < J.ncol(); ++c) {
        for (int h = 0; h < 2; ++h)
          for (int i = 0; i < 3; ++i) {
            diff.add(std::abs(J(r, c)[h][i] - Js(r, c)[h][i]));
            scale = std::max(scale, std::abs(Js(r, c)[h][i]));
          }
        V += J(r, c) * d.state.getU()[c];
      }
      const SimTK::SpatialVec& Vr = matter.getMobilizedBody(SimTK::MobilizedBodyIndex(r)).getBodyVelocity(d.state);
      for (int h = 0; h < 2; ++h)
        for (int i = 0; i < 3; ++i) velDiff.add(std::abs(V[h][i] - Vr[h][i]));
    }
  }
  // Allocations of one call at a new pose, after the first (which sizes J).
  randomPose(*model, d, rng);
  test::startCountingAllocations();
  calcSystemJacobian(*model, d.state, J);
  const long nOurs = test::stopCountingAllocations();
  test::startCountingAllocations();
  matter.calcSystemJacobian(d.state, Js);
  const long nSimbody = test::stopCountingAllocations();
  SimTK::Vector_<SimTK::SpatialVec> bias, col;
  matter.calcBiasForSystemJacobian(d.state, bias);
  test::startCountingAllocations();
  matter.calcBiasForSystemJacobian(d.state, bias);
  const long nBias = test::stopCountingAllocations();
  // Times (printed, not asserted: the machine is shared), including nu products J e_k.
  SimTK::Vector e(model->nu(), 0.0);
  const double tOurs = perCall([&] { calcSystemJacobian(*model, d.state, J); });
  const double tSimbody = perCall([&] { matter.calcSystemJacobian(d.state, Js); });
  const double tColumns = perCall([&] {
    for (int k = 0; k < model->nu(); ++k) {
      e[k] = 1;
      matter.multiplyBySystemJacobian(d.state, e, col);
      e[k] = 0;
    }
  });
  const double tBias = perCall([&] { matter.calcBiasForSystemJacobian(d.state, bias); });
  std::printf("%s system Jacobian: max |J - Simbody| %.2e (max |J| %.2f), max |J u - V| %.2e; allocations "
              "ours %ld, calcSystemJacobian %ld (calcBiasForSystemJacobian %ld); per call ours %.2f us, "
              "calcSystemJacobian %.2f us, %d x multiplyBySystemJacobian %.2f us (bias %.2f us)\n",
              model->name().c_str(), diff.value(), scale, velDiff.value(), nOurs, nSimbody, nBias, 1e6 * tOurs, 1e6 * tSimbody,
              model->nu(), 1e6 * tColumns, 1e6 * tBias);
  EXPECT_TRUE(diff.within(1e-13 * std::max(1.0, scale)));
  EXPECT_TRUE(velDiff.within(1e-12));
  if (test::allocationCounterAvailable()) {
    EXPECT_EQ(nOurs, 0);
    EXPECT_GT(nSimbody, 0);  // the counter sees Simbody's allocations
  }
}

TEST(SystemJacobian, BundledModelMatchesSimbody) {
  compareWithSimbody(test::sourceDir() + "/models/osim/komura2004_29dof86.osim");
}

TEST(SystemJacobian, Gait2392MatchesSimbody) {
  GAITAPP_REQUIRE_REFERENCE(path, "models/gait2392_thelen2003muscle.osim");
  compareWithSimbody(path);
}

}  // namespace
}  // namespace gaitapp
