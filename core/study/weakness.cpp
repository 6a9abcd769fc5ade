#include "core/study/weakness.h"

#include <cmath>
#include <sstream>

#include "core/model/model_data.h"
#include "core/muscle/muscle_paths.h"
#include "core/objective/name_patterns.h"

namespace gaitapp {

const char* weaknessModeName(WeaknessMode mode) { return mode == WeaknessMode::kWeaken ? "weaken" : "deactivate"; }

std::string Weakness::describe() const {
  if (!present || muscles.empty()) return "no weakness";
  std::ostringstream os;
  os << weaknessModeName(mode);
  for (const auto& n : names) os << " " << n;
  if (mode == WeaknessMode::kWeaken)
    os << " to " << 100 * strength << " % (F0 x " << strength << ", shortfall to reserves)";
  else
    os << " (full strength in SO; their force integral is minimized)";
  return os.str();
}

std::vector<double> Weakness::soForceScale() const {
  return mode == WeaknessMode::kWeaken ? forceScale : std::vector<double>{};
}

Weakness noWeakness(int nmuscle) {
  Weakness w;
  w.forceScale.assign(nmuscle, 1.0);
  return w;
}

Weakness resolveWeakness(const WeaknessSpec& spec, const std::vector<std::string>& muscleNames) {
  Weakness w = noWeakness(static_cast<int>(muscleNames.size()));
  // The range of k is checked once, by parseStudy (core/study/study_spec.cpp), at <strength>;
  // a spec built in code must keep it.
  if (!(spec.strength > 0 && spec.strength <= 1))
    throw InternalError("resolveWeakness", "strength k", "outside (0, 1]: " + std::to_string(spec.strength));
  w.present = true;
  w.mode = spec.mode;
  w.strength = spec.strength;
  w.muscles = matchNames(muscleNames, spec.patterns, spec.loc, "muscle");
  for (int m : w.muscles) {
    w.names.push_back(muscleNames[m]);
    if (spec.mode == WeaknessMode::kWeaken) w.forceScale[m] = spec.strength;
  }
  return w;
}

std::vector<std::string> weaknessCoordinates(const Model& model, const std::vector<int>& muscles) {
  ModelData data(model);
  PathData paths(model);
  const int nc = model.ncoord();
  std::vector<char> crossed(nc, 0);
  Eigen::VectorXd q0(nc), zero = Eigen::VectorXd::Zero(nc);
  for (int j = 0; j < nc; ++j) q0[j] = model.coordinates()[j].defaultValue;
  // Poses: the default, then each independent rotational coordinate moved by +-0.3 rad.
  auto visit = [&](const Eigen::VectorXd& q) {
    setCoordinatesAndSpeeds(model, data, q, zero);
    computeMusclePaths(model, data, paths);
    for (int m : muscles)
      for (int j = 0; j < nc; ++j)
        if (std::abs(paths.momentArm(m, j)) > 1e-9) crossed[j] = 1;
  };
  visit(q0);
  for (int j = 0; j < nc; ++j) {
    const auto& c = model.coordinates()[j];
    if (c.independent >= 0 || c.motionType != MotionType::Rotational) continue;
    for (double d : {-0.3, 0.3}) {
      Eigen::VectorXd q = q0;
      q[j] += d;
      visit(q);
    }
  }
  std::vector<std::string> out;
  for (int j = 0; j < nc; ++j)
    if (crossed[j]) out.push_back(model.coordinates()[j].name);
  return out;
}

ObjectiveContext objectiveContext(const Model& model, const Weakness& weakness) {
  ObjectiveContext c;
  for (const auto& m : model.muscles()) c.muscleNames.push_back(m.name);
  c.weakenedMuscles = weakness.muscles;
  if (!weakness.muscles.empty()) c.weakenedCoordinates = weaknessCoordinates(model, weakness.muscles);
  return c;
}

}  // namespace gaitapp
