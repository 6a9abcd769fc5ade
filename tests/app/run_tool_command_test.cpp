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

}  // namespace
}  // namespace gaitapp
