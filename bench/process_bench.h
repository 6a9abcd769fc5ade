#pragma once
// Whole-process benchmarks of the gaitapp command (bench/process_bench.cpp): startup
// (`gaitapp --help`), `gaitapp inspect` on gait2392 against OpenSim's load + initSystem, and
// `gaitapp so` on subject01 end to end against OpenSim's AnalyzeTool, ratios in the same run.
#include <map>
#include <string>

namespace gaitapp {

/// `base`: the OpenSim baseline of this run (tools/bench/opensim_baseline.py; empty: absolute
/// times only). `ref`: the reference folder (gait2392, subject01; absent: --help only).
void benchProcesses(const std::string& ref, const std::map<std::string, double>& base);

}  // namespace gaitapp
