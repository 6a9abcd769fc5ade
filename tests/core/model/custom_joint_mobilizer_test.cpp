// The allocation-free CustomJoint mobilizer against Simbody's MobilizedBody::FunctionBased
// (what OpenSim uses) at random states of the bundled model and gait2392, against finite
// differences on joints where the two differ, and its allocation counts and timings.
#include "core/model/custom_joint_mobilizer.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "core/dynamics/inverse_dynamics.h"
#include "core/model/model.h"
#include "core/model/model_data.h"
#include "core/model/osim_reader.h"
#include "max_error.h"
#include "test_support.h"

namespace gaitapp {
namespace {

std::string bundledModel() { return test::sourceDir() + "/models/osim/komura2004_29dof86.osim"; }

struct RandomState {
  Eigen::VectorXd q, u, udot;  // ncoord each, coordinate order
};

// q uniform in each coordinate's range, u in +-2 (1/s), udot in +-20 (1/s^2).
RandomState randomState(const Model& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  RandomState r;
  const int n = model.ncoord();
  r.q.resize(n), r.u.resize(n), r.udot.resize(n);
  for (int i = 0; i < n; ++i) {
    const CoordinateInfo& c = model.coordinates()[i];
    const double lo = c.rangeMin, hi = c.rangeMax;
    r.q[i] = hi > lo ? lo + 0.5 * (unit(rng) + 1) * (hi - lo) : c.defaultValue;
    r.u[i] = 2 * unit(rng);
    r.udot[i] = 20 * unit(rng);
  }
  return r;
}

Eigen::Matrix<double, 6, 1> toEigen(const SimTK::SpatialVec& v) {
  Eigen::Matrix<double, 6, 1> e;
  for (int k = 0; k < 3; ++k) e[k] = v[0][k], e[3 + k] = v[1][k];
  return e;
}

// Largest |a - b| over a set of values, and the largest |a| (for relative errors).
struct MaxDiff {
  test::MaxError diff;  // NaN-aware: diff.value() is NaN after a non-finite difference
  double scale = 0;
  void add(double a, double b) {
    diff.add(a - b);
    scale = std::max(scale, std::abs(a));
  }
  double relative() const { return diff.value() / std::max(1.0, scale); }
};

struct Comparison {
  MaxDiff transform, velocity, acceleration, tau, mass;
};

// Both mobilizers (gaitapp's with OpenSim's HDot, the default) at 50 seeded random states.
Comparison compareWithFunctionBased(const ModelSpec& spec) {
  auto fast = Model::build(spec, test::builtinRegistry());
  ModelBuildOptions opt;
  opt.simbodyFunctionBased = true;
  auto simbody = Model::build(spec, test::builtinRegistry(), opt);
  EXPECT_EQ(fast->nu(), simbody->nu());
  ModelData df(*fast), ds(*simbody);
  IdData idf(*fast), ids(*simbody);
  std::mt19937 rng(20240613);
  Comparison c;
  SimTK::Vector udotf, udots;
  SimTK::Vector_<SimTK::SpatialVec> af, as;
  SimTK::Matrix Mf, Ms;
  Eigen::VectorXd tauf, taus;
  for (int k = 0; k < 50; ++k) {
    const RandomState r = randomState(*fast, rng);
    setCoordinatesAndSpeeds(*fast, df, r.q, r.u);
    setCoordinatesAndSpeeds(*simbody, ds, r.q, r.u);
    coordinateToMobility(*fast, r.udot, udotf);
    coordinateToMobility(*simbody, r.udot, udots);
    fast->matter().calcBodyAccelerationFromUDot(df.state, udotf, af);
    simbody->matter().calcBodyAccelerationFromUDot(ds.state, udots, as);
    // Body poses, velocities and accelerations in ground.
    for (int b = 1; b < fast->nbody(); ++b) {
      const SimTK::MobilizedBody& mf = fast->matter().getMobilizedBody(fast->bodies()[b].mobod);
      const SimTK::MobilizedBody& ms = simbody->matter().getMobilizedBody(simbody->bodies()[b].mobod);
      const SimTK::Transform& Xf = mf.getBodyTransform(df.state);
      const SimTK::Transform& Xs = ms.getBodyTransform(ds.state);
      for (int i = 0; i < 3; ++i) {
        c.transform.add(Xf.p()[i], Xs.p()[i]);
        for (int j = 0; j < 3; ++j) c.transform.add(Xf.R()[i][j], Xs.R()[i][j]);
      }
      const auto vf = toEigen(mf.getBodyVelocity(df.state)), vs = toEigen(ms.getBodyVelocity(ds.state));
      const auto accf = toEigen(af[fast->bodies()[b].mobod]), accs = toEigen(as[simbody->bodies()[b].mobod]);
      for (int i = 0; i < 6; ++i) c.velocity.add(vf[i], vs[i]), c.acceleration.add(accf[i], accs[i]);
    }
    // Inverse dynamics and the mass matrix.
    inverseDynamics(*fast, df, idf, r.udot, {}, tauf);
    inverseDynamics(*simbody, ds, ids, r.udot, {}, taus);
    for (int i = 0; i < tauf.size(); ++i) c.tau.add(tauf[i], taus[i]);
    fast->matter().calcM(df.state, Mf);
    simbody->matter().calcM(ds.state, Ms);
    for (int i = 0; i < Mf.nrow(); ++i)
      for (int j = 0; j < Mf.ncol(); ++j) c.mass.add(Mf(i, j), Ms(i, j));
  }
  std::printf("vs FunctionBased, 50 states of %s: X %.2e, V %.2e (rel), A %.2e (rel), tau %.2e (rel, max %.0f), "
              "M %.2e (rel)\n",
              fast->name().c_str(), c.transform.diff.value(), c.velocity.relative(), c.acceleration.relative(),
              c.tau.relative(), c.tau.scale, c.mass.relative());
  return c;
}

void expectSame(const Comparison& c) {
  EXPECT_TRUE(c.transform.diff.within(1e-12));
  EXPECT_LE(c.velocity.relative(), 1e-12);
  EXPECT_LE(c.acceleration.relative(), 1e-12);
  EXPECT_LE(c.tau.relative(), 1e-12);
  EXPECT_LE(c.mass.relative(), 1e-12);
  EXPECT_GT(c.tau.scale, 1.0);  // the states do load the joints
}

TEST(CustomJointMobilizer, BundledModelMatchesFunctionBased) {
  expectSame(compareWithFunctionBased(readOsim(bundledModel())));
}

TEST(CustomJointMobilizer, Gait2392MatchesFunctionBased) {
  GAITAPP_REQUIRE_REFERENCE(path, "models/gait2392_thelen2003muscle.osim");
  expectSame(compareWithFunctionBased(readOsim(path)));
}

// The bundled model with two joints where FunctionBased's H and HDot are not exact: hip_r's
// rotation axes driven in the order (rotation, flexion, adduction), so rotation1 depends on
// coordinate 2; knee_r with a constant 0.3 rad rotation1 before the driven rotation2.
ModelSpec unusualJoints() {
  ModelSpec s = readOsim(bundledModel());
  for (JointSpec& j : s.joints) {
    std::array<TransformAxisSpec, 6>& t = j.transform;
    if (j.name == "hip_r") {
      const std::array<TransformAxisSpec, 6> old = t;
      for (int i = 0; i < 3; ++i) {
        t[i].coordinates = old[(i + 2) % 3].coordinates;
        t[i].function = old[(i + 2) % 3].function;
        t[i].hasFunction = old[(i + 2) % 3].hasFunction;
      }
    }
    if (j.name == "knee_r") {
      t[1].coordinates = t[0].coordinates;
      t[1].function = t[0].function;
      t[1].hasFunction = t[0].hasFunction;
      t[1].axis = Eigen::Vector3d::UnitZ();
      t[0].coordinates.clear();
      t[0].function = FunctionSpec();
      t[0].function.type = "Constant";
      t[0].function.value = 0.3;
      t[0].hasFunction = true;
      t[0].axis = Eigen::Vector3d::UnitX();
      t[2].axis = Eigen::Vector3d::UnitY();
    }
  }
  return s;
}

// The bundled model with knee_r as Rajagopal's walker knee: its one coordinate drives all
// three rotations (rotation2 about x at 0.1 rad/rad, rotation3 about y at -0.15 rad/rad).
ModelSpec walkerKnee() {
  ModelSpec s = readOsim(bundledModel());
  for (JointSpec& j : s.joints) {
    if (j.name != "knee_r") continue;
    std::array<TransformAxisSpec, 6>& t = j.transform;
    EXPECT_EQ(t[0].coordinates.size(), 1u);
    const double slope[3] = {0, 0.1, -0.15};
    for (int i = 1; i < 3; ++i) {
      t[i].coordinates = t[0].coordinates;
      t[i].function = FunctionSpec();
      t[i].function.type = "LinearFunction";
      t[i].function.coefficients = {slope[i], 0.0};
      t[i].hasFunction = true;
    }
    t[0].axis = Eigen::Vector3d::UnitZ();
    t[1].axis = Eigen::Vector3d::UnitX();
    t[2].axis = Eigen::Vector3d::UnitY();
  }
  return s;
}

// Largest relative error of body velocities (from H) and accelerations (from H and HDot)
// against central differences of body poses and velocities along the motion.
double finiteDifferenceError(const Model& model, const RandomState& r, const std::string& onlyBody = "") {
  ModelData d(model);
  const double h = 1e-5;
  auto poses = [&](const Eigen::VectorXd& q) {
    setCoordinates(model, d, q);
    std::vector<SimTK::Transform> X;
    for (int b = 0; b < model.nbody(); ++b) X.push_back(model.matter().getMobilizedBody(model.bodies()[b].mobod).getBodyTransform(d.state));
    return X;
  };
  auto velocities = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& u) {
    setCoordinatesAndSpeeds(model, d, q, u);
    std::vector<SimTK::SpatialVec> V;
    for (int b = 0; b < model.nbody(); ++b) V.push_back(model.matter().getMobilizedBody(model.bodies()[b].mobod).getBodyVelocity(d.state));
    return V;
  };
  const std::vector<SimTK::Transform> Xp = poses(r.q + h * r.u), Xm = poses(r.q - h * r.u);
  const std::vector<SimTK::SpatialVec> Vp = velocities(r.q + h * r.u, r.u + h * r.udot),
                                       Vm = velocities(r.q - h * r.u, r.u - h * r.udot);
  const std::vector<SimTK::SpatialVec> V = velocities(r.q, r.u);
  SimTK::Vector udot;
  coordinateToMobility(model, r.udot, udot);
  SimTK::Vector_<SimTK::SpatialVec> A;
  model.matter().calcBodyAccelerationFromUDot(d.state, udot, A);
  MaxDiff vel, acc;
  for (int b = 1; b < model.nbody(); ++b) {
    if (!onlyBody.empty() && model.bodies()[b].name != onlyBody) continue;
    const SimTK::Rotation& R = model.matter().getMobilizedBody(model.bodies()[b].mobod).getBodyRotation(d.state);
    // Angular velocity from Rdot R^T, linear velocity of the body origin.
    const SimTK::Mat33 W = (Xp[b].R().asMat33() - Xm[b].R().asMat33()) / (2 * h) * ~R.asMat33();
    const SimTK::SpatialVec Vfd(SimTK::Vec3(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1)) / 2,
                                (Xp[b].p() - Xm[b].p()) / (2 * h));
    const auto v = toEigen(V[b]), vfd = toEigen(Vfd);
    const auto a = toEigen(A[model.bodies()[b].mobod]), afd = toEigen((Vp[b] - Vm[b]) / (2 * h));
    for (int i = 0; i < 6; ++i) vel.add(vfd[i], v[i]), acc.add(afd[i], a[i]);
  }
  // NaN-aware: a NaN in either makes the result NaN.
  return std::isfinite(vel.relative()) && std::isfinite(acc.relative()) ? std::max(vel.relative(), acc.relative()) : std::nan("");
}

