// summary.json's typed reader (core/study/study_summary.h): what the one writer wrote reads
// back to the same struct and the same bytes, and a missing or mistyped field is refused
// naming the file and the key.
#include "core/study/study_summary.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "core/common/error.h"
#include "test_support.h"

namespace gaitapp {
namespace {

// A summary with every part present (weakness, pathological gait, optimization, constraints),
// values that need all 17 digits, and both kinds of whole numbers.
StudySummary fullSummary() {
  StudySummary s;
  s.study = "gmed_weakness";
  s.model = "/models/komura.osim";
  s.planner = "eipm";
  s.weakness = "deactivate glut_med1_r";
  s.normal.speed = 1.138874463903778;
  s.normal.thoraxLeanTowardStance = -2.182036045113;
  s.normal.muscleForceIntegral = {{"glut_med1_r", 35.25}, {"add_brev_r", 0.1 + 0.2}};  // not alphabetical
  s.normal.warnings = 3;
  s.normal.wallSeconds = 0.5;
  s.pathological = s.normal;
  s.pathological->speed = 1.0 / 3.0;
  OptimizationSummary& o = s.optimization.emplace();
  o.iterations = 25;
  o.evaluations = 311;
  o.failedEvaluations = 2;
  o.failureCauses = {{"plan: x_oic", {2, "eipm.x_oic: no periodic solution"}}};
  o.bestFeasible = false;
  o.constraints = KeyedList<ConstraintSummary>{{"ms_before_to", {0.027, -1e-5}}};
  o.threads = 2;
  o.pInitial = {{"x_oto", -0.14}, {"c_y", 1.0}};
  o.pFinal = {{"x_oto", -0.1523456789012345}, {"c_y", 2.5}};
  o.objectiveInitial = 1234.5;
  o.objectiveFinal = 987.25;
  o.status = "Solve_Succeeded (stalled)";
  o.wallSeconds = 12.5;
  s.wallSeconds = 13.0;
  s.schemaVersion = 1;
  s.gaitappVersion = "0.1.0";
  s.gitRevision = "abc";
  return s;
}

// The error of reading `text`, "" if it reads.
std::string readError(const std::string& text) {
  try {
    parseStudySummary(text, "out/summary.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(StudySummary, WriteThenReadGivesTheSameSummary) {
  const StudySummary s = fullSummary();
  const std::string text = studySummaryJson(s).dump(2);
  const StudySummary r = parseStudySummary(text, "summary.json");
  EXPECT_EQ(studySummaryJson(r).dump(2), text);
  // Typed fields, exactly.
  EXPECT_EQ(r.normal.speed, s.normal.speed);
  EXPECT_EQ(r.pathological->speed, 1.0 / 3.0);
  ASSERT_EQ(r.normal.muscleForceIntegral.size(), 2u);
  EXPECT_EQ(r.normal.muscleForceIntegral[1].first, "add_brev_r");  // the file's order
  EXPECT_EQ(r.normal.muscleForceIntegral[1].second, 0.1 + 0.2);
  EXPECT_EQ(r.normal.warnings, 3);
  EXPECT_EQ(r.optimization->pFinal, s.optimization->pFinal);
  EXPECT_EQ(r.optimization->failureCauses[0].second.first, "eipm.x_oic: no periodic solution");
  EXPECT_EQ(r.optimization->failureCauses[0].second.count, 2);
  EXPECT_FALSE(r.optimization->bestFeasible);
  EXPECT_EQ(r.optimization->constraints->at(0).second.final, -1e-5);
  EXPECT_EQ(r.weakness, s.weakness);
  EXPECT_EQ(r.schemaVersion, 1);
  EXPECT_FALSE(r.optimization->interrupted());
}

TEST(StudySummary, OptionalPartsStayAbsent) {
  StudySummary s = fullSummary();
  s.weakness.reset();
  s.pathological.reset();
  s.optimization.reset();
  const nlohmann::ordered_json j = studySummaryJson(s);
  EXPECT_FALSE(j.contains("weakness") || j.contains("pathological") || j.contains("optimization"));
  const StudySummary r = readStudySummary(j, "summary.json");
  EXPECT_FALSE(r.weakness || r.pathological || r.optimization);
  EXPECT_EQ(&r.gait(), &r.normal);
}

// The golden studies' summary.json files (written by gaitapp) read and write back byte for byte.
TEST(StudySummary, GoldenSummariesRoundTripByteForByte) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(test::sourceDir() + "/tests/data/golden")) {
    const std::string path = e.path().string() + "/summary.json";
    if (!std::filesystem::exists(path)) continue;
    const std::string text = test::slurp(path);
    EXPECT_EQ(studySummaryJson(parseStudySummary(text, path)).dump(2) + "\n", text) << path;
    ++n;
  }
  EXPECT_GE(n, 2);
}

TEST(StudySummary, MissingFieldIsRefusedAtItsKey) {
  nlohmann::ordered_json j = studySummaryJson(fullSummary());
  j["pathological"].erase("speed_m_s");
  EXPECT_EQ(readError(j.dump()), "out/summary.json: <pathological.speed_m_s>: missing");
  j = studySummaryJson(fullSummary());
  j.erase("normal");
  EXPECT_EQ(readError(j.dump()), "out/summary.json: <normal>: missing");
}

TEST(StudySummary, MistypedFieldIsRefusedAtItsKey) {
  const nlohmann::ordered_json good = studySummaryJson(fullSummary());
  struct Case {
    const char* pointer;
    nlohmann::ordered_json value;
    const char* error;
  };
  const Case cases[] = {
      {"/optimization/p_final/x_oto", "left", "<optimization.p_final.x_oto>: expected a number, got a string"},
      {"/normal/muscle_force_integral_ns", nlohmann::ordered_json::array(),
       "<normal.muscle_force_integral_ns>: expected an object, got an array"},
      {"/optimization/iterations", 2.5, "<optimization.iterations>: expected a whole number, got a number"},
      {"/optimization/best_feasible", 1, "<optimization.best_feasible>: expected true or false, got a number"},
      {"/optimization/failure_causes/plan: x_oic/first", nullptr,
       "<optimization.failure_causes.plan: x_oic.first>: expected a string, got null"},
      {"/pathological", "none", "<pathological>: expected an object, got a string"},
      {"/wall_s", "4 s", "<wall_s>: expected a number, got a string"},
  };
  for (const auto& c : cases) {
    nlohmann::ordered_json j = good;
    j[nlohmann::ordered_json::json_pointer(c.pointer)] = c.value;
    EXPECT_EQ(readError(j.dump()), std::string("out/summary.json: ") + c.error) << c.pointer;
  }
}

TEST(StudySummary, TextThatIsNotJsonIsRefusedWithItsPosition) {
  const std::string e = readError("{\n  \"study\": \"x\",\n  \"normal\": {\"speed_m_s\": 1.2");
  EXPECT_EQ(e.rfind("out/summary.json: not JSON: parse error at line 3", 0), 0u) << e;
  EXPECT_EQ(readError("[1, 2]"), "out/summary.json: expected an object, got an array");
}

}  // namespace
}  // namespace gaitapp
