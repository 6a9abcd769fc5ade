#include "core/io/json_file.h"

#include <cmath>
#include <filesystem>
#include <limits>

#include <gtest/gtest.h>

#include "core/common/error.h"
#include "test_support.h"

namespace gaitapp {
namespace {

TEST(JsonFile, WritesFiniteJson) {
  const std::string p = test::tempDir("json") + "/s.json";
  nlohmann::ordered_json j;
  j["a"] = 1.5;
  j["b"] = {{"c", {1, 2}}};
  writeJsonAtomically(p, j);
  EXPECT_EQ(test::slurp(p), j.dump(2) + "\n");
}

TEST(JsonFile, ANonFiniteNumberIsANumericalFailureNamingTheKeyAndNoFile) {
  const std::string p = test::tempDir("json") + "/s.json";
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}) {
    nlohmann::ordered_json j;
    j["normal"] = {{"speed_m_s", 1.2}, {"torques", {0.0, bad}}};
    try {
      writeJsonAtomically(p, j);
      FAIL() << "wrote " << bad;
    } catch (const NumericalError& e) {
      EXPECT_NE(std::string(e.what()).find("normal.torques[1]"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(p));
  }
}

}  // namespace
}  // namespace gaitapp