// Where one coordinate drives several rotations, the default mobilizer has OpenSim's
// (FunctionBased's) dynamics to the last bits, and the exact option does not.
TEST(CustomJointMobilizer, WalkerKneeMatchesFunctionBasedByDefault) {
  expectSame(compareWithFunctionBased(walkerKnee()));
  ModelBuildOptions exact;
  exact.exactCustomJointHDot = true;
  auto fast = Model::build(walkerKnee(), test::builtinRegistry(), exact);
  auto opensim = Model::build(walkerKnee(), test::builtinRegistry());
  std::mt19937 rng(11);
  const RandomState r = randomState(*fast, rng);
  ModelData df(*fast), ds(*opensim);
  IdData idf(*fast), ids(*opensim);
  Eigen::VectorXd tauf, taus;
  setCoordinatesAndSpeeds(*fast, df, r.q, r.u);
  setCoordinatesAndSpeeds(*opensim, ds, r.q, r.u);
  inverseDynamics(*fast, df, idf, r.udot, {}, tauf);
  inverseDynamics(*opensim, ds, ids, r.udot, {}, taus);
  const double d = (tauf - taus).cwiseAbs().maxCoeff();
  std::printf("walker knee: exact HDot vs OpenSim's, max |dtau| %.3e N m or N\n", d);
  EXPECT_GT(d, 1e-6);
  // ... and the exact one is the derivative of the poses (the default is not).
  EXPECT_LT(finiteDifferenceError(*fast, r), 1e-7);
  EXPECT_GT(finiteDifferenceError(*opensim, r), 1e-5);
}

