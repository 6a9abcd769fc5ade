// `gaitapp id` and `gaitapp so` on Rajagopal2016's walking trial (../shared, skipped without
// it) against OpenSim 4.6's InverseDynamicsTool and StaticOptimization on the same trial:
// golden files by tools/make_rajagopal_walk_golden.py in tests/data/rajagopal_walk/ (every 6th
// frame of the 238).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <gtest/gtest.h>

#include "core/io/actuator_set.h"
#include "core/io/table.h"
#include "core/setup/tool_output.h"
#include "core/so/static_optimization.h"
#include "core/model/model.h"
#include "max_error.h"
#include "test_support.h"

namespace gaitapp {
namespace {

namespace fs = std::filesystem;

const std::string kGolden = test::sourceDir() + "/tests/data/rajagopal_walk";

// grf_walk.xml names its data file as ../../ExpData/grf_walk.mot (the opensim-models pipeline
// folder): a copy that names the trial's grf_walk.mot, in dir.
std::string loadsFile(const std::string& trial, const std::string& dir) {
  std::string xml = test::slurp(trial + "/grf_walk.xml");
  const size_t a = xml.find("<datafile>"), b = xml.find("</datafile>");
  EXPECT_TRUE(a != std::string::npos && b != std::string::npos);
  xml.replace(a, b - a, "<datafile>" + trial + "/grf_walk.mot");
  const std::string out = dir + "/grf_walk.xml";
  std::ofstream(out) << xml;
  return out;
}

// Row of `table` at time t (the golden files hold every 6th frame of ours).
int rowAt(const Table& table, double t) {
  for (int f = 0; f < table.nrow(); ++f)
    if (std::abs(table.time[f] - t) < 1e-9) return f;
  ADD_FAILURE() << "no frame at t = " << t;
  return 0;
}

TEST(RajagopalWalk, InverseDynamicsMatchesOpenSim) {
  GAITAPP_REQUIRE_SHARED(models, "reference/opensim-models/models/Rajagopal2016.osim");
  GAITAPP_REQUIRE_SHARED(trial, "reference/opensim-models/data/rajagopal2016_walk");
  const std::string out = test::tempDir("rajagopal_id");
  auto r = test::runGaitapp({"id", "--model", models, "--coordinates", trial + "/coordinates.mot",
                             "--external-loads", loadsFile(trial, out), "--lowpass", "6", "--out", out + "/id.sto"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  Table mine = readStorage(out + "/id.sto"), ref = readStorage(kGolden + "/opensim_id.sto");
  ASSERT_EQ(mine.nrow(), 238);
  ASSERT_EQ(ref.nrow(), 40);
  // OpenSim's columns (in CoordinateSet order; OpenSim's file has multibody-tree order).
  std::vector<std::string> a = mine.labels, b = ref.labels;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  EXPECT_EQ(a, b);
  test::MaxError worst;
  double peak = 0;
  for (int c = 0; c < ref.ncol(); ++c)
    for (int f = 0; f < ref.nrow(); ++f) {
      const double theirs = ref.data(f, c);
      worst.add(mine.data(rowAt(mine, ref.time[f]), mine.columnIndex(ref.labels[c])) - theirs,
                [&] { return ref.labels[c] + " at " + std::to_string(ref.time[f]) + " s"; });
      peak = std::max(peak, std::abs(theirs));
    }
  std::cout << "Rajagopal walk ID vs OpenSim: max |d| " << worst << " (peak " << peak << ")\n";
  // Measured 2.9e-7 (pelvis_tx_force, of 700 N: OpenSim's 8-decimal output).
  EXPECT_TRUE(worst.within(1e-6));
  EXPECT_GT(peak, 100.0);  // the trial loads the joints
  fs::remove_all(out);
}

TEST(RajagopalWalk, StaticOptimizationMatchesOpenSim) {
  GAITAPP_REQUIRE_SHARED(models, "reference/opensim-models/models/Rajagopal2016.osim");
  GAITAPP_REQUIRE_SHARED(trial, "reference/opensim-models/data/rajagopal2016_walk");
  const std::string out = test::tempDir("rajagopal_so");
  auto r = test::runGaitapp({"so", "--model", models, "--coordinates", trial + "/coordinates.mot", "--external-loads",
                             loadsFile(trial, out), "--lowpass", "6", "--actuators",
                             kGolden + "/residual_actuators.xml", "--out", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  Table act = readStorage(out + "/Rajagopal2016_StaticOptimization_activation.sto");
  Table force = readStorage(out + "/Rajagopal2016_StaticOptimization_force.sto");
  Table refAct = readStorage(kGolden + "/opensim_so_activation.sto");
  Table refForce = readStorage(kGolden + "/opensim_so_force.sto");
  ASSERT_EQ(act.nrow(), 238);
  // 80 muscles, the model's 17 CoordinateActuators, the 6 residuals, in OpenSim's order
  // (OpenSim's force file then has the external loads' 18 columns).
  ASSERT_EQ(act.labels, refAct.labels);
  ASSERT_EQ(force.ncol(), 103);
  auto model = loadModel(models, test::builtinRegistry());
  ASSERT_EQ(model->nmuscle(), 80);
  test::MaxError worstRms, worstAct, worstActuator;
  for (int c = 0; c < 103; ++c) {
    const std::string& n = refAct.labels[c];
    const int m = model->muscleIndex(n);
    double sq = 0;
    for (int f = 0; f < refAct.nrow(); ++f) {
      const int row = rowAt(act, refAct.time[f]);
      const double df = force.data(row, force.columnIndex(n)) - refForce.data(f, refForce.columnIndex(n));
      sq += df * df;
      if (m >= 0) worstAct.add(act.data(row, c) - refAct.data(f, c), [&] { return n + " at " + std::to_string(refAct.time[f]); });
      // The lumbar and arm actuators: no muscle crosses those joints (the pelvis residuals
      // are checked against inverse dynamics below).
      if (m < 0 && n.rfind("residual_", 0) != 0) worstActuator.add(df, n);
    }
    if (m >= 0) worstRms.add(std::sqrt(sq / refAct.nrow()) / model->muscles()[m].model->params().maxIsometricForce, n);
  }
  std::cout << "Rajagopal walk SO vs OpenSim: worst RMS force / F0 " << worstRms << ", max |da| " << worstAct
            << ", lumbar/arm actuators max |dF| " << worstActuator << " N m\n";
  // Measured 0.0032 (gasmed_r), 0.016 (gasmed_r at 0.78 s), 1.6e-4 N m.
  EXPECT_TRUE(worstRms.within(0.01));
  EXPECT_TRUE(worstAct.within(0.03));
  EXPECT_TRUE(worstActuator.within(1e-3));
  // Our residuals are our inverse dynamics' pelvis generalized forces (muscles have no
  // moment arm about a pelvis coordinate): control * 100 N m (or N) = OpenSim's ID.
  Table id = readStorage(kGolden + "/opensim_id.sto");
  test::MaxError worstResidual;
  for (const char* c : {"pelvis_tilt_moment", "pelvis_list_moment", "pelvis_rotation_moment", "pelvis_tx_force",
                        "pelvis_ty_force", "pelvis_tz_force"}) {
    std::string n = c;
    n = "residual_" + n.substr(0, n.rfind('_'));
    for (int f = 0; f < id.nrow(); ++f)
      worstResidual.add(force.data(rowAt(force, id.time[f]), force.columnIndex(n)) - id.data(f, id.columnIndex(c)), n);
  }
  std::cout << "residuals vs OpenSim's ID: " << worstResidual << "\n";
  EXPECT_TRUE(worstResidual.within(1e-5));
  fs::remove_all(out);
}


// Static optimization with compliant tendons (--tendon compliant) on the same trial: every
// frame meets the inverse dynamics with the true (nonlinear) muscle forces, each compliant
// muscle's fiber is in equilibrium with its tendon at the solution, dF/da equals a central
// difference, and the activations and time per frame are printed against rigid tendons.
TEST(RajagopalWalk, CompliantTendonStaticOptimization) {
  GAITAPP_REQUIRE_SHARED(models, "reference/opensim-models/models/Rajagopal2016.osim");
  GAITAPP_REQUIRE_SHARED(trial, "reference/opensim-models/data/rajagopal2016_walk");
  const std::string out = test::tempDir("rajagopal_so_compliant");
  auto model = loadModel(models, test::builtinRegistry());
  KinematicsOptions k;
  k.coordinatesFile = trial + "/coordinates.mot";
  k.lowpassHz = 6;
  TrialInputs in;
  readTrialInputs(*model, k, loadsFile(trial, out), in);
  std::vector<ActuatorSpec> specs = modelCoordinateActuators(*model);
  for (const ActuatorSpec& a : readActuatorSet(kGolden + "/residual_actuators.xml")) specs.push_back(a);
  const std::vector<BoundActuator> acts = bindActuators(*model, specs);
  SoOptions rigidOptions, passiveOptions, compliantOptions;
  passiveOptions.includePassive = true;
  compliantOptions.tendon = SoTendon::Compliant;
  StaticOptimizer rigid(*model, acts, rigidOptions), passive(*model, acts, passiveOptions),
      compliant(*model, acts, compliantOptions);
  const Motion& mo = in.motion;
  const int nm = model->nmuscle();
  int ncompliant = 0;
  for (int m = 0; m < nm; ++m) ncompliant += model->muscles()[m].model->hasCompliantTendon();
  EXPECT_EQ(ncompliant, 46);
  using Clock = std::chrono::steady_clock;
  double tRigid = 0, tCompliant = 0;
  int qps = 0, maxQps = 0, infeasible = 0, rigidInfeasible = 0;
  double worstShortfall = 0;
  std::string worstShortfallAt;
  test::MaxError balance, equilibrium, equilibriumRel, slope, daRigid, daPassive;
  Eigen::VectorXd sqRigid = Eigen::VectorXd::Zero(nm), lnRigid = sqRigid, lnCompliant = sqRigid;
  std::vector<BodyLoad> bl;
  for (int f = 0; f < mo.nframe(); ++f) {
    const Eigen::VectorXd q = mo.q.row(f).transpose(), u = mo.u.row(f).transpose(), ud = mo.udot.row(f).transpose();
    auto solve = [&](StaticOptimizer& so) -> const SoFrame& {
      setCoordinatesAndSpeeds(*model, so.data(), q, u);
      sampleBodyLoads(*model, so.data(), *in.loadsOrNull(), mo.time[f], bl);
      return so.solveFrame(mo.time[f], ud, bl);
    };
    const auto t0 = Clock::now();
    const SoFrame& fr = solve(rigid);
    const auto t1 = Clock::now();
    const SoFrame& fc = solve(compliant);
    const auto t2 = Clock::now();
    const SoFrame& fp = solve(passive);
    tRigid += std::chrono::duration<double>(t1 - t0).count();
    tCompliant += std::chrono::duration<double>(t2 - t1).count();
    const std::string when = "t = " + std::to_string(mo.time[f]);
    if (!fc.status.converged()) {
      // Reported, not met: the muscles cannot supply tau within a <= 1 (see the docs).
      Eigen::Index j = 0;
      const double s = fc.status.shortfall.cwiseAbs().maxCoeff(&j);
      if (s > worstShortfall) {
        worstShortfall = s;
        worstShortfallAt = model->coordinates()[compliant.rows()[j]].name + " " + when;
      }
      ++infeasible;
      if (!fr.status.converged()) ++rigidInfeasible;
      continue;
    }
    ASSERT_TRUE(fc.tendonConverged) << when;
    qps += fc.tendonIterations;
    maxQps = std::max(maxQps, fc.tendonIterations);
    // sum r F(a) + G c = tau on every driven row, with F the solved equilibrium forces.
    const Eigen::VectorXd supplied = compliant.suppliedGeneralizedForce();
    double tauMax = 0;
    for (int j : compliant.rows()) tauMax = std::max(tauMax, std::abs(fc.tau[j]));
    for (int j : compliant.rows())
      balance.add((supplied[j] - fc.tau[j]) / (1 + tauMax), [&] { return model->coordinates()[j].name + " " + when; });
    for (int m = 0; m < nm; ++m) {
      const MuscleModel& mm = *model->muscles()[m].model;
      const double f0 = mm.params().maxIsometricForce;
      const double da = fc.activation[m] - fr.activation[m];
      daRigid.add(da, [&] { return model->muscles()[m].name + " " + when; });
      daPassive.add(fc.activation[m] - fp.activation[m], [&] { return model->muscles()[m].name + " " + when; });
      sqRigid[m] += da * da;
      lnRigid[m] += fr.fiberLength[m] / mm.params().optimalFiberLength;
      lnCompliant[m] += fc.fiberLength[m] / mm.params().optimalFiberLength;
      if (!mm.hasCompliantTendon()) continue;
      equilibrium.add(fc.equilibriumResidual[m] / f0, [&] { return model->muscles()[m].name + " " + when; });
      equilibriumRel.add(fc.equilibriumResidual[m] / std::max(fc.muscleForce[m], 1e-3 * f0),
                         [&] { return model->muscles()[m].name + " " + when; });
      if (f % 20 == 0) {
        // dF/da at the solution against a central difference of the solved F(a).
        const double l = compliant.paths().length[m], v = compliant.paths().speed[m], a = fc.activation[m];
        const TendonEquilibrium e = mm.tendonEquilibrium(l, v, a, -1);
        EXPECT_NEAR(e.force, fc.muscleForce[m], 1e-9 * f0) << model->muscles()[m].name << " " << when;
        EXPECT_NEAR(e.fiberLength, fc.fiberLength[m], 1e-12) << model->muscles()[m].name << " " << when;
        const double h = 1e-6;
        const double fd = (mm.tendonEquilibrium(l, v, a + h, -1).force - mm.tendonEquilibrium(l, v, a - h, -1).force) / (2 * h);
        slope.add((e.dForceDa - fd) / f0, [&] { return model->muscles()[m].name + " " + when; });
      }
    }
  }
  int worstMuscle = 0;
  sqRigid.maxCoeff(&worstMuscle);
  const int nf = mo.nframe();
  std::cout << "Rajagopal walk SO, compliant tendons (" << ncompliant << " muscles), " << nf << " frames:\n"
            << "  infeasible frames " << infeasible << " (rigid-tendon SO infeasible at " << rigidInfeasible
            << " of them), worst shortfall " << worstShortfall << " N m at " << worstShortfallAt << "\n"
            << "  feasible frames: sum rF + G c - tau / (1 + |tau|) " << balance << "\n"
            << "  equilibrium residual / F0 " << equilibrium << ", / max(F, 1e-3 F0) " << equilibriumRel << "\n"
            << "  dF/da - central difference / F0 " << slope << "\n"
            << "  activation compliant - rigid: max " << daRigid << "; worst RMS "
            << std::sqrt(sqRigid[worstMuscle] / nf) << " (" << model->muscles()[worstMuscle].name
            << ": mean fiber length / l0 rigid " << lnRigid[worstMuscle] / nf << ", compliant "
            << lnCompliant[worstMuscle] / nf << ")\n"
            << "  activation compliant - rigid with passive: max " << daPassive << "\n"
            << "  QP solves per frame " << double(qps) / nf << " (max " << maxQps << ")\n"
            << "  time per frame: rigid " << 1e3 * tRigid / nf << " ms, compliant " << 1e3 * tCompliant / nf
            << " ms, ratio " << tCompliant / tRigid << "\n";
  EXPECT_EQ(nf, 238);
  EXPECT_TRUE(balance.within(1e-9));
  EXPECT_TRUE(equilibrium.within(1e-12));
  EXPECT_TRUE(equilibriumRel.within(1e-9));
  EXPECT_TRUE(slope.within(1e-6));
  // Tendon compliance and passive force do move the solution (not a no-op option).
  EXPECT_GT(daRigid.value(), 0.01);
  fs::remove_all(out);
}

}  // namespace
}  // namespace gaitapp
