// Resuming a sweep (core/sweep/sweep_book.h): a study folder counts as done only with a
// summary.json that parses and has the types the sweep reads; a damaged one, valid JSON of
// other types included, and a folder left mid-swap (INCOMPLETE.txt) are rerun.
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

const char* const kComplete =
    R"({"normal": {"speed_m_s": 1.2, "muscle_force_integral_ns": {"glut_med1_r": 3.5}},
        "optimization": {"status": "Solve_Succeeded", "p_final": {"x_oto": -0.1}, "objective_final": 2, "iterations": 3},
        "wall_s": 4.5})";

TEST(SweepBook, ACompleteSummaryIsReused) { EXPECT_EQ(pendingWith(kComplete), 0u); }

TEST(SweepBook, ValidJsonWithWrongTypesIsDamagedAndRerun) {
  for (const char* damaged : {
           R"([1, 2, 3])",
           R"({"normal": 3})",
           R"({"normal": {"speed_m_s": "fast"}})",
           R"({"normal": {"muscle_force_integral_ns": {"glut_med1_r": "much"}}})",
           R"({"normal": {}, "optimization": {"status": 5}})",
           R"({"normal": {}, "optimization": {"status": "ok", "p_final": {"x_oto": "left"}}})",
           R"({"normal": {}, "optimization": {"status": "ok", "iterations": "3"}})",
           R"({"normal": {}, "pathological": []})",
           R"({"normal": {}, "wall_s": "4 s"})",
           R"({"normal": {"speed_m_s": 1.2)",  // truncated, as before
       })
    EXPECT_EQ(pendingWith(damaged), 1u) << damaged;
}

TEST(SweepBook, AFolderLeftMidSwapIsRerun) { EXPECT_EQ(pendingWith(kComplete, /*midSwap=*/true), 1u); }

}  // namespace
}  // namespace gaitapp
