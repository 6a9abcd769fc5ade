// The whole chain on subject01's trial through OpenSim setup files (issue 20 point 3): markers
// (.trc) -> InverseKinematicsTool -> InverseDynamicsTool -> AnalyzeTool with StaticOptimization,
// each step reading the previous step's output, as a user runs it: three `gaitapp run-tool`
// processes against OpenSim 4.6 running the same three setup files (tools/bench/opensim_chain.py)
// in the same benchmark run. Goal: the chain >= 100x faster than OpenSim's on the wall clock.
// The statistic is the least time of repeated runs on each side (gaitapp 7, OpenSim 3), wall
// and CPU taken separately, as in bench/process_bench.cpp (docs/testing.md, "Speed goals").
#include "bench/chain_bench.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <map>
#include <vector>

#include "bench/process_bench.h"
#include "core/io/table.h"

namespace gaitapp {

namespace fs = std::filesystem;

namespace {

const char* const kSteps[] = {"subject01_Setup_IK.xml", "subject01_walk1_id_setup.xml", "subject01_walk1_so_setup.xml"};
const char* const kKeys[] = {"chain_ik", "chain_id", "chain_so"};
const char* const kNames[] = {"IK (121 frames, 32 markers)", "ID (73 frames, GRF, 6 Hz)", "SO (73 frames, reserves)"};

// A folder with the setups and inputs of the chain (the IK output is made by the chain).
// The IK setup names subject01_simbody.osim, the others subject01_simbody_adjusted.osim: the
// scaled model is the file under both names (docs/run_tool.md).
bool prepare(const std::string& ref, const std::string& dir) {
  const std::string pipeline = ref + "/../opensim-models/data/gait2392_pipeline";
  const std::string walk = ref + "/subject01_walk1";
  const std::string model = ref + "/models/subject01_simbody_adjusted.osim";
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir, ec);
  const std::vector<std::string> files = {pipeline + "/subject01_Setup_IK.xml", pipeline + "/subject01_walk1.trc",
                                          walk + "/subject01_walk1_id_setup.xml", walk + "/subject01_walk1_so_setup.xml",
                                          walk + "/subject01_walk1_grf.mot", walk + "/subject01_walk1_grf.xml",
                                          walk + "/gait2392_SO_Residual_Actuators.xml", model};
  for (const auto& f : files) {
    fs::copy_file(f, dir + "/" + fs::path(f).filename().string(), ec);
    if (ec) return false;
  }
  fs::copy_file(model, dir + "/subject01_simbody.osim", ec);
  return !ec;
}

// OpenSim's times per tool and in all: key -> (wall, cpu), s. Empty if OpenSim is absent.
std::map<std::string, ProcessTime> openSimChain(const std::string& dir) {
  std::map<std::string, ProcessTime> out;
  const std::string cmd =
      "python3 " + std::string(GAITAPP_SOURCE_DIR) + "/tools/bench/opensim_chain.py '" + dir + "' 3 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char line[512], key[64];
  double wall, cpu;
  while (std::fgets(line, sizeof line, p))  // OpenSim prints model summaries too
    if (std::sscanf(line, "chain_%50s %lf %lf", key, &wall, &cpu) == 3) out[std::string("chain_") + key] = {wall, cpu};
  pclose(p);
  return out;
}

// Largest |a - b| over the columns both tables have, at the rows of equal time.
double maxDifference(const Table& a, const Table& b) {
  double worst = 0;
  for (int rb = 0; rb < b.nrow(); ++rb) {
    int ra = 0;
    while (ra < a.nrow() && std::abs(a.time[ra] - b.time[rb]) > 1e-9) ++ra;
    if (ra == a.nrow()) continue;
    for (int cb = 0; cb < b.ncol(); ++cb) {
      const int ca = a.findColumn(b.labels[cb]);
      if (ca >= 0) worst = std::max(worst, std::abs(a.data(ra, ca) - b.data(rb, cb)));
    }
  }
  return worst;
}

}  // namespace

