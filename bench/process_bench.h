#pragma once
// Whole-process benchmarks of the gaitapp command (bench/process_bench.cpp): startup
// (`gaitapp --help`), `gaitapp inspect` on gait2392 against OpenSim's load + initSystem, and
// `gaitapp so` on subject01 end to end against OpenSim's AnalyzeTool, ratios in the same run.
#include <map>
#include <string>
#include <vector>

namespace gaitapp {

struct ProcessTime {
  double wall = -1, cpu = -1;  // s; wall < 0: the run failed (of several runs: their medians)
  double bestWall = -1, bestCpu = -1;  // s: of several runs, the least of each (the goals' statistic)
};

/// Wall (spawn to exit) and CPU (user + system) time of one run of argv, stdout and stderr to
/// /dev/null; wall < 0 if it could not start or did not exit 0.
ProcessTime runOnce(const std::vector<std::string>& argv);

/// `base`: the OpenSim baseline of this run (tools/bench/opensim_baseline.py; empty: absolute
/// times only). `ref`: the reference folder (gait2392, subject01; absent: --help only).
void benchProcesses(const std::string& ref, const std::map<std::string, double>& base);

}  // namespace gaitapp
