// core/setup/tool_models: setups of one run-tool invocation share a model file's load.
#include "core/setup/tool_models.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "test_support.h"

namespace gaitapp {
namespace {

namespace fs = std::filesystem;

TEST(ToolModels, OneLoadPerFileOrContentAndAFreshOneWhenTheFileChanges) {
  const std::string dir = test::tempDir("tool_models");
  const std::string a = dir + "/a.osim", b = dir + "/b.osim";
  fs::copy_file(test::sourceDir() + "/models/osim/komura2004_29dof86.osim", a);
  fs::copy_file(a, b);
  ToolPaths paths;
  paths.modelFile = a;
  ToolModels models;
  const auto first = models.load(paths, "", test::builtinRegistry());
  // The same file by another spelling of its path: the same model.
  paths.modelFile = dir + "/./a.osim";
  EXPECT_EQ(models.load(paths, "", test::builtinRegistry()).get(), first.get());
  // Another file with the same bytes (here as the override): the same model.
  EXPECT_EQ(models.load(paths, b, test::builtinRegistry()).get(), first.get());
  // A changed file: loaded anew.
  std::ofstream(a, std::ios::app) << "\n<!-- edited -->\n";
  const auto edited = models.load(paths, "", test::builtinRegistry());
  EXPECT_NE(edited.get(), first.get());
  EXPECT_EQ(edited->nmuscle(), first->nmuscle());
  // Without a cache, every call loads.
  EXPECT_NE(toolModel(paths, "", test::builtinRegistry(), nullptr).get(), edited.get());
  paths.modelFile.clear();
  EXPECT_THROW(models.load(paths, "", test::builtinRegistry()), InputError);  // no model_file
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gaitapp
