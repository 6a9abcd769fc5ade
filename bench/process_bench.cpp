// Whole-process timing (issue 16): each command is started as a user starts it (posix_spawn,
// output to /dev/null) and timed on the wall clock from spawn to exit over several runs. Goals: `gaitapp --help` <= 20 ms; `gaitapp inspect gait2392` <= 1/3 of OpenSim 4.6's
// in-process Model(gait2392) + initSystem(); `gaitapp so` on subject01 (model load, file
// reading, filtering, 73 frames, file writing) >= 300x faster than OpenSim 4.6's AnalyzeTool
// on the same trial. The OpenSim numbers are measured in the same run.
//
// The statistic of the goals is the least time of repeated runs on each side (gaitapp's 7-21
// runs, OpenSim's 3): on this shared machine a run is its own work plus the waits for a core and
// the disk that other processes cause, and those only ever add time. The minimum is the run the
// machine disturbed least, on both sides; the median of gaitapp's short runs swung 2x with the
// load (docs/testing.md, "Speed goals"). Medians are printed beside it.
#include "bench/process_bench.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <vector>

extern char** environ;

namespace gaitapp {

ProcessTime runOnce(const std::vector<std::string>& argv) {
  std::vector<char*> a;
  for (const auto& s : argv) a.push_back(const_cast<char*>(s.c_str()));
  a.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  const auto t0 = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, a[0], &fa, nullptr, a.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) return {};
  int status = 0;
  struct rusage ru {};
  wait4(pid, &status, 0, &ru);
  ProcessTime t;
  t.cpu = ru.ru_utime.tv_sec + ru.ru_stime.tv_sec + 1e-6 * (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t.wall = WIFEXITED(status) && WEXITSTATUS(status) == 0 ? wall : -1;
  return t;
}

namespace {

// Medians and minima of the wall and CPU times of n runs (after one warm-up run); wall < 0 if
// any failed.
ProcessTime timeRuns(const std::vector<std::string>& argv, int n) {
  if (runOnce(argv).wall < 0) return {};
  std::vector<double> wall, cpu;
  for (int i = 0; i < n; ++i) {
    const ProcessTime s = runOnce(argv);
    if (s.wall < 0) return {};
    wall.push_back(s.wall);
    cpu.push_back(s.cpu);
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  return {wall[wall.size() / 2], cpu[cpu.size() / 2], wall.front(), cpu.front()};
}

void line(const char* what, const ProcessTime& t, const char* goal, bool met) {
  std::printf("%-44s %10.2f ms (cpu %6.2f ms)   goal %-16s %s   (median %.2f ms, cpu %.2f ms)\n", what,
              t.bestWall * 1e3, t.bestCpu * 1e3, goal, met ? "met" : "MISSED", t.wall * 1e3, t.cpu * 1e3);
}

// gaitapp's least times against OpenSim's (wall, and CPU if osimCpu >= 0): the ratios, the goal
// (met on the wall ratio), and gaitapp's medians for the load's effect.
void ratioLines(const char* what, const ProcessTime& t, const char* theirs, double osimWall, double osimCpu, double goal,
                const char* fmt) {
  char r[32], rc[32];
  std::snprintf(r, sizeof r, fmt, osimWall / t.bestWall);
  std::snprintf(rc, sizeof rc, fmt, osimCpu / t.bestCpu);
  std::printf("%-44s %10.2f ms (cpu %7.2f ms)   %s %10.2f ms (cpu %10.2f ms)   ratio %sx (cpu %sx)   goal >= %gx %s\n",
              what, t.bestWall * 1e3, t.bestCpu * 1e3, theirs, osimWall * 1e3, osimCpu * 1e3, r, osimCpu >= 0 ? rc : "-",
              goal, osimWall / t.bestWall >= goal ? "met" : "MISSED");
  std::printf("%-44s %10.2f ms (cpu %7.2f ms)   median of gaitapp's runs: ratio %.1fx (cpu %.1fx)\n", "", t.wall * 1e3,
              t.cpu * 1e3, osimWall / t.wall, osimCpu / t.cpu);
}

}  // namespace

void benchProcesses(const std::string& ref, const std::map<std::string, double>& base) {
  const std::string app = GAITAPP_APP_PATH;
  double load[1] = {-1};
  getloadavg(load, 1);
  std::printf("whole gaitapp processes (least wall and CPU time of repeated runs, each side; %s; load %.1f)\n",
              app.c_str(), load[0]);
  const ProcessTime help = timeRuns({app, "--help"}, 21);
  if (help.wall < 0) {
    std::printf("gaitapp --help: FAILED to run\n");
    return;
  }
  line("gaitapp --help (startup)", help, "<= 20 ms", help.bestWall <= 20e-3);

  const std::string gait = ref + "/models/gait2392_thelen2003muscle.osim";
  if (!std::filesystem::exists(gait)) {
    std::printf("reference data absent: no inspect / so process benchmark\n");
    return;
  }
  const ProcessTime inspect = timeRuns({app, "inspect", gait}, 11);
  auto lb = base.find("load_build"), lbCpu = base.find("load_build_cpu");
  if (inspect.wall < 0) {
    std::printf("gaitapp inspect: FAILED to run\n");
  } else if (lb != base.end()) {
    ratioLines("gaitapp inspect gait2392 (whole process)", inspect, "OpenSim load+initSystem (in-process)", lb->second,
               lbCpu != base.end() ? lbCpu->second : -1, 3, "%.2f");
  } else {
    line("gaitapp inspect gait2392 (whole process)", inspect, "(no OpenSim)", true);
  }

  // The reference StaticOptimization setup: 0.6-1.8 s, 6 Hz low-pass, GRF, residual actuators.
  const std::string walk = ref + "/subject01_walk1";
  const std::string out = (std::filesystem::temp_directory_path() / ("gaitapp_bench_so_" + std::to_string(getpid()))).string();
  const ProcessTime so = timeRuns({app, "so", "--model", ref + "/models/subject01_simbody_adjusted.osim", "--coordinates",
                                   walk + "/subject01_walk1_ik.mot", "--lowpass", "6", "--external-loads",
                                   walk + "/subject01_walk1_grf.xml", "--actuators", walk + "/gait2392_SO_Residual_Actuators.xml",
                                   "--start", "0.6", "--end", "1.8", "--out", out},
                                  11);
  std::filesystem::remove_all(out);
  auto at = base.find("so_analyze_tool"), atCpu = base.find("so_analyze_tool_cpu");
  if (so.wall < 0) {
    std::printf("gaitapp so subject01: FAILED to run\n");
  } else if (at != base.end()) {
    // CPU against CPU as well: the wall ratio moves with the machine's load (AnalyzeTool's
    // seconds share the cores longer than gaitapp's tens of ms), the CPU ratio much less.
    ratioLines("gaitapp so subject01 (whole process)", so, "OpenSim AnalyzeTool run()", at->second,
               atCpu != base.end() ? atCpu->second : -1, 300, "%.1f");
    auto all = base.find("so_analyze_tool_with_load");
    if (all != base.end())
      std::printf("%-44s %10s      OpenSim AnalyzeTool incl. its model load %8.1f ms   ratio %6.1fx\n", "", "",
                  all->second * 1e3, all->second / so.bestWall);
  } else {
    line("gaitapp so subject01 (whole process)", so, "(no OpenSim)", true);
  }
}

}  // namespace gaitapp