TEST(CustomJointMobilizer, VelocitiesAndAccelerationsAreDerivativesOfPoses) {
  // Bundled model and the unusual joints, both mobilizers: 10 random states each.
  ModelBuildOptions simbodyOpt, exact;
  simbodyOpt.simbodyFunctionBased = true;
  exact.exactCustomJointHDot = true;
  auto bundled = loadModel(bundledModel(), test::builtinRegistry());
  auto unusual = Model::build(unusualJoints(), test::builtinRegistry(), exact);
  auto unusualSimbody = Model::build(unusualJoints(), test::builtinRegistry(), simbodyOpt);
  std::mt19937 rng(7);
  double errUnusualSimbody = 0, errHipSimbody = 0, errKneeSimbody = 0;
  test::MaxError errBundled;
  test::MaxError errUnusual;
  for (int k = 0; k < 10; ++k) {
    RandomState r = randomState(*bundled, rng);
    r.udot /= 10;
    errBundled.add(finiteDifferenceError(*bundled, r));
    errUnusual.add(finiteDifferenceError(*unusual, r));
    errUnusualSimbody = std::max(errUnusualSimbody, finiteDifferenceError(*unusualSimbody, r));
    errHipSimbody = std::max(errHipSimbody, finiteDifferenceError(*unusualSimbody, r, "femur_r"));
    errKneeSimbody = std::max(errKneeSimbody, finiteDifferenceError(*unusualSimbody, r, "tibia_r"));
  }
  std::printf("finite differences: bundled %.2e, unusual joints %.2e; FunctionBased on them %.2e "
              "(femur_r %.2e, tibia_r %.2e)\n",
              errBundled.value(), errUnusual.value(), errUnusualSimbody, errHipSimbody, errKneeSimbody);
  EXPECT_TRUE(errBundled.within(1e-7));
  EXPECT_TRUE(errUnusual.within(1e-7));
  // FunctionBased is exact only when rotation k is driven by coordinate k and constant
  // rotations before a driven one are zero (true of every gait model checked): the test
  // does see its errors on both unusual joints.
  EXPECT_GT(errHipSimbody, 1e-3);
  EXPECT_GT(errKneeSimbody, 1e-3);
}

