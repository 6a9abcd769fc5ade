// Static optimization on subject01's walk against OpenSim 4.6's StaticOptimization
// (../shared; skipped when absent), and the torque cross-check at every frame.
#include <cmath>
#include <iostream>

#include <gtest/gtest.h>

#include "core/dynamics/kinematics_input.h"
#include "core/io/table.h"
#include "core/so/static_optimization.h"
#include "max_error.h"
#include "test_support.h"

namespace gaitapp {
namespace {

struct Fixture {
  std::unique_ptr<Model> model;
  Motion motion;
  ExternalLoadsSpec loadsSpec;
  std::vector<BoundActuator> actuators;
};

bool loadFixture(Fixture& fx) {
  std::string dir = test::referencePath("subject01_walk1");
  std::string mp = test::referencePath("models/subject01_simbody_adjusted.osim");
  if (dir.empty() || mp.empty()) return false;
  fx.model = loadModel(mp, test::builtinRegistry());
  KinematicsOptions o;
  o.coordinatesFile = dir + "/subject01_walk1_Kinematics_q.sto";
  o.speedsFile = dir + "/subject01_walk1_Kinematics_u.sto";
  o.accelerationsFile = dir + "/subject01_walk1_SO_target_udot.sto";
  fx.motion = readKinematics(*fx.model, o);
  fx.loadsSpec = readExternalLoads(dir + "/subject01_walk1_grf.xml");
  fx.actuators = bindActuators(*fx.model, readActuatorSet(dir + "/gait2392_SO_Residual_Actuators.xml"));
  return true;
}

TEST(StaticOptimizationSubject01, MatchesOpenSimActivationsAndForces) {
  Fixture fx;
  GAITAPP_SKIP_UNLESS(loadFixture(fx), "../shared/reference/opensim46/subject01_walk1 is absent");
  BoundExternalLoads loads = bindExternalLoads(*fx.model, fx.loadsSpec);
  SoResult r = runStaticOptimization(*fx.model, fx.motion, &loads, fx.actuators, SoOptions{});
  ASSERT_TRUE(r.issues.empty()) << r.issues[0].describe();
  std::string dir = test::referencePath("subject01_walk1");
  Table act = readStorage(dir + "/subject01_walk1_StaticOptimization_activation.sto");
  Table force = readStorage(dir + "/subject01_walk1_StaticOptimization_force.sto");
  ASSERT_EQ(act.nrow(), r.time.size());
  test::MaxError worstAct, worstForceRel;
  for (int m = 0; m < fx.model->nmuscle(); ++m) {
    const std::string& n = r.muscleNames[m];
    double f0 = fx.model->muscles()[m].model->params().maxIsometricForce, sq = 0;
    for (int f = 0; f < act.nrow(); ++f) {
      EXPECT_NEAR(r.time[f], act.time[f], 1e-9);
      worstAct.add(r.activation(f, m) - act.data(f, act.columnIndex(n)),
                   [&] { return n + " at frame " + std::to_string(f); });
      double df = r.force(f, m) - force.data(f, force.columnIndex(n));
      sq += df * df;
    }
    worstForceRel.add(std::sqrt(sq / act.nrow()) / f0, n);
  }
  test::MaxError worstCtrl;
  for (size_t k = 0; k < r.actuatorNames.size(); ++k)
    for (int f = 0; f < act.nrow(); ++f)
      worstCtrl.add(r.activation(f, fx.model->nmuscle() + k) - act.data(f, act.columnIndex(r.actuatorNames[k])),
                    r.actuatorNames[k]);
  std::cout << "SO subject01: max |da| = " << worstAct << ", worst RMS force / F0 = " << worstForceRel
            << ", max |dcontrol| = " << worstCtrl << ", " << act.nrow() << " frames\n";
  // Measured 0.006 / 0.0028 / 0.006: OpenSim's SO and ours stop at different tolerances.
  EXPECT_TRUE(worstAct.within(0.01));
  EXPECT_TRUE(worstForceRel.within(0.005));
  EXPECT_TRUE(worstCtrl.within(0.01));
}

TEST(StaticOptimizationSubject01, SuppliedForcesEqualInverseDynamicsEveryFrame) {
  Fixture fx;
  GAITAPP_SKIP_UNLESS(loadFixture(fx), "../shared/reference/opensim46/subject01_walk1 is absent");
  BoundExternalLoads loads = bindExternalLoads(*fx.model, fx.loadsSpec);
  StaticOptimizer so(*fx.model, fx.actuators, SoOptions{});
  std::vector<BodyLoad> bl;
  test::MaxError worst;
  for (int f = 0; f < fx.motion.nframe(); ++f) {
    setCoordinatesAndSpeeds(*fx.model, so.data(), fx.motion.q.row(f).transpose(), fx.motion.u.row(f).transpose());
    sampleBodyLoads(*fx.model, so.data(), loads, fx.motion.time[f], bl);
    const SoFrame& fr = so.solveFrame(fx.motion.time[f], fx.motion.udot.row(f).transpose(), bl);
    ASSERT_TRUE(fr.status.converged());
    Eigen::VectorXd g = so.suppliedGeneralizedForce();
    for (int j : so.rows()) worst.add(g[j] - fr.tau[j], [&] { return "frame " + std::to_string(f); });
  }
  std::cout << "SO cross-check: max |sum r F + actuators - tau| = " << worst << "\n";
  EXPECT_TRUE(worst.within(1e-6));
}

TEST(StaticOptimizationSubject01, FullActivationForceMatchesOpenSim) {
  Fixture fx;
  GAITAPP_SKIP_UNLESS(loadFixture(fx), "../shared/reference/opensim46/subject01_walk1 is absent");
  Table fopt = readStorage(test::referencePath("subject01_walk1") + "/subject01_walk1_SO_muscle_fOpt.sto");
  ModelData data(*fx.model);
  PathData paths(*fx.model);
  test::MaxError worst;
  for (int f = 0; f < fx.motion.nframe(); ++f) {
    setCoordinatesAndSpeeds(*fx.model, data, fx.motion.q.row(f).transpose(), fx.motion.u.row(f).transpose());
    computeMusclePaths(*fx.model, data, paths);
    for (int m = 0; m < fx.model->nmuscle(); ++m) {
      double mine = fx.model->muscles()[m].model->rigidTendonForce(paths.length[m], paths.speed[m]).activeMax;
      double ref = fopt.data(f, fopt.columnIndex(fx.model->muscles()[m].name));
      worst.add((mine - ref) / std::max(1.0, std::abs(ref)), fx.model->muscles()[m].name);
    }
  }
  std::cout << "fOpt: max relative |activeMax - OpenSim| = " << worst << "\n";
  EXPECT_TRUE(worst.within(1e-6));
}

}  // namespace
}  // namespace gaitapp
