// Resuming a sweep (core/sweep/sweep_book.h): a study folder counts as done only with a
// summary.json that reads as a StudySummary (core/study/study_summary.h); a damaged one, valid
// JSON of other types or without a field included, an interrupted one and a folder left
// mid-swap (INCOMPLETE.txt) are rerun.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/sweep/sweep_book.h"
#include "core/sweep/sweep_spec.h"
#include "test_support.h"

namespace gaitapp {
namespace {

namespace fs = std::filesystem;

// Pending studies of a one-study sweep whose folder holds `summary` (and INCOMPLETE.txt if asked).
size_t pendingWith(const std::string& summary, bool midSwap = false) {
  const std::string dir = test::tempDir("sweep_book");
  std::ofstream(dir + "/sweep.xml") << "<GaitSweep name=\"t\">\n  <study>" << test::sourceDir()
                                    << "/examples/gmed_weakness/study.xml</study>\n  <axes>\n"
                                       "    <setting path=\"planner/step_length\">0.5</setting>\n  </axes>\n</GaitSweep>\n";
  const SweepSpec spec = readSweep(dir + "/sweep.xml");
  const std::vector<SweepStudy> studies = expandSweep(spec);
  const std::string out = dir + "/out", study = out + "/" + studies[0].id;
  fs::create_directories(study);
  std::ofstream(study + "/study.xml") << studies[0].studyXml;
  std::ofstream(study + "/summary.json") << summary;
  if (midSwap) std::ofstream(study + "/INCOMPLETE.txt") << "x";
  SweepBook book(spec, studies, out, false, nullptr);
  return book.pending().size();
}

// A summary.json as a study writes it (with an optimization), and with one field replaced.
std::string complete(const char* pointer = nullptr, const nlohmann::ordered_json& value = nullptr) {
  StudySummary s;
  s.study = "t";
  s.normal.muscleForceIntegral = {{"glut_med1_r", 3.5}};
  s.optimization.emplace().status = "Solve_Succeeded";
  s.optimization->pFinal = {{"x_oto", -0.1}};
  nlohmann::ordered_json j = studySummaryJson(s);
  if (pointer) j[nlohmann::ordered_json::json_pointer(pointer)] = value;
  return j.dump(2);
}

TEST(SweepBook, ACompleteSummaryIsReused) { EXPECT_EQ(pendingWith(complete()), 0u); }

TEST(SweepBook, ValidJsonWithWrongTypesIsDamagedAndRerun) {
  for (const std::string& damaged : {
           std::string(R"([1, 2, 3])"),
           complete("/normal", 3),
           complete("/normal/speed_m_s", "fast"),
           complete("/normal/muscle_force_integral_ns/glut_med1_r", "much"),
           complete("/optimization/status", 5),
           complete("/optimization/p_final/x_oto", "left"),
           complete("/optimization/iterations", "3"),
           complete("/pathological", nlohmann::ordered_json::array()),
           complete("/wall_s", "4 s"),
           complete().substr(0, 40),  // truncated
       })
    EXPECT_EQ(pendingWith(damaged), 1u) << damaged;
}

TEST(SweepBook, ASummaryWithoutAFieldIsRerun) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(complete());
  j["normal"].erase("speed_m_s");
  EXPECT_EQ(pendingWith(j.dump()), 1u);
}

TEST(SweepBook, AnInterruptedOptimizationIsRerun) {
  EXPECT_EQ(pendingWith(complete("/optimization/status", "Solve_Succeeded (interrupted: results so far)")), 1u);
}

TEST(SweepBook, AFolderLeftMidSwapIsRerun) { EXPECT_EQ(pendingWith(complete(), /*midSwap=*/true), 1u); }

}  // namespace
}  // namespace gaitapp