// Heap allocations in realize(Position), realize(Velocity), realize(Acceleration) at a new state.
struct AllocationCounts {
  long position = 0, velocity = 0, acceleration = 0;
};

AllocationCounts countAllocations(const Model& model) {
  ModelData d(model);
  std::mt19937 rng(3);
  const RandomState r = randomState(model, rng);
  setCoordinatesAndSpeeds(model, d, r.q, r.u);
  model.system().realize(d.state, SimTK::Stage::Acceleration);
  AllocationCounts n;
  SimTK::Vector& Q = d.state.updQ();
  for (int i = 0; i < Q.size(); ++i) Q[i] *= 0.9;
  test::startCountingAllocations();
  model.system().realize(d.state, SimTK::Stage::Position);
  n.position = test::stopCountingAllocations();
  SimTK::Vector& U = d.state.updU();
  for (int i = 0; i < U.size(); ++i) U[i] *= 0.9;
  test::startCountingAllocations();
  model.system().realize(d.state, SimTK::Stage::Velocity);
  n.velocity = test::stopCountingAllocations();
  test::startCountingAllocations();
  model.system().realize(d.state, SimTK::Stage::Acceleration);
  n.acceleration = test::stopCountingAllocations();
  return n;
}

// Per call: set q and u and realize Velocity, s.
double realizeTime(const Model& model) {
  ModelData d(model);
  std::mt19937 rng(5);
  std::vector<RandomState> states;
  for (int k = 0; k < 20; ++k) states.push_back(randomState(model, rng));
  double best = 1e300;
  for (int rep = 0; rep < 5; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < 200; ++k) setCoordinatesAndSpeeds(model, d, states[k % 20].q, states[k % 20].u);
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / 200);
  }
  return best;
}

