// gaitapp benchmarks. Each measurement prints its time, its goal, and — where OpenSim 4.6 is
// installed (a development tool) — OpenSim's time for the same work measured in the same
// run and the speed-up ratio. Usage: gaitapp_bench [REFERENCE_DIR] | gaitapp_bench --video
// [render|encode] (the report video benchmark alone, bench/video_bench.cpp; with a stage: that stage only)
// | gaitapp_bench --pipeline [REPS [DUMP]] (the pipeline evaluation alone with its stages, and its
// numbers written to DUMP; bench/pipeline_bench.cpp) | gaitapp_bench --processes [REFERENCE_DIR]
// (whole gaitapp processes against OpenSim: startup, inspect, so end to end; bench/process_bench.cpp)
// | gaitapp_bench --chain [REFERENCE_DIR] (markers -> IK -> ID -> SO through setup files against
// OpenSim's tools on the same files; bench/chain_bench.cpp) | gaitapp_bench --compliant-so [REFERENCE_DIR]
// (SO per frame on Rajagopal's walk, rigid against compliant tendons; bench/compliant_so_bench.cpp).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <string>

#include "core/dynamics/kinematics_input.h"
#include "core/io/table.h"
#include "core/model/model.h"
#include "core/model/model_data.h"
#include "core/model/osim_reader.h"
#include "core/muscle/muscle_paths.h"
#include "core/so/static_optimization.h"
#include "bench/chain_bench.h"
#include "bench/compliant_so_bench.h"
#include "bench/pipeline_bench.h"
#include "bench/process_bench.h"
#include "bench/study_bench.h"
#include "plugins/builtin/register_builtins.h"
#include "bench/video_bench.h"

using namespace gaitapp;

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Best time of `reps` runs of `iters` calls, per call, s.
double best(int reps, int iters, const std::function<void()>& fn) {
  double b = 1e300;
  for (int r = 0; r < reps; ++r) {
    double t0 = now();
    for (int i = 0; i < iters; ++i) fn();
    b = std::min(b, (now() - t0) / iters);
  }
  return b;
}

std::map<std::string, double> openSimBaseline(const std::string& ref) {
  std::map<std::string, double> out;
  std::string cmd = "python3 " + std::string(GAITAPP_SOURCE_DIR) + "/tools/bench/opensim_baseline.py '" + ref + "' 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char name[64];
  double v;
  while (std::fscanf(p, "%63s %lf", name, &v) == 2) out[name] = v;
  pclose(p);
  return out;
}

