// `gaitapp sweep` end to end on a small sweep (6 studies of a one-iteration GMED study):
// the same sweep.tsv rows with 1 and 2 threads and under mpirun; a sweep killed halfway
// completes only the missing studies when rerun; a failing study is a row, not a stop.
#include <cstdlib>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "sweep_test_support.h"
#include "test_support.h"

namespace gaitapp {
namespace {

namespace fs = std::filesystem;

// A tiny sweep in a fresh folder: the GMED study cut to one optimizer iteration at 50 Hz,
// k = 1, 0.5, 0 x two vertical amplitudes (6 studies: 2 healthy, 2 weakened, 2 deactivated).
std::string tinySweep(const std::string& tag, const std::string& extraAxis = "") {
  const std::string dir = test::tempDir(tag);
  std::string study = test::slurp(test::sourceDir() + "/examples/gmed_weakness/study.xml");
  study = test::replaced(study, "<max_iterations>25</max_iterations>", "<max_iterations>1</max_iterations>");
  study = test::replaced(study, "<sample_rate>100</sample_rate>", "<sample_rate>50</sample_rate>");
  std::ofstream(dir + "/study.xml") << study;
  std::ofstream(dir + "/sweep.xml") << "<GaitSweep name=\"tiny\">\n  <study>study.xml</study>\n  <axes>\n"
                                       "    <strength>1 0.5 0</strength>\n"
                                       "    <setting path=\"planner/vertical_amplitude\">"
                                    << (extraAxis.empty() ? "0.02 0.015" : extraAxis)
                                    << "</setting>\n  </axes>\n</GaitSweep>\n";
  return dir;
}

// The rows of a clean 1-thread run, computed once for the tests below.
const std::string& referenceRows() {
  static const std::string rows = [] {
    const std::string dir = tinySweep("sweep_ref");
    auto r = test::runGaitapp({"sweep", dir + "/sweep.xml", "--out", dir + "/out", "--threads", "1"});
    EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_EQ(test::occurrences(r.out, "ran: "), 6) << r.out;
    return test::sweepRowsWithoutTimes(dir + "/out/sweep.tsv");
  }();
  return rows;
}

TEST(SweepCommand, OneAndTwoThreadsGiveTheSameRows) {
  const std::string& ref = referenceRows();
  // Header + 6 rows, every study ok, the deactivated ones with less GMED force than normal.
  EXPECT_EQ(test::occurrences(ref, "\n"), 7) << ref;
  EXPECT_EQ(test::occurrences(ref, "\tok\t"), 6) << ref;
  {
    std::istringstream in(ref);
    std::string line;
    std::vector<std::vector<std::string>> rows;
    while (std::getline(in, line)) {
      std::vector<std::string> cells;
      std::istringstream ls(line);
      for (std::string c; std::getline(ls, c, '\t');) cells.push_back(c);
      rows.push_back(cells);
    }
    auto col = [&](const std::string& name) {
      const auto it = std::find(rows[0].begin(), rows[0].end(), name);
      EXPECT_NE(it, rows[0].end()) << name;
      return static_cast<size_t>(it - rows[0].begin());
    };
    const size_t k = col("k"), normal = col("normal_weak_force_integral_ns"),
                 gait = col("gait_weak_force_integral_ns");
    int deactivated = 0;
    for (size_t r = 1; r < rows.size(); ++r) {
      if (rows[r][k] != "0") continue;
      ++deactivated;
      // One optimizer iteration: since the periodic start (docs/whole_body_ik.md 4b) its first
      // step at vertical amplitude 0.015 lowers the GMED force by 1.7 % (820.8 -> 807.2 N s; at
      // 0.02: 822.2 -> 752.3), so "less than normal" is what is held, not 5 % less.
      EXPECT_LT(std::stod(rows[r][gait]), std::stod(rows[r][normal])) << ref;
    }
    EXPECT_EQ(deactivated, 2);
  }
  const std::string dir = tinySweep("sweep_t2");
  auto r = test::runGaitapp({"sweep", dir + "/sweep.xml", "--out", dir + "/out", "--threads", "2"});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("2 at a time, 1 thread each"), std::string::npos) << r.out;
  EXPECT_EQ(test::sweepRowsWithoutTimes(dir + "/out/sweep.tsv"), ref);
  // Every study has its own folder with its study file, log and summary.
  int folders = 0;
  for (const auto& e : fs::directory_iterator(dir + "/out"))
    if (e.is_directory()) {
      ++folders;
      EXPECT_TRUE(fs::exists(e.path() / "study.xml"));
      EXPECT_TRUE(fs::exists(e.path() / "summary.json"));
      EXPECT_TRUE(fs::exists(e.path() / "log.txt"));
    }
  EXPECT_EQ(folders, 6);
  // A strength axis gives the plot.
  EXPECT_TRUE(fs::exists(dir + "/out/strength.png"));
}

TEST(SweepCommand, MpiRanksGiveTheSameRows) {
  GAITAPP_SKIP_UNLESS(test::mpirunAvailable(), "mpirun is not installed (Debian: openmpi-bin)");
  const std::string dir = tinySweep("sweep_mpi");
  const auto r = test::mpirunSweep(dir);
  const std::string& log = r.out;
  GAITAPP_SKIP_UNLESS(log.find("built without MPI") == std::string::npos, "gaitapp was built without MPI (GAITAPP_MPI)");
  ASSERT_EQ(r.exitCode, 0) << log;
  EXPECT_NE(log.find("on 2 MPI worker ranks"), std::string::npos) << log;
  EXPECT_EQ(test::occurrences(log, "ran: "), 6) << log;
  EXPECT_EQ(test::sweepRowsWithoutTimes(dir + "/out/sweep.tsv"), referenceRows());
}

TEST(SweepCommand, KilledSweepCompletesOnlyTheMissingStudies) {
  const std::string dir = tinySweep("sweep_kill");
  const std::string bin = test::gaitappExe();
  // Start with 1 thread, SIGKILL once two studies are done (their study processes die too).
  const std::string cmd = "'" + bin + "' sweep '" + dir + "/sweep.xml' --out '" + dir + "/out' --threads 1 >'" + dir +
                          "/log1' 2>&1 & pid=$!; for i in $(seq 1 600); do [ $(grep -c '^ran: ' '" + dir +
                          "/log1') -ge 2 ] && break; sleep 0.05; done; kill -KILL $pid; wait $pid 2>/dev/null; true";
  std::ofstream(dir + "/kill.sh") << cmd << "\n";
  ASSERT_EQ(std::system(("bash '" + dir + "/kill.sh'").c_str()), 0);
  const std::string log1 = test::slurp(dir + "/log1");
  const int first = test::occurrences(log1, "ran: ");
  ASSERT_GE(first, 2) << log1;
  ASSERT_LT(first, 6) << "the sweep finished before it was killed: " << log1;
  // What the killed run left complete, judged from the folders.
  int complete = 0;
  for (const auto& e : fs::directory_iterator(dir + "/out"))
    if (e.is_directory() && fs::exists(e.path() / "summary.json")) ++complete;
  EXPECT_GE(complete, first);
  // The rerun runs only the others, and ends with the rows of a clean run.
  auto r = test::runGaitapp({"sweep", dir + "/sweep.xml", "--out", dir + "/out", "--threads", "2"});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find(std::to_string(complete) + " complete, 0 failed kept"), std::string::npos) << r.out;
  EXPECT_EQ(test::occurrences(r.out, "ran: "), 6 - complete) << r.out;
  EXPECT_EQ(test::sweepRowsWithoutTimes(dir + "/out/sweep.tsv"), referenceRows());
  // A third run has nothing left to do.
  auto again = test::runGaitapp({"sweep", dir + "/sweep.xml", "--out", dir + "/out"});
  EXPECT_EQ(again.exitCode, 0);
  EXPECT_EQ(test::occurrences(again.out, "ran: "), 0) << again.out;
}

