// `gaitapp sweep` with continuation along k, end to end on a 3-study chain (the effort study of
// examples/gmed_sweep cut to two optimizer iterations at 50 Hz; one is not enough: it moves
// away from the constraint ms_before_to, which the base p keeps by 0.27 mm, and raises J):
// each study starts from the previous k's optimum p (read back from both summary.json files), MPI ranks give the same
// rows, and a sweep killed after the first study resumes to the rows of a clean run.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sweep_test_support.h"
#include "test_support.h"

namespace gaitapp {
namespace {

namespace fs = std::filesystem;

std::string chainSweep(const std::string& tag) {
  const std::string dir = test::tempDir(tag);
  std::string study = test::slurp(test::sourceDir() + "/examples/gmed_sweep/study.xml");
  study = test::replaced(study, "<max_iterations>25</max_iterations>", "<max_iterations>2</max_iterations>");
  study = test::replaced(study, "<sample_rate>100</sample_rate>", "<sample_rate>50</sample_rate>");
  std::ofstream(dir + "/study.xml") << study;
  std::ofstream(dir + "/sweep.xml") << "<GaitSweep name=\"chain\">\n  <study>study.xml</study>\n  <axes>\n"
                                       "    <strength from=\"1\" to=\"0\" step=\"0.5\" continuation=\"true\"/>\n"
                                       "  </axes>\n</GaitSweep>\n";
  return dir;
}

// The study folders in chain order (k = 1, 0.5, 0), from sweep.tsv's id column.
std::vector<std::string> studyDirs(const std::string& out) {
  std::istringstream in(test::slurp(out + "/sweep.tsv"));
  std::vector<std::string> dirs;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) dirs.push_back(out + "/" + line.substr(0, line.find('\t')));
  return dirs;
}

nlohmann::json summary(const std::string& dir) { return nlohmann::json::parse(test::slurp(dir + "/summary.json")); }

// A clean run, once for the tests below: its output folder and its rows.
struct Reference {
  std::string out, rows;
};

const Reference& reference() {
  static const Reference ref = [] {
    const std::string dir = chainSweep("sweep_chain_ref");
    auto r = test::runGaitapp({"sweep", dir + "/sweep.xml", "--out", dir + "/out", "--threads", "2"});
    EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_EQ(test::occurrences(r.out, "ran: "), 3) << r.out;
    // One chain: one study at a time, with both threads.
    EXPECT_NE(r.out.find("1 at a time, 2 threads each"), std::string::npos) << r.out;
    return Reference{dir + "/out", test::sweepRowsWithoutTimes(dir + "/out/sweep.tsv")};
  }();
  return ref;
}

TEST(SweepContinuationCommand, EachStudyStartsFromThePreviousOptimum) {
  const Reference& ref = reference();
  EXPECT_EQ(test::occurrences(ref.rows, "\tok\t"), 3) << ref.rows;
  const auto dirs = studyDirs(ref.out);
  ASSERT_EQ(dirs.size(), 3u);
  for (const auto& d : dirs) EXPECT_NE(d.find("c-"), std::string::npos) << d;  // continuation ids
  const auto s1 = summary(dirs[0]), s2 = summary(dirs[1]), s3 = summary(dirs[2]);
  // The chain's first study moved away from the base p (else the check below proves nothing).
  EXPECT_NE(s1["optimization"]["p_final"], s1["optimization"]["p_initial"]);
  // Exact: the seeded values round-trip through the study file.
  EXPECT_EQ(s2["optimization"]["p_initial"], s1["optimization"]["p_final"]);
  EXPECT_EQ(s3["optimization"]["p_initial"], s2["optimization"]["p_final"]);
  // k = 1 is an optimized study (weaken, strength 1), not the healthy gait.
  EXPECT_TRUE(s1.contains("pathological"));
}

// A strength sweep ends with the robustness table and figure (docs/sweep.md, "Feasibility
// thresholds"): the group's smallest feasible k, from each row's summary.json status.
TEST(SweepContinuationCommand, ThresholdsFollowEachStudysFeasibility) {
  const Reference& ref = reference();
  const auto dirs = studyDirs(ref.out);
  ASSERT_EQ(dirs.size(), 3u);
  // The chain's k, in order, as thresholds.tsv prints them; the smallest feasible one.
  const char* const labels[3] = {"1", "0.5", "0"};
  int feasible = 0, infeasible = 0;
  std::string threshold = "none";
  for (int i = 0; i < 3; ++i) {
    const std::string status = summary(dirs[i])["status"];
    EXPECT_NE(ref.rows.find("\t" + status + "\t"), std::string::npos) << status;  // the feasibility column
    if (status == "feasible") ++feasible, threshold = labels[i];
    else ++infeasible;
  }
  const std::string t = test::slurp(ref.out + "/thresholds.tsv");
  EXPECT_EQ(t, "group\tthreshold_k\tfeasible\tinfeasible\tfailed\n-\t" + threshold + "\t" + std::to_string(feasible) +
                   "\t" + std::to_string(infeasible) + "\t0\n");
  EXPECT_TRUE(fs::exists(ref.out + "/thresholds.png"));
  EXPECT_TRUE(fs::exists(ref.out + "/thresholds.svg"));
}

TEST(SweepContinuationCommand, MpiRanksGiveTheSameRows) {
  GAITAPP_SKIP_UNLESS(test::mpirunAvailable(), "mpirun is not installed (Debian: openmpi-bin)");
  const std::string dir = chainSweep("sweep_chain_mpi");
  // Two worker ranks, one chain: one rank waits while the other runs the chain in order.
  const auto r = test::mpirunSweep(dir);
  const std::string& log = r.out;
  GAITAPP_SKIP_UNLESS(log.find("built without MPI") == std::string::npos, "gaitapp was built without MPI (GAITAPP_MPI)");
  ASSERT_EQ(r.exitCode, 0) << log;
  EXPECT_EQ(test::occurrences(log, "ran: "), 3) << log;
  EXPECT_EQ(test::sweepRowsWithoutTimes(dir + "/out/sweep.tsv"), reference().rows);
}

TEST(SweepContinuationCommand, KilledChainResumesToTheSameRows) {
  const std::string dir = chainSweep("sweep_chain_kill");
  const std::string bin = test::gaitappExe();
  // SIGKILL once the first study is done (the running second one dies too).
  const std::string cmd = "'" + bin + "' sweep '" + dir + "/sweep.xml' --out '" + dir + "/out' --threads 1 >'" + dir +
                          "/log1' 2>&1 & pid=$!; for i in $(seq 1 1200); do [ $(grep -c '^ran: ' '" + dir +
                          "/log1') -ge 1 ] && break; sleep 0.05; done; kill -KILL $pid; wait $pid 2>/dev/null; true";
  std::ofstream(dir + "/kill.sh") << cmd << "\n";
  ASSERT_EQ(std::system(("bash '" + dir + "/kill.sh'").c_str()), 0);
  const int first = test::occurrences(test::slurp(dir + "/log1"), "ran: ");
  ASSERT_GE(first, 1);
  ASSERT_LT(first, 3) << "the sweep finished before it was killed";
  // The rerun reuses what is complete (its p_final read back from summary.json) and ends
  // with the rows of a clean run.
  auto r = test::runGaitapp({"sweep", dir + "/sweep.xml", "--out", dir + "/out", "--threads", "2"});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find(std::to_string(first) + " complete, 0 failed kept"), std::string::npos) << r.out;
  EXPECT_EQ(test::occurrences(r.out, "ran: "), 3 - first) << r.out;
  EXPECT_EQ(test::sweepRowsWithoutTimes(dir + "/out/sweep.tsv"), reference().rows);
  // Nothing left: a third run reuses all three (the seeded study files match).
  auto again = test::runGaitapp({"sweep", dir + "/sweep.xml", "--out", dir + "/out"});
  EXPECT_EQ(again.exitCode, 0);
  EXPECT_EQ(test::occurrences(again.out, "ran: "), 0) << again.out;
}

}  // namespace
}  // namespace gaitapp
