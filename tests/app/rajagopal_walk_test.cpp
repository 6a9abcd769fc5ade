// `gaitapp id` and `gaitapp so` on Rajagopal2016's walking trial (../shared, skipped without
// it) against OpenSim 4.6's InverseDynamicsTool and StaticOptimization on the same trial:
// golden files by tools/make_rajagopal_walk_golden.py in tests/data/rajagopal_walk/ (every 6th
// frame of the 238).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <gtest/gtest.h>

#include "core/io/table.h"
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

}  // namespace
}  // namespace gaitapp
