// `gaitapp plugins` and --plugin: the listing shows every item with its parameters and
// origin; through the executable each plugin error is one line and a non-zero exit.
#include "app/plugins_command.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

#include "app/commands.h"
#include "core/plugin/plugin_loader.h"
#include "examples/zajac_plugin_support.h"
#include "plugins/builtin/register_builtins.h"
#include "test_support.h"

namespace gaitapp {
namespace {

std::string exe() {
  const char* e = std::getenv("GAITAPP_EXE");
  return e ? e : std::string(GAITAPP_BINARY_DIR) + "/app/gaitapp";
}

struct RunResult {
  int status = -1;
  std::string out, err;
};

// Runs gaitapp with the arguments (shell-quoted by the caller), capturing both streams.
RunResult runGaitapp(const std::string& args) {
  const std::string dir = test::tempDir("plugins_cmd");
  const std::string cmd = "env -u GAITAPP_PLUGIN_PATH '" + exe() + "' " + args + " >" + dir +
                          "/out 2>" + dir + "/err";
  RunResult r;
  const int raw = std::system(cmd.c_str());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = test::slurp(dir + "/out");
  r.err = test::slurp(dir + "/err");
  return r;
}

TEST(PluginsCommand, ListsBuiltinsWithParameters) {
  std::ostringstream os;
  app::printPlugins(test::builtinRegistry(), os);
  const std::string s = os.str();
  EXPECT_NE(s.find("Thelen2003Muscle  [builtin]"), std::string::npos) << s;
  EXPECT_NE(s.find("Millard2012EquilibriumMuscle  [builtin]"), std::string::npos) << s;
  EXPECT_NE(s.find("max_isometric_force"), std::string::npos) << s;
  EXPECT_NE(s.find("eipm  [builtin]"), std::string::npos) << s;
  EXPECT_NE(s.find("x_oto"), std::string::npos) << s;
}

TEST(PluginsCommand, PluginOptionLoadsAndIsRemovedFromArguments) {
  Registry r;
  registerBuiltins(r);
  std::vector<std::string> args = {"a", "--plugin", test::zajacPluginPath(), "b"};
  app::loadCommandLinePlugins(r, args);
  EXPECT_EQ(args, (std::vector<std::string>{"a", "b"}));
  std::ostringstream os;
  app::printPlugins(r, os);
  EXPECT_NE(os.str().find("ZajacRigidTendonMuscle  [" +
                          std::filesystem::canonical(test::zajacPluginPath()).string() + "]"),
            std::string::npos) << os.str();
  EXPECT_NE(os.str().find("hill_curvature"), std::string::npos);
}

TEST(PluginsCommand, PluginOptionWithoutFileIsAUsageError) {
  Registry r;
  std::vector<std::string> args = {"--plugin"};
  EXPECT_THROW(app::loadCommandLinePlugins(r, args), app::UsageError);
}

TEST(PluginsCommand, ExecutableListsALoadedPlugin) {
  const RunResult r = runGaitapp("plugins --plugin '" + test::zajacPluginPath() + "'");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("ZajacRigidTendonMuscle"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Thelen2003Muscle  [builtin]"), std::string::npos) << r.out;
}

// Each bad plugin: non-zero exit, nothing on stdout, exactly one line on stderr.
void expectOneLineFailure(const std::string& lib, const std::string& part) {
  const RunResult r = runGaitapp("plugins --plugin '" + lib + "'");
  EXPECT_NE(r.status, 0) << lib;
  EXPECT_TRUE(r.out.empty()) << r.out;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
  std::printf("[ stderr ] %s", r.err.c_str());
}

TEST(PluginsCommand, ExecutableRefusesNonPlugin) {
  expectOneLineFailure(std::string(GAITAPP_FIXTURE_GOOD_DIR) + "/libfixture_not_a_plugin.so",
                       "is not a gaitapp plugin");
}

TEST(PluginsCommand, ExecutableRefusesVersionMismatch) {
  expectOneLineFailure(std::string(GAITAPP_FIXTURE_BAD_DIR) + "/libfixture_wrong_version.so",
                       "API version 999");
}

TEST(PluginsCommand, ExecutableRefusesDuplicateName) {
  expectOneLineFailure(std::string(GAITAPP_FIXTURE_BAD_DIR) + "/libfixture_duplicate_name.so",
                       "registered twice (by builtin and by ");
}

TEST(PluginsCommand, ExecutableRefusesThrowingRegistration) {
  expectOneLineFailure(std::string(GAITAPP_FIXTURE_BAD_DIR) + "/libfixture_throwing.so",
                       "fixture registration failed on purpose");
}

}  // namespace
}  // namespace gaitapp
