// The generated gaits against their golden files (tests/data/golden/<case>/, made by
// tools/update_golden.py from the cases in tests/data/golden/cases.tsv): every coordinate,
// joint torque, muscle force, activation, COG, ground-force and angular-momentum sample at
// every frame, the optimizer's iterations and every summary field. A change meant to move
// the gait regenerates them in the same commit; the tool prints what moved.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/io/table.h"
#include "max_error.h"
#include "test_support.h"

namespace gaitapp {
namespace {

namespace fs = std::filesystem;

struct GoldenCase {
  std::string name;   // folder under tests/data/golden
  std::string study;  // relative to the source folder
  std::string from, to;  // text edit applied to the study (empty: none)
  std::string threads;
};

std::string goldenDir() { return test::dataPath("golden"); }

std::vector<GoldenCase> readCases() {
  std::vector<GoldenCase> out;
  std::ifstream in(goldenDir() + "/cases.tsv");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream is(line);
    GoldenCase c;
    std::string edit;
    std::getline(is, c.name, '\t');
    std::getline(is, c.study, '\t');
    std::getline(is, edit, '\t');
    std::getline(is, c.threads);
    if (edit != "-") {
      const auto arrow = edit.find("=>");
      c.from = edit.substr(0, arrow);
      c.to = edit.substr(arrow + 2);
    }
    out.push_back(c);
  }
  return out;
}

GoldenCase findCase(const std::string& name) {
  for (const GoldenCase& c : readCases())
    if (c.name == name) return c;
  ADD_FAILURE() << "no case " << name << " in tests/data/golden/cases.tsv";
  return {};
}

// Runs the case's study into a fresh folder (no report) and returns that folder.
std::string runCase(const GoldenCase& c) {
  const std::string dir = test::tempDir("golden_" + c.name);
  std::string study = test::sourceDir() + "/" + c.study;
  if (!c.from.empty()) {
    // The edited copy (the examples name no relative input, and --out replaces <output>).
    const std::string text = test::replaced(test::slurp(study), c.from, c.to);
    study = dir + "/study.xml";
    std::ofstream(study) << text;
  }
  auto r = test::runGaitapp({study, "--out", dir + "/out", "--no-report", "--threads", c.threads});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  return dir + "/out";
}

// Absolute tolerance of one column: 1e-6 in the file's unit (deg, m, N m, kg m^2/s, activation)
// and 1e-4 N for forces (muscle forces, ground forces).
double tolerance(const std::string& file, const std::string& column) {
  if (file.find("muscle_forces") != std::string::npos) return 1e-4;
  if (file.find("com.sto") != std::string::npos && column.rfind("grf_", 0) == 0 &&
      column.find("_cop_") == std::string::npos && column.find("_moment") == std::string::npos)
    return 1e-4;
  return 1e-6;
}

// Every column of a produced table against the golden one; the same labels and times.
void compareTable(const std::string& rel, const std::string& produced, const std::string& golden) {
  SCOPED_TRACE(rel);
  ASSERT_TRUE(fs::exists(produced)) << produced;
  const Table got = readStorage(produced), want = readStorage(golden);
  ASSERT_EQ(got.labels, want.labels);
  ASSERT_EQ(got.nrow(), want.nrow());
  ASSERT_GT(want.nrow(), 0);
  EXPECT_TRUE(test::maxAbs(got.time - want.time) <= 1e-9) << "time stamps";
  for (int c = 0; c < want.ncol(); ++c) {
    const std::string& label = want.labels[c];
    if (label == "elapsed_s") continue;  // wall clock
    test::MaxError e;
    for (int r = 0; r < want.nrow(); ++r)
      e.add(got.data(r, c) - want.data(r, c), [&] { return "t " + std::to_string(want.time[r]); });
    EXPECT_TRUE(e.within(tolerance(rel, label))) << label;
  }
}

// Every field of the produced summary against the golden one: numbers to 1e-9 (relative to
// max(1, |golden|)), strings and shapes exactly; wall-clock fields and the model's folder
// are not compared.
void compareJson(const nlohmann::json& got, const nlohmann::json& want, const std::string& path, int& compared) {
  if (want.is_object()) {
    ASSERT_TRUE(got.is_object()) << path;
    for (auto it = want.begin(); it != want.end(); ++it) {
      if (it.key() == "wall_s" || it.key() == "git_revision" || it.key() == "gaitapp_version") continue;  // volatile
      ASSERT_TRUE(got.contains(it.key())) << path << "/" << it.key() << " is missing";
      compareJson(got[it.key()], it.value(), path + "/" + it.key(), compared);
    }
    for (auto it = got.begin(); it != got.end(); ++it)
      EXPECT_TRUE(want.contains(it.key())) << path << "/" << it.key() << " is new: regenerate the golden files";
  } else if (want.is_array()) {
    ASSERT_TRUE(got.is_array()) << path;
    ASSERT_EQ(got.size(), want.size()) << path;
    for (size_t i = 0; i < want.size(); ++i) compareJson(got[i], want[i], path + "/" + std::to_string(i), compared);
  } else if (want.is_number()) {
    ASSERT_TRUE(got.is_number()) << path << " = " << got.dump();
    const double g = got.get<double>(), w = want.get<double>();
    ++compared;
    EXPECT_TRUE(std::isfinite(g)) << path;
    EXPECT_LE(std::abs(g - w), 1e-9 * std::max(1.0, std::abs(w))) << path << ": " << g << " (golden " << w << ")";
  } else if (path == "/model") {
    EXPECT_EQ(fs::path(got.get<std::string>()).filename(), fs::path(want.get<std::string>()).filename());
  } else {
    ++compared;
    EXPECT_EQ(got, want) << path;
  }
}

// The whole output folder of a case against its golden folder: the same files, each equal.
void expectGolden(const std::string& name) {
  const GoldenCase c = findCase(name);
  ASSERT_FALSE(c.study.empty());
  const std::string golden = goldenDir() + "/" + name, out = runCase(c);
  int tables = 0;
  for (const auto& e : fs::recursive_directory_iterator(golden)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), golden).string();
    if (e.path().extension() == ".sto" || e.path().extension() == ".mot") {
      compareTable(rel, out + "/" + rel, e.path().string());
      ++tables;
    }
  }
  // No output table without a golden one.
  for (const auto& e : fs::recursive_directory_iterator(out))
    if (e.is_regular_file() && (e.path().extension() == ".sto" || e.path().extension() == ".mot"))
      EXPECT_TRUE(fs::exists(golden + "/" + fs::relative(e.path(), out).string()))
          << fs::relative(e.path(), out) << " has no golden file: regenerate them (tools/update_golden.py)";
  EXPECT_GE(tables, 6);
  int fields = 0;
  compareJson(nlohmann::json::parse(test::slurp(out + "/summary.json")),
              nlohmann::json::parse(test::slurp(golden + "/summary.json")), "", fields);
  EXPECT_GE(fields, 30);
  fs::remove_all(fs::path(out).parent_path());
}

TEST(GoldenGait, NormalGaitEqualsItsGoldenFiles) { expectGolden("normal_gait"); }

TEST(GoldenGait, ReducedGmedStudyEqualsItsGoldenFiles) { expectGolden("gmed_weakness_3it"); }

TEST(GoldenGait, CaseListNamesEveryGoldenFolder) {
  const auto cases = readCases();
  ASSERT_EQ(cases.size(), 2u);
  for (const auto& e : fs::directory_iterator(goldenDir())) {
    if (!e.is_directory()) continue;
    bool listed = false;
    for (const auto& c : cases) listed = listed || c.name == e.path().filename();
    EXPECT_TRUE(listed) << e.path() << " is not in cases.tsv";
  }
}

}  // namespace
}  // namespace gaitapp