void benchChain(const std::string& ref, int reps) {
  const std::string app = GAITAPP_APP_PATH;
  const std::string tmp = fs::temp_directory_path().string() + "/gaitapp_bench_chain_" + std::to_string(getpid());
  const std::string ours = tmp + "/gaitapp", theirs = tmp + "/opensim";
  if (!prepare(ref, ours) || !prepare(ref, theirs)) {
    std::printf("reference data absent: no IK -> ID -> SO chain benchmark\n");
    fs::remove_all(tmp);
    return;
  }
  double load[1] = {-1};
  getloadavg(load, 1);
  std::printf("whole chain on subject01 through setup files: markers -> IK -> ID -> SO (gaitapp run-tool x3; load %.1f)\n",
              load[0]);
  // gaitapp: the chain `reps` times after a warm-up; per step, the least wall and CPU times
  // (medians printed too).
  std::vector<std::vector<ProcessTime>> runs;
  for (int r = 0; r <= reps; ++r) {
    std::vector<ProcessTime> chain;
    for (const char* step : kSteps) {
      chain.push_back(runOnce({app, "run-tool", ours + "/" + step}));
      if (chain.back().wall < 0) {
        std::printf("gaitapp run-tool %s: FAILED\n", step);
        fs::remove_all(tmp);
        return;
      }
    }
    if (r > 0) runs.push_back(chain);  // run 0 warms the page cache
  }
  // Least and median of a list of times, as a ProcessTime (wall, cpu medians; best*).
  auto summarize = [](std::vector<double> w, std::vector<double> c) {
    std::sort(w.begin(), w.end());
    std::sort(c.begin(), c.end());
    return ProcessTime{w[w.size() / 2], c[c.size() / 2], w.front(), c.front()};
  };
  std::vector<ProcessTime> steps(3);
  for (int i = 0; i < 3; ++i) {
    std::vector<double> w, c;
    for (const auto& chain : runs) w.push_back(chain[i].wall), c.push_back(chain[i].cpu);
    steps[i] = summarize(w, c);
  }
  ProcessTime three;
  {
    std::vector<double> w, c;
    for (const auto& chain : runs) {
      w.push_back(chain[0].wall + chain[1].wall + chain[2].wall);
      c.push_back(chain[0].cpu + chain[1].cpu + chain[2].cpu);
    }
    three = summarize(w, c);
  }
  // The same chain in one process (`gaitapp run-tool IK.xml ID.xml SO.xml`), as OpenSim's
  // three tools run in one Python process.
  ProcessTime one;
  {
    std::vector<double> w, c;
    for (int r = 0; r <= reps; ++r) {
      const ProcessTime t =
          runOnce({app, "run-tool", ours + "/" + kSteps[0], ours + "/" + kSteps[1], ours + "/" + kSteps[2]});
      if (t.wall < 0) {
        std::printf("gaitapp run-tool with the three setups: FAILED\n");
        fs::remove_all(tmp);
        return;
      }
      if (r > 0) w.push_back(t.wall), c.push_back(t.cpu);
    }
    one = summarize(w, c);
  }
  std::printf("measuring OpenSim 4.6 on the same setup files (3 runs)...\n");
  const auto osim = openSimChain(theirs);
  for (int i = 0; i < 3; ++i) {
    std::printf("  %-30s gaitapp %8.1f ms (cpu %7.1f ms)", kNames[i], steps[i].bestWall * 1e3, steps[i].bestCpu * 1e3);
    auto it = osim.find(kKeys[i]);
    if (it != osim.end())
      std::printf("   OpenSim %9.1f ms (cpu %8.1f ms)   ratio %6.1fx (cpu %6.1fx)", it->second.wall * 1e3,
                  it->second.cpu * 1e3, it->second.wall / steps[i].bestWall, it->second.cpu / steps[i].bestCpu);
    std::printf("\n");
  }
  auto all = osim.find("chain_total");
  if (all == osim.end()) {
    std::printf("%-44s %10.1f ms (cpu %7.1f ms)   (OpenSim not available)\n", "chain IK -> ID -> SO, 3 processes",
                three.bestWall * 1e3, three.bestCpu * 1e3);
    std::printf("%-44s %10.1f ms (cpu %7.1f ms)\n", "chain IK -> ID -> SO, 1 process", one.bestWall * 1e3,
                one.bestCpu * 1e3);
  } else {
    const double ow = all->second.wall, oc = all->second.cpu;
    std::printf("%-44s %10.1f ms (cpu %7.1f ms)   OpenSim %9.1f ms (cpu %8.1f ms)   ratio %6.1fx (cpu %6.1fx)\n",
                "chain IK -> ID -> SO, 3 processes", three.bestWall * 1e3, three.bestCpu * 1e3, ow * 1e3, oc * 1e3,
                ow / three.bestWall, oc / three.bestCpu);
    // The goal is set on the one-process chain: OpenSim's three tools also run in one process
    // (its Python start and `import opensim` are not counted; gaitapp's start is).
    const double ratio = ow / one.bestWall;
    std::printf("%-44s %10.1f ms (cpu %7.1f ms)   OpenSim %9.1f ms (cpu %8.1f ms)   ratio %6.1fx (cpu %6.1fx)   "
                "goal >= 100x %s\n",
                "chain IK -> ID -> SO, 1 process", one.bestWall * 1e3, one.bestCpu * 1e3, ow * 1e3, oc * 1e3, ratio,
                oc / one.bestCpu, ratio >= 100 ? "met" : "MISSED");
    std::printf("%-44s %10.1f ms (cpu %7.1f ms)   median of gaitapp's runs: ratio %.1fx (cpu %.1fx)\n", "",
                one.wall * 1e3, one.cpu * 1e3, ow / one.wall, oc / one.cpu);
    // Both chains ran from the same files: how far apart their final muscle activations are.
    const std::string a = "/so_out/subject01_walk1_StaticOptimization_activation.sto";
    try {
      std::printf("  SO activations of the two chains differ by at most %.3g\n",
                  maxDifference(readStorage(ours + a), readStorage(theirs + a)));
    } catch (const std::exception& e) {
      std::printf("  activations not compared: %s\n", e.what());
    }
  }
  fs::remove_all(tmp);
}

}  // namespace gaitapp
