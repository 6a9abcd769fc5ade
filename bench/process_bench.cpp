// Whole-process timing (issue 16): each command is started as a user starts it (posix_spawn,
// output to /dev/null) and timed on the wall clock from spawn to exit, the median of several
// runs. Goals: `gaitapp --help` <= 20 ms; `gaitapp inspect gait2392` <= 1/3 of OpenSim 4.6's
// in-process Model(gait2392) + initSystem(); `gaitapp so` on subject01 (model load, file
// reading, filtering, 73 frames, file writing) >= 300x faster than OpenSim 4.6's AnalyzeTool
// on the same trial. The OpenSim numbers are measured in the same run.
#include "bench/process_bench.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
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

// Medians of the wall and CPU times of n runs (after one warm-up run); wall < 0 if any failed.
ProcessTime median(const std::vector<std::string>& argv, int n) {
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
  return {wall[wall.size() / 2], cpu[cpu.size() / 2], wall.front()};
}

void line(const char* what, const ProcessTime& t, const char* goal, bool met) {
  std::printf("%-44s %10.2f ms (cpu %6.2f ms)   goal %-16s %s\n", what, t.wall * 1e3, t.cpu * 1e3, goal,
              met ? "met" : "MISSED");
}

}  // namespace

void benchProcesses(const std::string& ref, const std::map<std::string, double>& base) {
  const std::string app = GAITAPP_APP_PATH;
  std::printf("whole gaitapp processes (median wall time; %s)\n", app.c_str());
  const ProcessTime help = median({app, "--help"}, 21);
  if (help.wall < 0) {
    std::printf("gaitapp --help: FAILED to run\n");
    return;
  }
  line("gaitapp --help (startup)", help, "<= 20 ms", help.wall <= 20e-3);

  const std::string gait = ref + "/models/gait2392_thelen2003muscle.osim";
  if (!std::filesystem::exists(gait)) {
    std::printf("reference data absent: no inspect / so process benchmark\n");
    return;
  }
  const ProcessTime inspect = median({app, "inspect", gait}, 11);
  auto lb = base.find("load_build");
  if (inspect.wall < 0) {
    std::printf("gaitapp inspect: FAILED to run\n");
  } else if (lb != base.end()) {
    const double ratio = lb->second / inspect.wall;
    std::printf("%-44s %10.2f ms (cpu %6.2f ms)   OpenSim load+initSystem %8.2f ms (in-process)   ratio %5.2fx   "
                "goal >= 3x %s   (best run %.2f ms: %.2fx)\n",
                "gaitapp inspect gait2392 (whole process)", inspect.wall * 1e3, inspect.cpu * 1e3, lb->second * 1e3,
                ratio, ratio >= 3 ? "met" : "MISSED", inspect.bestWall * 1e3, lb->second / inspect.bestWall);
    auto lbCpu = base.find("load_build_cpu");
    if (lbCpu != base.end())
      std::printf("%-44s %10s      OpenSim load+initSystem CPU %8.2f ms   CPU ratio %5.2fx (gaitapp cpu %.2f ms)\n", "", "",
                  lbCpu->second * 1e3, lbCpu->second / inspect.cpu, inspect.cpu * 1e3);
  } else {
    line("gaitapp inspect gait2392 (whole process)", inspect, "(no OpenSim)", true);
  }

  // The reference StaticOptimization setup: 0.6-1.8 s, 6 Hz low-pass, GRF, residual actuators.
  const std::string walk = ref + "/subject01_walk1";
  const std::string out = (std::filesystem::temp_directory_path() / ("gaitapp_bench_so_" + std::to_string(getpid()))).string();
  const ProcessTime so = median({app, "so", "--model", ref + "/models/subject01_simbody_adjusted.osim", "--coordinates",
                            walk + "/subject01_walk1_ik.mot", "--lowpass", "6", "--external-loads",
                            walk + "/subject01_walk1_grf.xml", "--actuators", walk + "/gait2392_SO_Residual_Actuators.xml",
                            "--start", "0.6", "--end", "1.8", "--out", out},
                           7);
  std::filesystem::remove_all(out);
  auto at = base.find("so_analyze_tool");
  if (so.wall < 0) {
    std::printf("gaitapp so subject01: FAILED to run\n");
  } else if (at != base.end()) {
    const double ratio = at->second / so.wall;
    std::printf("%-44s %10.2f ms (cpu %6.2f ms)   OpenSim AnalyzeTool %10.1f ms   ratio %6.1fx   goal >= 300x %s"
                "   (best run %.2f ms: %.1fx)\n",
                "gaitapp so subject01 (whole process)", so.wall * 1e3, so.cpu * 1e3, at->second * 1e3, ratio,
                ratio >= 300 ? "met" : "MISSED", so.bestWall * 1e3, at->second / so.bestWall);
    // CPU against CPU: the wall ratio rises with the machine's load (AnalyzeTool's 8-20 s share
    // the cores for longer than gaitapp's few tens of ms), the CPU ratio much less.
    auto cpu = base.find("so_analyze_tool_cpu");
    if (cpu != base.end())
      std::printf("%-44s %10s      OpenSim AnalyzeTool CPU %10.1f ms   CPU ratio %6.1fx (gaitapp cpu %.2f ms)\n", "", "",
                  cpu->second * 1e3, cpu->second / so.cpu, so.cpu * 1e3);
    auto all = base.find("so_analyze_tool_with_load");
    if (all != base.end())
      std::printf("%-44s %10s      OpenSim AnalyzeTool incl. its model load %8.1f ms   ratio %6.1fx\n", "", "",
                  all->second * 1e3, all->second / so.wall);
  } else {
    line("gaitapp so subject01 (whole process)", so, "(no OpenSim)", true);
  }
}

}  // namespace gaitapp
