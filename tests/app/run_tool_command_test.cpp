// `gaitapp run-tool`, `print-setup` and `--version` from the command line.
#include <filesystem>
#include <fstream>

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
