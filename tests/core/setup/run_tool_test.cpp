// run-tool: OpenSim's setup files for subject01 against OpenSim 4.6's own outputs (skipped
// without ../shared), and setup files made here on the bundled model (run anywhere): every
// element honoured or refused at its line.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/dynamics/kinematics_input.h"
#include "core/dynamics/motion_dynamics.h"
#include "core/io/table.h"
#include "core/setup/analyze_tool.h"
#include "core/setup/id_tool.h"
#include "core/setup/run_tool.h"
#include "test_support.h"
#include "tests/max_error.h"

namespace gaitapp {
namespace {

namespace fs = std::filesystem;

// Largest |a - b| over b's rows and columns, matched by label (b's labels must all be in a).
double maxDiff(const Table& a, const Table& b, int ncolumns = -1) {
  EXPECT_GE(a.nrow(), b.nrow());
  test::MaxError d;
  const int nc = ncolumns < 0 ? b.ncol() : ncolumns;
  for (int r = 0; r < b.nrow() && r < a.nrow(); ++r) {
    EXPECT_NEAR(a.time[r], b.time[r], 1e-12);
    for (int c = 0; c < nc; ++c) d.add(a.data(r, a.columnIndex(b.labels[c])) - b.data(r, c));
  }
  return d.value();  // NaN when any sample was
}

// The shared setups (relative paths) copied with their inputs into a fresh folder.
std::string copySubject01(const std::string& tag) {
  const std::string src = test::referencePath("subject01_walk1");
  const std::string dir = test::tempDir(tag);
  for (const auto& e : fs::directory_iterator(src))
    if (e.path().extension() == ".xml" || e.path().filename() == "subject01_walk1_ik.mot" ||
        e.path().filename() == "subject01_walk1_grf.mot")
      fs::copy_file(e.path(), dir + "/" + e.path().filename().string());
  return dir;
}

TEST(RunToolSubject01, InverseDynamicsToolEqualsOpenSims) {
  GAITAPP_REQUIRE_REFERENCE(model, "models/subject01_simbody_adjusted.osim");
  GAITAPP_REQUIRE_REFERENCE(ref, "subject01_walk1/subject01_walk1_InverseDynamics.sto");
  const std::string dir = copySubject01("rt_id");
  const ToolRun r = runSetupFile(dir + "/subject01_walk1_id_setup.xml", test::builtinRegistry(), model);
  ASSERT_EQ(r.files, std::vector<std::string>{dir + "/id_out/subject01_walk1_InverseDynamics.sto"});
  const Table ours = readStorage(r.files[0]), theirs = readStorage(ref);
  EXPECT_EQ(ours.labels, theirs.labels);  // OpenSim 4.6's multibody-tree column order
  EXPECT_EQ(ours.nrow(), 73);
  EXPECT_LT(maxDiff(ours, theirs), 1e-6);  // measured 5.8e-8 N m
}

TEST(RunToolSubject01, AnalyzeToolEqualsOpenSims) {
  GAITAPP_REQUIRE_REFERENCE(model, "models/subject01_simbody_adjusted.osim");
  GAITAPP_REQUIRE_REFERENCE(ref, "subject01_walk1");
  const std::string dir = copySubject01("rt_analyze");
  // OpenSim's setup as it is (compute_moments, fibers in equilibrium).
  const ToolRun r = runSetupFile(dir + "/subject01_walk1_analyze_setup.xml", test::builtinRegistry(), model);
  // Kinematics q, u, dudt; SO activation, force, controls; MuscleAnalysis 18 + 10 x (MomentArm, Moment).
  EXPECT_EQ(r.files.size(), 3u + 3u + 18u + 20u);
  // OpenSim 4.6 cannot equilibrate the same two muscles at the same two frames ("unable to
  // equilibrate muscles at time = 1.3999989399999029 / 1.4166655999999023") and leaves them at
  // default_fiber_length: reported once each.
  ASSERT_EQ(r.warnings.size(), 2u);
  EXPECT_NE(r.warnings[0].find("t = 1.399999 s: muscle 'grac_r'"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[1].find("t = 1.416666 s: muscle 'flex_hal_r'"), std::string::npos) << r.warnings[1];
  const std::string out = dir + "/analyze_out/subject01_walk1_";
  auto cmp = [&](const std::string& name, int ncol = -1) {
    return maxDiff(readStorage(out + name), readStorage(ref + "/subject01_walk1_" + name), ncol);
  };
  EXPECT_LT(cmp("Kinematics_q.sto"), 1e-12);                        // measured 8.6e-14 rad
  EXPECT_LT(cmp("Kinematics_u.sto"), 1e-10);                        // 5.1e-12 rad/s
  EXPECT_LT(cmp("MuscleAnalysis_Length.sto"), 1e-13);               // 2.1e-15 m
  EXPECT_LT(cmp("MuscleAnalysis_MomentArm_knee_angle_r.sto"), 1e-13);  // 5.6e-16 m
  EXPECT_LT(cmp("MuscleAnalysis_MomentArm_hip_adduction_l.sto"), 1e-13);
  // Fibers in equilibrium at the default activation (OpenSim's 37 frames to 1.2 s, 92 muscles).
  EXPECT_LT(cmp("MuscleAnalysis_FiberLength.sto"), 1e-9);
  EXPECT_LT(cmp("MuscleAnalysis_TendonLength.sto"), 1e-9);
  // SO: OpenSim's target accelerations differ from the motion's by up to 0.01 rad/s^2 (see
  // docs/static_optimization.md), so activations agree to 0.006.
  EXPECT_LT(cmp("StaticOptimization_activation.sto"), 0.01);
  const Table f = readStorage(out + "StaticOptimization_force.sto");
  const Table fo = readStorage(ref + "/subject01_walk1_StaticOptimization_force.sto");
  // OpenSim's force file also lists the two ExternalForces (18 columns) after the 98 actuators.
  ASSERT_EQ(f.ncol(), 98);
  EXPECT_EQ(std::vector<std::string>(fo.labels.begin(), fo.labels.begin() + 98), f.labels);
}

// --- Anywhere: setups on the bundled model ---

const std::string kBundled = test::sourceDir() + "/models/osim/komura2004_29dof86.osim";

std::string writeFile(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

// A knee swing on the bundled model (radians) and an ID setup for it.
std::string idSetup(const std::string& dir, const std::string& extra) {
  auto model = loadModel(kBundled, test::builtinRegistry());
  std::ofstream m(dir + "/motion.mot");
  m << "Coordinates\nversion=1\nnRows=31\nnColumns=" << model->ncoord() + 1 << "\ninDegrees=no\nendheader\ntime";
  for (const auto& c : model->coordinates()) m << '\t' << c.name;
  m << '\n';
  for (int f = 0; f <= 30; ++f) {
    const double t = 0.01 * f;
    m << t;
    for (const auto& c : model->coordinates())
      m << '\t' << (c.name == "pelvis_ty" ? 0.95 : c.name == "knee_angle_r" ? -0.5 + 0.3 * std::sin(6 * t) : c.defaultValue);
    m << '\n';
  }
  return writeFile(dir + "/id_setup.xml",
                   "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"40000\">\n<InverseDynamicsTool name=\"swing\">\n"
                   "<results_directory>out</results_directory>\n<model_file>" + kBundled + "</model_file>\n"
                   "<time_range>0.05 0.25</time_range>\n<forces_to_exclude>Muscles</forces_to_exclude>\n"
                   "<coordinates_file>motion.mot</coordinates_file>\n" + extra +
                   "<output_gen_force_file>id.sto</output_gen_force_file>\n</InverseDynamicsTool>\n</OpenSimDocument>\n");
}

TEST(RunTool, InverseDynamicsToolWritesTreeOrderOverTheTimeRange) {
  const std::string dir = test::tempDir("rt_id_bundled");
  const ToolRun r = runSetupFile(idSetup(dir, ""), test::builtinRegistry(), "");
  const Table t = readStorage(dir + "/out/id.sto");
  EXPECT_EQ(t.nrow(), 21);
  EXPECT_NEAR(t.time[0], 0.05, 1e-12);
  EXPECT_NEAR(t.time[t.nrow() - 1], 0.25, 1e-12);
  auto model = loadModel(kBundled, test::builtinRegistry());
  int previous = -1;
  for (const auto& l : t.labels) {  // every coordinate once, in mobility order
    const int c = model->coordinateIndex(l.substr(0, l.rfind('_')));
    ASSERT_GE(c, 0) << l;
    EXPECT_GT(model->coordinates()[c].uIndex, previous) << l;
    previous = model->coordinates()[c].uIndex;
  }
  EXPECT_EQ(t.header.count("gaitapp_version"), 1u);
  // The same numbers as the core's inverse dynamics over the same motion, column by label.
  KinematicsOptions k;
  k.coordinatesFile = dir + "/motion.mot";
  const Motion m = readKinematics(*model, k);
  const Eigen::MatrixXd tau = inverseDynamicsOverMotion(*model, m, nullptr);
  ASSERT_NEAR(m.time[5], t.time[0], 1e-12);
  for (int c = 0; c < model->ncoord(); ++c) {
    const auto& ci = model->coordinates()[c];
    const Eigen::VectorXd col = t.column(ci.name + (ci.motionType == MotionType::Rotational ? "_moment" : "_force"));
    EXPECT_EQ(test::maxAbs(col - tau.col(c).segment(5, 21)), 0) << ci.name;
  }
  EXPECT_GT(t.column("knee_angle_r_moment").maxCoeff() - t.column("knee_angle_r_moment").minCoeff(), 0.1);
}

TEST(RunTool, EveryUnhonouredElementIsRefusedAtItsLine) {
  const std::string dir = test::tempDir("rt_refuse");
  auto errorOf = [&](const std::string& extra) {
    try {
      runSetupFile(idSetup(dir, extra), test::builtinRegistry(), "");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // Line 9 of the setup: the extra element.
  EXPECT_NE(errorOf("<unknown_thing>1</unknown_thing>\n").find("id_setup.xml:9: <unknown_thing>"), std::string::npos);
  EXPECT_NE(errorOf("<joints_to_report_body_forces>knee_r</joints_to_report_body_forces>\n").find("id_setup.xml:9"),
            std::string::npos);
  EXPECT_NE(errorOf("<lowpass_cutoff_frequency_for_coordinates>six</lowpass_cutoff_frequency_for_coordinates>\n").find("id_setup.xml:9"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(dir + "/out/id.sto"));
  // Muscles left in: gaitapp's ID applies no model forces, so it refuses rather than differ.
  std::string text = test::slurp(idSetup(dir, ""));
  writeFile(dir + "/id_setup.xml", test::replaced(text, "<forces_to_exclude>Muscles</forces_to_exclude>", "<forces_to_exclude />"));
  try {
    runSetupFile(dir + "/id_setup.xml", test::builtinRegistry(), "");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("id_setup.xml:7"), std::string::npos) << e.what();
  }
  // Another tool.
  writeFile(dir + "/cmc.xml", "<OpenSimDocument Version=\"40000\">\n<CMCTool name=\"x\"/>\n</OpenSimDocument>\n");
  EXPECT_THROW(runSetupFile(dir + "/cmc.xml", test::builtinRegistry(), ""), InputError);
}

TEST(RunTool, PrintedTemplatesReadBack) {
  const std::string dir = test::tempDir("rt_templates");
  for (const char* tool : {"InverseKinematicsTool", "InverseDynamicsTool", "AnalyzeTool"}) {
    SetupDocument doc;
    loadSetup(writeFile(dir + "/" + tool + ".xml", setupTemplate(tool)), doc);
    EXPECT_EQ(doc.toolType(), tool);
    if (doc.toolType() == "InverseKinematicsTool") {
      const IkToolSetup s = readIkTool(doc);
      EXPECT_EQ(s.markerTasks.size(), 1u);
      EXPECT_EQ(s.coordinateTasks.size(), 1u);
    } else if (doc.toolType() == "InverseDynamicsTool") {
      EXPECT_EQ(readIdTool(doc).lowpassHz, 6);
    } else {
      EXPECT_EQ(readAnalyzeTool(doc).analyses.size(), 3u);
    }
  }
  EXPECT_THROW(setupTemplate("ScaleTool"), InputError);
}

}  // namespace
}  // namespace gaitapp