TEST(SweepCommand, FailingStudyIsARowAndIsRetriedOnRequest) {
  // step_length -0.5 has no plan: that study fails (exit 2, its one-line error in its row).
  const std::string dir = test::tempDir("sweep_fail");
  std::ofstream(dir + "/sweep.xml") << "<GaitSweep name=\"fail\">\n  <study>" << test::sourceDir()
                                    << "/examples/normal_gait/study.xml</study>\n  <axes>\n"
                                       "    <setting path=\"planner/step_length\">0.55 -0.5</setting>\n"
                                       "  </axes>\n</GaitSweep>\n";
  auto r = test::runGaitapp({"sweep", dir + "/sweep.xml", "--out", dir + "/out", "--threads", "2"});
  EXPECT_EQ(r.exitCode, 3) << r.out << r.err;
  const std::string tsv = test::slurp(dir + "/out/sweep.tsv");
  EXPECT_EQ(test::occurrences(tsv, "\tok\t"), 1) << tsv;
  EXPECT_EQ(test::occurrences(tsv, "\tfailed\t"), 1) << tsv;
  EXPECT_NE(tsv.find("exit 2: gaitapp: error: "), std::string::npos) << tsv;
  EXPECT_NE(tsv.find("step_length"), std::string::npos) << tsv;
  // A rerun keeps the failure; --retry-failed runs it (and only it) again.
  auto kept = test::runGaitapp({"sweep", dir + "/sweep.xml", "--out", dir + "/out"});
  EXPECT_EQ(kept.exitCode, 3);
  EXPECT_EQ(test::occurrences(kept.out, "ran: "), 0) << kept.out;
  EXPECT_EQ(test::slurp(dir + "/out/sweep.tsv"), tsv);
  auto retry = test::runGaitapp({"sweep", dir + "/sweep.xml", "--out", dir + "/out", "--retry-failed"});
  EXPECT_EQ(retry.exitCode, 3);
  EXPECT_EQ(test::occurrences(retry.out, "ran: "), 1) << retry.out;
}

TEST(SweepCommand, BadSweepFileIsOneLocatedLine) {
  const std::string dir = test::tempDir("sweep_badfile");
  std::ofstream(dir + "/sweep.xml") << "<GaitSweep>\n  <study>" << test::sourceDir()
                                    << "/examples/gmed_weakness/study.xml</study>\n  <axes>\n    <strength>2</strength>\n"
                                       "  </axes>\n</GaitSweep>\n";
  auto r = test::runGaitapp({"sweep", dir + "/sweep.xml", "--out", dir + "/out"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("sweep.xml:4"), std::string::npos) << r.err;
  EXPECT_EQ(test::occurrences(r.err, "\n"), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/out/sweep.tsv"));
}

}  // namespace
}  // namespace gaitapp
