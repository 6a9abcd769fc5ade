// `gaitapp run-tool`, `print-setup` and `--version` from the command line.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/common/version.h"
#include "test_support.h"

namespace gaitapp {
namespace {

TEST(RunToolCommand, VersionNamesReleaseAndRevision) {
  const auto r = test::runGaitapp({"--version"});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_EQ(r.out, versionLine() + "\n");
  EXPECT_NE(r.out.find(std::string("gaitapp ") + version() + " (git "), std::string::npos);
  EXPECT_NE(std::string(gitRevision()), "");
}

TEST(RunToolCommand, PrintSetupThenRunIsOneLocatedErrorWithExitStatus2) {
  const std::string dir = test::tempDir("rt_cmd");
  const auto p = test::runGaitapp({"print-setup", "InverseKinematicsTool"});
  ASSERT_EQ(p.exitCode, 0);
  std::ofstream(dir + "/ik.xml") << p.out;
  // The template names model.osim, which does not exist here: one line, exit status 2.
  const auto r = test::runGaitapp({"run-tool", dir + "/ik.xml"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(test::occurrences(r.err, "\n"), 1) << r.err;
  EXPECT_NE(r.err.find("model.osim"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/trial_ik.mot"));
  const auto u = test::runGaitapp({"print-setup", "CMCTool"});
  EXPECT_EQ(u.exitCode, 2);
  EXPECT_NE(u.err.find("InverseKinematicsTool"), std::string::npos);
}

TEST(RunToolCommand, ChainOfSetupsInOneProcess) {
  // subject01: markers -> IK (OpenSim's example setup) -> ID and AnalyzeTool/SO, which read the
  // .mot the IK writes: one `run-tool` with three setups, in order.
  GAITAPP_REQUIRE_SHARED(pipeline, "reference/opensim-models/data/gait2392_pipeline/subject01_Setup_IK.xml");
  GAITAPP_REQUIRE_REFERENCE(walk, "subject01_walk1");
  GAITAPP_REQUIRE_REFERENCE(model, "models/subject01_simbody_adjusted.osim");
  namespace fs = std::filesystem;
  const std::string dir = test::tempDir("rt_chain");
  const fs::path from = fs::path(pipeline).parent_path();
  for (const char* f : {"subject01_Setup_IK.xml", "subject01_walk1.trc"}) fs::copy_file(from / f, dir + "/" + f);
  for (const char* f : {"subject01_walk1_id_setup.xml", "subject01_walk1_so_setup.xml", "subject01_walk1_grf.mot",
                        "subject01_walk1_grf.xml", "gait2392_SO_Residual_Actuators.xml"})
    fs::copy_file(walk + "/" + f, dir + "/" + f);
  fs::copy_file(model, dir + "/subject01_simbody_adjusted.osim");
  fs::copy_file(model, dir + "/subject01_simbody.osim");
  const std::string ik = dir + "/subject01_Setup_IK.xml", id = dir + "/subject01_walk1_id_setup.xml",
                    so = dir + "/subject01_walk1_so_setup.xml";
  // A setup that fails ends the chain there: exit 2, the earlier ones done, the later not run.
  auto r = test::runGaitapp({"run-tool", ik, dir + "/missing_setup.xml", so});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("missing_setup.xml"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir + "/subject01_walk1_ik.mot"));
  EXPECT_FALSE(fs::exists(dir + "/so_out")) << "the setup after the failing one ran";
  fs::remove(dir + "/subject01_walk1_ik.mot");
  r = test::runGaitapp({"run-tool", ik, id, so});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(test::occurrences(r.out, "wrote "), 2 + 1 + 3) << r.out;  // .mot + errors; ID; activation, force, controls
  const std::string mot = test::slurp(dir + "/subject01_walk1_ik.mot");
  EXPECT_NE(mot.find("nRows=121"), std::string::npos);
  const char* outputs[] = {"/id_out/subject01_walk1_InverseDynamics.sto",
                           "/so_out/subject01_walk1_StaticOptimization_activation.sto",
                           "/so_out/subject01_walk1_StaticOptimization_force.sto"};
  // The setups of one run share the model, the kinematics and the ground reactions they read
  // (core/setup/tool_models.h): the same bytes as each setup in a process of its own, but the
  // version stamp.
  auto unstamped = [](const std::string& path) {
    std::string out, text = test::slurp(path);
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
      if (line.rfind("gaitapp_version=", 0) != 0) out += line + "\n";
    return out;
  };
  std::vector<std::string> together;
  for (const char* f : outputs) {
    EXPECT_TRUE(fs::exists(dir + f)) << f;
    together.push_back(unstamped(dir + f));
  }
  for (const std::string& setup : {id, so}) ASSERT_EQ(test::runGaitapp({"run-tool", setup}).exitCode, 0) << setup;
  for (size_t i = 0; i < std::size(outputs); ++i) EXPECT_EQ(unstamped(dir + outputs[i]), together[i]) << outputs[i];
  fs::remove_all(dir);
}

TEST(RunToolCommand, ManPageHoldsEveryCommandsHelp) {
  const std::string man = test::slurp(std::string(GAITAPP_BINARY_DIR) + "/gaitapp.1");
  ASSERT_FALSE(man.empty()) << "build/gaitapp.1 (target gaitapp_man) is missing";
  EXPECT_EQ(man.rfind(".TH GAITAPP 1", 0), 0u);
  const auto help = test::runGaitapp({"--help"});
  for (const char* cmd : {"inspect", "paths", "id", "so", "centroidal", "render", "sweep", "plugins", "run-tool", "print-setup"}) {
    const auto h = test::runGaitapp({cmd, "--help"});
    const std::string first = h.out.substr(0, h.out.find('\n'));
    EXPECT_NE(man.find(first), std::string::npos) << cmd << ": " << first;
    EXPECT_NE(help.out.find(std::string("  ") + cmd + " "), std::string::npos) << cmd;
  }
}

}  // namespace
}  // namespace gaitapp