void allocationsAndTimes(const std::string& path) {
  ModelBuildOptions simbodyOpt;
  simbodyOpt.simbodyFunctionBased = true;
  auto fast = loadModel(path, test::builtinRegistry());
  auto simbody = loadModel(path, test::builtinRegistry(), simbodyOpt);
  const AllocationCounts nf = countAllocations(*fast), ns = countAllocations(*simbody);
  std::printf("%s allocations (Position, Velocity, Acceleration): FunctionBased %ld %ld %ld, gaitapp %ld %ld %ld\n",
              fast->name().c_str(), ns.position, ns.velocity, ns.acceleration, nf.position, nf.velocity,
              nf.acceleration);
  // Timings are printed, not asserted (the machine is shared).
  std::printf("%s realize Position + Velocity: FunctionBased %.2f us, gaitapp %.2f us\n", fast->name().c_str(),
              1e6 * realizeTime(*simbody), 1e6 * realizeTime(*fast));
  EXPECT_EQ(nf.position, 0);
  EXPECT_EQ(nf.velocity, 0);
  EXPECT_LE(nf.acceleration, ns.acceleration);
  EXPECT_GT(ns.position, 0);  // the counter does see FunctionBased's allocations
}

TEST(CustomJointMobilizer, BundledModelRealizesWithoutAllocation) {
  GAITAPP_REQUIRE_ALLOCATION_COUNTER();
  allocationsAndTimes(bundledModel());
}

TEST(CustomJointMobilizer, Gait2392RealizesWithoutAllocation) {
  GAITAPP_REQUIRE_ALLOCATION_COUNTER();
  GAITAPP_REQUIRE_REFERENCE(path, "models/gait2392_thelen2003muscle.osim");
  allocationsAndTimes(path);
}

}  // namespace
}  // namespace gaitapp
