// `gaitapp so --tendon compliant` against the default rigid tendons on Rajagopal2016's walk
// (238 frames, 6 Hz, the pelvis residuals of tests/data/rajagopal_walk): the time per frame of
// each, best of 5, and the ratio measured in the same run (docs/static_optimization.md).
#include "bench/compliant_so_bench.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/io/actuator_set.h"
#include "core/setup/tool_output.h"
#include "core/so/static_optimization.h"

namespace gaitapp {

namespace {
double seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

void benchCompliantSo(const std::string& ref, const Registry& registry) {
  const std::string models = ref + "/../opensim-models";
  const std::string modelFile = models + "/models/Rajagopal2016.osim", trial = models + "/data/rajagopal2016_walk";
  if (!std::filesystem::exists(modelFile) || !std::filesystem::exists(trial + "/grf_walk.xml")) return;
  // grf_walk.xml names ../../ExpData/grf_walk.mot: a copy naming the trial's file.
  std::ifstream in(trial + "/grf_walk.xml");
  std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t a = xml.find("<datafile>"), b = xml.find("</datafile>");
  if (a == std::string::npos || b == std::string::npos) return;
  xml.replace(a, b - a, "<datafile>" + trial + "/grf_walk.mot");
  const std::string loadsFile = std::filesystem::temp_directory_path().string() + "/gaitapp_bench_grf_walk.xml";
  std::ofstream(loadsFile) << xml;
  auto model = loadModel(modelFile, registry);
  KinematicsOptions k;
  k.coordinatesFile = trial + "/coordinates.mot";
  k.lowpassHz = 6;
  TrialInputs inputs;
  readTrialInputs(*model, k, loadsFile, inputs);
  std::filesystem::remove(loadsFile);
  std::vector<ActuatorSpec> specs = modelCoordinateActuators(*model);
  for (const ActuatorSpec& s : readActuatorSet(std::string(GAITAPP_SOURCE_DIR) + "/tests/data/rajagopal_walk/residual_actuators.xml"))
    specs.push_back(s);
  const std::vector<BoundActuator> acts = bindActuators(*model, specs);
  SoOptions rigid, compliant;
  compliant.tendon = SoTendon::Compliant;
  auto best = [&](const SoOptions& o) {
    double t = 1e300;
    for (int r = 0; r < 5; ++r) {
      const double t0 = seconds();
      runStaticOptimization(*model, inputs.motion, inputs.loadsOrNull(), acts, o);
      t = std::min(t, seconds() - t0);
    }
    return t / inputs.motion.nframe();
  };
  const double tRigid = best(rigid), tCompliant = best(compliant);
  std::printf("%-44s %10.3f us\n", "SO per frame, Rajagopal walk, rigid", tRigid * 1e6);
  std::printf("%-44s %10.3f us   ratio to rigid %5.2fx\n", "SO per frame, Rajagopal walk, compliant", tCompliant * 1e6,
              tCompliant / tRigid);
}

}  // namespace gaitapp
