// Signals and concurrent runs against the output-folder contract (docs/errors.md, "Signals"
// and "Output folders"): gaitapp is spawned, signalled at a known point (its staging folder
// or temporary video exists), and the exit status and what the folder holds afterwards are
// checked. Studies are the normal-gait example (about 1 s) and a 4-iteration GMED
// optimization on top of it (a few seconds).
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "test_support.h"

namespace gaitapp {
namespace {

namespace fs = std::filesystem;

struct Spawned {
  pid_t pid = -1;
  std::string err;  // stderr file
};

// Starts gaitapp with args, stdout and stderr to files in logDir.
Spawned spawnGaitapp(const std::vector<std::string>& args, const std::string& logDir) {
  Spawned s;
  s.err = logDir + "/run.err";
  s.pid = fork();
  if (s.pid == 0) {
    freopen((logDir + "/run.out").c_str(), "w", stdout);
    freopen(s.err.c_str(), "w", stderr);
    std::vector<std::string> all = {test::gaitappExe()};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return s;
}

// The exit status as a shell reports it (128 + signal when killed).
int waitFor(pid_t pid) {
  int st = 0;
  while (waitpid(pid, &st, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

// Waits until pred() holds (at most 60 s); false on timeout.
template <class F>
bool waitUntil(F pred) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

std::set<std::string> entries(const std::string& dir) {
  std::set<std::string> out;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    out.insert(it->path().filename().string());
  return out;
}

bool exists(const std::string& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

class InterruptedRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test::tempDir("interrupt");
    std::string normal = test::slurp(test::sourceDir() + "/examples/normal_gait/study.xml");
    normal = test::replaced(normal, "<output>../../out/normal_gait</output>", "<output>out</output>");
    normalStudy = dir + "/normal.xml";
    std::ofstream(normalStudy) << normal;
    const std::string optimize = test::replaced(normal, "</GaitStudy>", R"(  <weakness><muscles>glut_med*_r glut_med*_l</muscles></weakness>
  <objectives><objective type="muscle_force_integral" weight="1"/><objective type="reserve_penalty" weight="0.1"/></objectives>
  <optimizer><max_iterations>4</max_iterations><finite_difference_step>0.02</finite_difference_step><threads>1</threads></optimizer>
</GaitStudy>)");
    optimizeStudy = dir + "/optimize.xml";
    std::ofstream(optimizeStudy) << optimize;
    out = dir + "/out";
  }
  // A first, complete result in out (the normal gait).
  void earlierResult() {
    const test::RunResult r = test::runGaitapp({normalStudy, "--no-report"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    earlierSummary = test::slurp(out + "/summary.json");
    ASSERT_FALSE(earlierSummary.empty());
  }
  std::string staging(pid_t pid) const { return out + "/.gaitapp-run." + std::to_string(pid); }

  std::string dir, normalStudy, optimizeStudy, out, earlierSummary;
};

TEST_F(InterruptedRun, SigkillLeavesTheEarlierResultAndTheNextRunCleansUp) {
  earlierResult();
  const Spawned s = spawnGaitapp({optimizeStudy, "--no-report"}, dir);
  ASSERT_TRUE(waitUntil([&] { return exists(staging(s.pid) + "/normal"); }));
  kill(s.pid, SIGKILL);
  EXPECT_EQ(waitFor(s.pid), 128 + SIGKILL);
  // The folder is the earlier run's, whole: its summary, no pathological/ of the killed run.
  EXPECT_EQ(test::slurp(out + "/summary.json"), earlierSummary);
  EXPECT_FALSE(exists(out + "/pathological"));
  EXPECT_TRUE(exists(staging(s.pid)));  // what SIGKILL leaves...
  const test::RunResult r = test::runGaitapp({normalStudy, "--no-report"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(entries(out), (std::set<std::string>{"normal", "summary.json"}));  // ...the next run removes
}

TEST_F(InterruptedRun, SigtermDuringTheOptimizationWritesTheBestSoFarMarkedAndExits143) {
  earlierResult();
  const Spawned s = spawnGaitapp({optimizeStudy, "--no-report"}, dir);
  // In the optimization: its first progress line is out.
  ASSERT_TRUE(waitUntil([&] { return test::slurp(dir + "/run.out").find("iter   1") != std::string::npos; }));
  kill(s.pid, SIGTERM);
  EXPECT_EQ(waitFor(s.pid), 143) << test::slurp(s.err);
  EXPECT_EQ(entries(out), (std::set<std::string>{"normal", "pathological", "optimization.sto", "summary.json"}));
  const auto j = nlohmann::json::parse(test::slurp(out + "/summary.json"));
  EXPECT_NE(j["optimization"]["status"].get<std::string>().find("interrupted"), std::string::npos);
}

TEST_F(InterruptedRun, CtrlCDuringTheReportKeepsTheEarlierResultMarkedAndExits130) {
  earlierResult();
  const Spawned s = spawnGaitapp({normalStudy}, dir);
  // The report is being written once its staging folder appears inside the run's.
  ASSERT_TRUE(waitUntil([&] {
    for (const auto& e : entries(staging(s.pid)))
      if (e.rfind(".report.tmp", 0) == 0) return true;
    return false;
  }));
  kill(s.pid, SIGINT);
  EXPECT_EQ(waitFor(s.pid), 130) << test::slurp(s.err);
  EXPECT_EQ(test::slurp(out + "/summary.json"), earlierSummary);
  EXPECT_EQ(entries(out), (std::set<std::string>{"normal", "summary.json", "last_run_failed.txt"}));
  EXPECT_NE(test::slurp(s.err).find("interrupted: SIGINT (Ctrl-C) during the report video"), std::string::npos)
      << test::slurp(s.err);
}

TEST_F(InterruptedRun, CtrlCInRenderExits130AndLeavesNoTemporary) {
  earlierResult();
  const std::string video = dir + "/v.mp4";
  const Spawned s = spawnGaitapp({"render", "--model", test::sourceDir() + "/models/osim/komura2004_29dof86.osim",
                                  "--motion", out + "/normal/motion.mot", "--out", video, "--fps", "120"},
                                 dir);
  const std::string tmp = dir + "/.v.mp4.tmp" + std::to_string(s.pid);
  ASSERT_TRUE(waitUntil([&] { return exists(tmp); }));
  kill(s.pid, SIGINT);
  EXPECT_EQ(waitFor(s.pid), 130) << test::slurp(s.err);
  EXPECT_FALSE(exists(tmp));
  EXPECT_FALSE(exists(video));
}

TEST_F(InterruptedRun, ASecondRunIntoABusyFolderExits2NamingThePid) {
  const Spawned s = spawnGaitapp({optimizeStudy, "--no-report"}, dir);
  ASSERT_TRUE(waitUntil([&] { return exists(out + "/.gaitapp.lock") && exists(staging(s.pid)); })) << test::slurp(s.err);
  const test::RunResult second = test::runGaitapp({normalStudy, "--no-report"});
  EXPECT_EQ(second.exitCode, 2) << second.err;
  EXPECT_NE(second.err.find("output folder in use by PID " + std::to_string(s.pid)), std::string::npos) << second.err;
  EXPECT_EQ(waitFor(s.pid), 0) << test::slurp(s.err);
  // The folder is exactly the first run's result: its pathological gait, its summary.
  EXPECT_EQ(entries(out), (std::set<std::string>{"normal", "pathological", "optimization.sto", "summary.json"}));
  const auto j = nlohmann::json::parse(test::slurp(out + "/summary.json"));
  EXPECT_TRUE(j.contains("optimization"));
}

}  // namespace
}  // namespace gaitapp
