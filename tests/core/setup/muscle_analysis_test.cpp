// AnalyzeTool's muscle-state outputs against OpenSim 4.6: MuscleAnalysis's fiber and tendon
// files, MomentArm_/Moment_ (compute_moments), Kinematics' forward-dynamics _dudt.sto and
// StaticOptimization's _controls.xml, on reduced subject01 setups whose OpenSim outputs
// tools/make_analyze_golden.py wrote to tests/data/analyze_tool/ (the inputs come from
// ../shared: skipped without it; the whole trial's FiberLength and TendonLength are checked in
// run_tool_test.cpp), and what runs anywhere.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include "core/io/table.h"
#include "core/model/model.h"
#include "core/setup/muscle_analysis.h"
#include "core/setup/run_tool.h"
#include "test_support.h"
#include "tests/max_error.h"

namespace gaitapp {
namespace {

namespace fs = std::filesystem;

const std::string kGolden = test::sourceDir() + "/tests/data/analyze_tool";

// Largest |ours - theirs| relative to max(1, |theirs|) over theirs' rows and columns, by label.
double relDiff(const Table& ours, const Table& theirs) {
  EXPECT_EQ(ours.nrow(), theirs.nrow());
  EXPECT_EQ(ours.labels, theirs.labels);
  test::MaxError d;
  for (int r = 0; r < theirs.nrow() && r < ours.nrow(); ++r) {
    EXPECT_NEAR(ours.time[r], theirs.time[r], 1e-12);
    for (int c = 0; c < theirs.ncol(); ++c) {
      const double b = theirs.data(r, c);
      d.add((ours.data(r, ours.columnIndex(theirs.labels[c])) - b) / std::max(1.0, std::abs(b)));
    }
  }
  return d.value();
}

// subject01's inputs and a golden setup in a fresh folder; runs it and returns the folder.
std::string runGoldenSetup(const std::string& tag, const std::string& setup, const std::string& model) {
  const std::string src = test::referencePath("subject01_walk1");
  const std::string dir = test::tempDir(tag);
  for (const auto& e : fs::directory_iterator(src))
    if (e.path().extension() == ".xml" || e.path().extension() == ".mot")
      fs::copy_file(e.path(), dir + "/" + e.path().filename().string());
  fs::copy_file(kGolden + "/" + setup, dir + "/" + setup);
  const ToolRun r = runSetupFile(dir + "/" + setup, test::builtinRegistry(), model);
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
  return dir;
}

// Every golden .sto equals ours within `tolerance` (relative above 1).
void expectFilesEqualOpenSims(const std::string& ours, const std::string& golden, double tolerance) {
  int compared = 0;
  for (const auto& e : fs::directory_iterator(golden)) {
    if (e.path().extension() != ".sto") continue;
    const std::string name = e.path().filename().string();
    ASSERT_TRUE(fs::exists(ours + "/" + name)) << name;
    const double d = relDiff(readStorage(ours + "/" + name), readStorage(e.path().string()));
    EXPECT_LT(d, tolerance) << name;
    ++compared;
  }
  EXPECT_GT(compared, 0);
}

TEST(MuscleAnalysisSubject01, EveryFileOfTheEquilibriumSetupEqualsOpenSims) {
  GAITAPP_REQUIRE_REFERENCE(model, "models/subject01_simbody_adjusted.osim");
  const std::string dir = runGoldenSetup("ma_eq", "analyze_equilibrium.xml", model);
  // 3 Kinematics + 18 MuscleAnalysis + 2 x 3 MomentArm/Moment: the same names as OpenSim's.
  expectFilesEqualOpenSims(dir + "/eq", kGolden + "/eq", 1e-9);  // measured 2.5e-11 (TendonPower)
  int sto = 0;
  for (const auto& e : fs::directory_iterator(dir + "/eq")) sto += e.path().extension() == ".sto";
  EXPECT_EQ(sto, 3 + 18 + 6 + 2);  // + SO's activation and force files
}

TEST(MuscleAnalysisSubject01, DefaultFiberLengthsWithoutEquilibriumEqualOpenSims) {
  GAITAPP_REQUIRE_REFERENCE(model, "models/subject01_simbody_adjusted.osim");
  const std::string dir = runGoldenSetup("ma_default", "analyze_default_fibers.xml", model);
  expectFilesEqualOpenSims(dir + "/default", kGolden + "/default", 1e-9);  // measured 4.3e-13
  const Table f = readStorage(dir + "/default/subject01_walk1_MuscleAnalysis_FiberLength.sto");
  EXPECT_EQ(f.data.minCoeff(), 0.1);  // default_fiber_length, as OpenSim leaves it
  EXPECT_EQ(f.data.maxCoeff(), 0.1);
}

// OpenSim's ControlSet: the same elements as OpenSim's file for the actuators it holds, node
// times OpenSim's, values our activation file's.
TEST(MuscleAnalysisSubject01, StaticOptimizationControlsFileHasOpenSimsLayout) {
  GAITAPP_REQUIRE_REFERENCE(model, "models/subject01_simbody_adjusted.osim");
  const std::string dir = runGoldenSetup("ma_controls", "analyze_equilibrium.xml", model);
  tinyxml2::XMLDocument ours, theirs;
  ASSERT_EQ(ours.LoadFile((dir + "/eq/subject01_walk1_StaticOptimization_controls.xml").c_str()), tinyxml2::XML_SUCCESS);
  ASSERT_EQ(theirs.LoadFile((kGolden + "/eq/subject01_walk1_StaticOptimization_controls.xml").c_str()), tinyxml2::XML_SUCCESS);
  const Table act = readStorage(dir + "/eq/subject01_walk1_StaticOptimization_activation.sto");
  auto objects = [](tinyxml2::XMLDocument& d) {
    return d.FirstChildElement("OpenSimDocument")->FirstChildElement("ControlSet")->FirstChildElement("objects");
  };
  int n = 0;
  for (auto* t = objects(theirs)->FirstChildElement("ControlLinear"); t; t = t->NextSiblingElement("ControlLinear")) {
    const std::string name = t->Attribute("name");
    const tinyxml2::XMLElement* o = objects(ours)->FirstChildElement("ControlLinear");
    while (o && name != o->Attribute("name")) o = o->NextSiblingElement("ControlLinear");
    ASSERT_TRUE(o) << name;
    const tinyxml2::XMLElement *a = o->FirstChildElement(), *b = t->FirstChildElement();
    for (; a && b; a = a->NextSiblingElement(), b = b->NextSiblingElement()) {
      EXPECT_STREQ(a->Name(), b->Name()) << name;
      if (std::string(a->Name()) != "x_nodes") {
        EXPECT_STREQ(a->GetText(), b->GetText()) << name << " " << a->Name();
      }
    }
    EXPECT_FALSE(a || b) << name;
    const int col = act.columnIndex(name);
    int row = 0;
    const tinyxml2::XMLElement* bn = t->FirstChildElement("x_nodes")->FirstChildElement("ControlLinearNode");
    for (auto* an = o->FirstChildElement("x_nodes")->FirstChildElement("ControlLinearNode"); an;
         an = an->NextSiblingElement(), bn = bn ? bn->NextSiblingElement() : nullptr, ++row) {
      ASSERT_TRUE(bn) << name;
      EXPECT_NEAR(an->FirstChildElement("t")->DoubleText(), bn->FirstChildElement("t")->DoubleText(), 1e-12);
      EXPECT_EQ(an->FirstChildElement("value")->DoubleText(), act.data(row, col)) << name;
      EXPECT_NEAR(an->FirstChildElement("value")->DoubleText(), bn->FirstChildElement("value")->DoubleText(), 0.01) << name;
    }
    EXPECT_EQ(row, 7);
    ++n;
  }
  EXPECT_EQ(n, 3);
}

// --- Anywhere ---

const std::string kChain = test::sourceDir() + "/tests/data/fixtures/chain.osim";  // Thelen 'lift', Millard 'turn'

// An AnalyzeTool setup on chain.osim over a still motion (11 frames) with `analyses`.
std::string chainSetup(const std::string& dir, const std::string& analyses) {
  auto model = loadModel(kChain, test::builtinRegistry());
  std::ofstream m(dir + "/still.mot");
  m << "Coordinates\nversion=1\nnRows=11\nnColumns=" << model->ncoord() + 1 << "\ninDegrees=no\nendheader\ntime";
  for (const auto& c : model->coordinates()) m << '\t' << c.name;
  m << '\n';
  for (int f = 0; f <= 10; ++f) {
    m << 0.01 * f;
    for (const auto& c : model->coordinates()) m << '\t' << c.defaultValue;
    m << '\n';
  }
  std::ofstream(dir + "/setup.xml") << "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"40000\">\n<AnalyzeTool name=\"still\">\n"
                                       "<model_file>" + kChain + "</model_file>\n<results_directory>out</results_directory>\n"
                                       "<solve_for_equilibrium_for_auxiliary_states>true</solve_for_equilibrium_for_auxiliary_states>\n"
                                       "<AnalysisSet name=\"Analyses\">\n<objects>\n" + analyses +
                                       "</objects>\n</AnalysisSet>\n<coordinates_file>still.mot</coordinates_file>\n"
                                       "</AnalyzeTool>\n</OpenSimDocument>\n";
  return dir + "/setup.xml";
}

std::string errorOf(const std::string& setup) {
  try {
    runSetupFile(setup, test::builtinRegistry(), "");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MuscleAnalysis, AMuscleWithoutFiberStateIsRefusedAtTheAnalysisLine) {
  const std::string dir = test::tempDir("ma_refuse");
  // Line 9: the analysis. MuscleAnalysis of every muscle needs the Millard muscle's fiber state.
  std::string e = errorOf(chainSetup(dir, "<MuscleAnalysis name=\"MA\">\n<muscle_list>all</muscle_list>\n</MuscleAnalysis>\n"));
  EXPECT_NE(e.find("setup.xml:9: <MuscleAnalysis>"), std::string::npos) << e;
  EXPECT_NE(e.find("'turn' (Millard2012EquilibriumMuscle)"), std::string::npos) << e;
  // Kinematics' accelerations need every muscle's tendon force.
  e = errorOf(chainSetup(dir, "<Kinematics name=\"K\">\n<coordinates>all</coordinates>\n</Kinematics>\n"));
  EXPECT_NE(e.find("setup.xml:9: <Kinematics>"), std::string::npos) << e;
  EXPECT_NE(e.find("_dudt.sto"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(dir + "/out"));  // nothing written
}

TEST(MuscleAnalysis, ComputeMomentsSelectsTheMomentArmAndMomentFiles) {
  const std::string dir = test::tempDir("ma_moments");
  auto run = [&](const char* computeMoments) {
    fs::remove_all(dir + "/out");
    return runSetupFile(chainSetup(dir, std::string("<MuscleAnalysis name=\"MA\">\n<muscle_list>lift</muscle_list>\n"
                                                    "<moment_arm_coordinate_list>all</moment_arm_coordinate_list>\n"
                                                    "<compute_moments>") + computeMoments + "</compute_moments>\n</MuscleAnalysis>\n"),
                        test::builtinRegistry(), "").files;
  };
  auto model = loadModel(kChain, test::builtinRegistry());
  EXPECT_EQ(run("false").size(), 18u);  // Length and the 17 fiber-state files, as OpenSim without moments
  const std::vector<std::string> files = run("true");
  ASSERT_EQ(files.size(), 18u + 2u * model->ncoord());
  // Moment = moment arm x tendon force, column by column.
  const Table f = readStorage(dir + "/out/still_MA_TendonForce.sto");
  EXPECT_GT(f.data.minCoeff(), 0);
  for (const auto& c : model->coordinates()) {
    const Table arm = readStorage(dir + "/out/still_MA_MomentArm_" + c.name + ".sto");
    const Table moment = readStorage(dir + "/out/still_MA_Moment_" + c.name + ".sto");
    EXPECT_EQ(arm.labels, std::vector<std::string>{"lift"});
    EXPECT_LT(test::maxAbs(moment.data - arm.data.cwiseProduct(f.data)), 1e-12) << c.name;
  }
}

TEST(MuscleAnalysis, TheFiberBalancesTheTendonInEquilibrium) {
  const std::string dir = test::tempDir("ma_balance");
  runSetupFile(chainSetup(dir, "<MuscleAnalysis name=\"MA\">\n<muscle_list>lift</muscle_list>\n"
                               "<compute_moments>false</compute_moments>\n</MuscleAnalysis>\n"),
               test::builtinRegistry(), "");
  auto col = [&](const char* name) { return readStorage(dir + "/out/still_MA_" + std::string(name) + ".sto").data; };
  // Along the tendon the active and passive fiber forces sum to the tendon force; the fiber
  // and the tendon make up the path; the motion is still, so the fiber does not move (to the
  // equilibrium's force tolerance 1e-8 F0 seen through the force-velocity curve at a = 0.05:
  // measured 1.7e-8 m/s, against vmax l0 of the order of 1 m/s).
  const Eigen::MatrixXd tendon = col("TendonForce"), along = col("ActiveFiberForceAlongTendon") + col("PassiveFiberForceAlongTendon");
  EXPECT_LT(test::maxAbs(tendon - along), 1e-8 * tendon.maxCoeff());
  const Eigen::MatrixXd path = col("Length"), parts = col("TendonLength") + col("FiberLength").cwiseProduct(col("PennationAngle").array().cos().matrix());
  EXPECT_LT(test::maxAbs(path - parts), 1e-15);
  EXPECT_LT(col("FiberVelocity").cwiseAbs().maxCoeff(), 1e-6);
}

TEST(MuscleAnalysis, FiberStatesNeedAMuscleModelThatHasThem) {
  auto model = loadModel(test::sourceDir() + "/models/osim/komura2004_29dof86.osim", test::builtinRegistry());
  std::vector<int> all;
  for (int i = 0; i < model->nmuscle(); ++i) all.push_back(i);
  EXPECT_EQ(firstMuscleWithoutFiberState(*model, all), -1);  // Thelen2003Muscle throughout
}

}  // namespace
}  // namespace gaitapp