void report(const char* what, double seconds, double goal, const std::map<std::string, double>& base,
            const char* key) {
  std::printf("%-44s %10.3f us   goal %8.1f us  %s", what, seconds * 1e6, goal * 1e6, seconds <= goal ? "met " : "MISSED");
  auto it = base.find(key);
  if (it != base.end()) std::printf("   OpenSim %10.1f us   ratio %7.1fx", it->second * 1e6, it->second / seconds);
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "--processes") {
    // The whole-process benchmarks alone (bench/process_bench.cpp), with the OpenSim baseline.
    const std::string ref = argc > 2 ? argv[2] : std::string(GAITAPP_SOURCE_DIR) + "/../shared/reference/opensim46";
    benchProcesses(ref, std::filesystem::exists(ref + "/models") ? openSimBaseline(ref) : std::map<std::string, double>{});
    return 0;
  }
  if (argc > 1 && std::string(argv[1]) == "--chain") {
    benchChain(argc > 2 ? argv[2] : std::string(GAITAPP_SOURCE_DIR) + "/../shared/reference/opensim46");
    return 0;
  }
  if (argc > 1 && std::string(argv[1]) == "--compliant-so") {
    Registry registry;
    registerBuiltins(registry);
    benchCompliantSo(argc > 2 ? argv[2] : std::string(GAITAPP_SOURCE_DIR) + "/../shared/reference/opensim46", registry);
    return 0;
  }
  if (argc > 1 && std::string(argv[1]) == "--video") {
    bench::benchVideo(argc > 2 ? argv[2] : "");
    return 0;
  }
  if (argc > 1 && std::string(argv[1]) == "--pipeline") {
    Registry registry;
    registerBuiltins(registry);
    benchPipeline(registry, argc > 2 ? std::atoi(argv[2]) : 5, true, argc > 3 ? argv[3] : "");
    return 0;
  }
  std::string ref = argc > 1 ? argv[1] : std::string(GAITAPP_SOURCE_DIR) + "/../shared/reference/opensim46";
  Registry registry;
  registerBuiltins(registry);
  std::string gait = ref + "/models/gait2392_thelen2003muscle.osim";
  bool haveRef = std::fopen(gait.c_str(), "r") != nullptr;
  std::string modelPath = haveRef ? gait : std::string(GAITAPP_SOURCE_DIR) + "/models/osim/komura2004_29dof86.osim";
  std::printf("gaitapp benchmark on %s%s\n", modelPath.c_str(), haveRef ? "" : " (reference data absent)");
  std::map<std::string, double> base;
  if (haveRef) {
    std::printf("measuring OpenSim 4.6 baseline (if installed)...\n");
    base = openSimBaseline(ref);
    if (base.empty()) std::printf("OpenSim not available: absolute times only\n");
  }

  // 1. Load + build.
  double tLoad = best(3, 5, [&] { loadModel(modelPath, registry); });
  report("load + build model", tLoad, 20e-3, base, "load_build");

  // 2. Lengths + all moment arms at one pose.
  auto model = loadModel(modelPath, registry);
  ModelData data(*model);
  PathData paths(*model);
  Eigen::VectorXd q = model->defaultCoordinates(), u = Eigen::VectorXd::Zero(model->ncoord());
  for (int c = 0; c < model->ncoord(); ++c)
    if (model->coordinates()[c].motionType == MotionType::Rotational) q[c] = 0.1 * ((c % 5) - 2);
  setCoordinatesAndSpeeds(*model, data, q, u);
  double tPaths = best(5, 200, [&] {
    data.state.invalidateAllCacheAtOrAbove(SimTK::Stage::Position);
    setCoordinatesAndSpeeds(*model, data, q, u);
    computeMusclePaths(*model, data, paths);
  });
  char label[128];
  std::snprintf(label, sizeof label, "lengths + moment arms, %d muscles, one pose", model->nmuscle());
  report(label, tPaths, 100e-6, base, "paths_one_pose");

  // 2b. Rajagopal2016 (80 muscles over 40 wrap cylinders): load + build, paths at one pose.
  const std::string raj = ref + "/../opensim-models/models/Rajagopal2016.osim";
  if (std::fopen(raj.c_str(), "r") != nullptr) {
    double tLoadRaj = best(3, 3, [&] { loadModel(raj, registry); });
    report("load + build Rajagopal2016", tLoadRaj, 20e-3, base, "rajagopal_load_build");
    auto rm = loadModel(raj, registry);
    ModelData rd(*rm);
    PathData rp(*rm);
    Eigen::VectorXd rq = rm->defaultCoordinates(), ru = Eigen::VectorXd::Zero(rm->ncoord());
    for (int c = 0; c < rm->ncoord(); ++c) {
      const CoordinateInfo& ci = rm->coordinates()[c];
      if (ci.motionType == MotionType::Rotational && !ci.locked && ci.independent < 0) rq[c] = 0.1 * ((c % 5) - 2);
    }
    for (int c = 0; c < rm->ncoord(); ++c)
      if (rm->coordinates()[c].independent >= 0)
        rq[c] = rm->coordinates()[c].coupling->value(rq[rm->coordinates()[c].independent]);
    double tRaj = best(5, 100, [&] {
      rd.state.invalidateAllCacheAtOrAbove(SimTK::Stage::Position);
      setCoordinatesAndSpeeds(*rm, rd, rq, ru);
      computeMusclePaths(*rm, rd, rp);
    });
    // Issue 19's goal is the ratio (>= 1000x OpenSim); 500 us is about that on this machine.
    report("lengths + moment arms, Rajagopal2016 80 muscles", tRaj, 500e-6, base, "rajagopal_paths_one_pose");
  }

  // 3. Static optimization over subject01 0.6-1.8 s (73 frames), per frame.
  if (haveRef) {
    std::string walk = ref + "/subject01_walk1";
    auto subject = loadModel(ref + "/models/subject01_simbody_adjusted.osim", registry);
    KinematicsOptions k;
    k.coordinatesFile = walk + "/subject01_walk1_ik.mot";
    k.lowpassHz = 6;
    k.startTime = 0.595;
    k.endTime = 1.8;
    Motion m = readKinematics(*subject, k);
    ExternalLoadsSpec ls = readExternalLoads(walk + "/subject01_walk1_grf.xml");
    BoundExternalLoads loads = bindExternalLoads(*subject, ls);
    auto acts = bindActuators(*subject, readActuatorSet(walk + "/gait2392_SO_Residual_Actuators.xml"));
    int frames = m.nframe();
    double tSo = best(5, 1, [&] { runStaticOptimization(*subject, m, &loads, acts, SoOptions{}); }) / frames;
    std::snprintf(label, sizeof label, "static optimization per frame (%d frames)", frames);
    report(label, tSo, 0.5e-3, base, "so_per_frame");
  }
  // 3b. The same on Rajagopal's walk, rigid against compliant tendons (bench/compliant_so_bench.cpp).
  benchCompliantSo(ref, registry);
  // 4. Whole gaitapp processes: startup, inspect, so end to end (bench/process_bench.cpp).
  benchProcesses(ref, base);
  // 4b. markers -> IK -> ID -> SO through setup files, against OpenSim's tools (bench/chain_bench.cpp).
  benchChain(ref);
  // 5. One pipeline evaluation p -> 86 muscle forces over one cycle at 100 Hz (default study).
  benchPipeline(registry, 3, false);
  // 6. The whole GMED study as a user runs it (bench/study_bench.cpp).
  benchGmedStudy();
  // 7. The report video at 1280x720: render, encode, both.
  bench::benchVideo();
  return 0;
}
