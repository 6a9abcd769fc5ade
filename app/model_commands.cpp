// `gaitapp inspect` and `gaitapp paths`: what a model holds, and its muscle geometry at poses.
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/options.h"
#include "core/io/atomic_file.h"
#include "core/io/table.h"
#include "core/model/model.h"
#include "core/model/model_data.h"
#include "core/muscle/muscle_paths.h"

namespace gaitapp::app {

namespace {
const char* motionName(MotionType t) {
  return t == MotionType::Rotational ? "rotational" : t == MotionType::Translational ? "translational" : "coupled";
}
}  // namespace

int runInspect(Registry& registry, const std::vector<std::string>& args) {
  Options o("inspect", {}, args);
  if (o.positional().size() != 1) throw UsageError("inspect: expected one model file (gaitapp inspect MODEL.osim)");
  auto model = loadModel(o.positional()[0], registry);
  const ModelSpec& s = model->spec();
  std::printf("model %s (%s)\n", s.name.c_str(), s.file.c_str());
  std::printf("\nbodies (%d, plus ground):\n", model->nbody() - 1);
  for (int b = 1; b < model->nbody(); ++b) {
    const BodyInfo& bi = model->bodies()[b];
    std::printf("  %-12s mass %9.4f kg  joint %-14s parent %s\n", bi.name.c_str(), bi.mass, bi.joint.c_str(),
                model->bodies()[bi.parent].name.c_str());
  }
  std::printf("\njoints (%zu):\n", s.joints.size());
  for (const auto& j : s.joints) {
    std::string coords;
    for (const auto& c : j.coordinates) coords += (coords.empty() ? "" : " ") + c;
    std::printf("  %-14s %-12s %s -> %s  [%s]\n", j.name.c_str(), j.type.c_str(), j.parent.body.c_str(),
                j.child.body.c_str(), coords.c_str());
  }
  std::printf("\ncoordinates (%d, CoordinateSet order):\n", model->ncoord());
  for (const auto& c : model->coordinates())
    std::printf("  %-20s %-13s range [%10.5f, %10.5f]  default %9.5f%s%s%s\n", c.name.c_str(),
                motionName(c.motionType), c.rangeMin, c.rangeMax, c.defaultValue, c.locked ? "  locked" : "",
                c.clamped ? "  clamped" : "",
                c.independent >= 0 ? ("  coupled to " + model->coordinates()[c.independent].name).c_str() : "");
  std::printf("\nmuscles (%d):\n", model->nmuscle());
  for (const auto& m : model->muscles())
    std::printf("  %-14s %-28s F0 %7.1f N  l0 %.4f m  lTs %.4f m  points %zu%s%s\n", m.name.c_str(), m.type.c_str(),
                m.model->params().maxIsometricForce, m.model->params().optimalFiberLength,
                m.model->params().tendonSlackLength, m.path.size(),
                (m.wraps.empty() ? std::string() : "  wraps " + std::to_string(m.wraps.size())).c_str(),
                m.appliesForce ? "" : "  (disabled)");
  if (!s.wrapObjects.empty()) {
    std::printf("\nwrap objects (%zu):\n", s.wrapObjects.size());
    for (const auto& w : s.wrapObjects) {
      int users = 0;
      for (const auto& m : model->muscles())
        for (const auto& pw : m.wraps) users += model->wrapObjects()[pw.object].name == w.name;
      std::string dims = w.kind == WrapKind::Cylinder ? "radius " + std::to_string(w.radius) + " length " + std::to_string(w.length)
                       : w.kind == WrapKind::Sphere   ? "radius " + std::to_string(w.radius)
                       : w.kind == WrapKind::Torus    ? "inner " + std::to_string(w.innerRadius) + " outer " + std::to_string(w.outerRadius)
                                                      : "dimensions " + std::to_string(w.dimensions.x()) + " " +
                                                            std::to_string(w.dimensions.y()) + " " + std::to_string(w.dimensions.z());
      std::printf("  %-24s %-13s on %-12s %s  quadrant %s  used by %d path(s)%s%s\n", w.name.c_str(), w.type.c_str(),
                  w.body.c_str(), dims.c_str(), w.quadrant.c_str(), users, w.active ? "" : "  (inactive)",
                  w.kind == WrapKind::Ellipsoid || w.kind == WrapKind::Torus ? "  (wrapping over it not supported yet)" : "");
    }
  }
  if (!s.constraints.empty()) {
    std::printf("\nconstraints (%zu):\n", s.constraints.size());
    for (const auto& c : s.constraints)
      std::printf("  %-14s %s: %s = f(%s)%s\n", c.name.c_str(), c.type.c_str(), c.dependentCoordinate.c_str(),
                  c.independentCoordinates[0].c_str(), c.enforced ? "" : " (not enforced)");
  }
  // Coordinate actuators are used by `gaitapp so` (as OpenSim's StaticOptimization does);
  // every other non-muscle force is read and listed, not simulated.
  std::vector<std::string> actuators, others;
  for (const auto& f : model->otherForces())
    (f.rfind("CoordinateActuator ", 0) == 0 || f.rfind("ActivationCoordinateActuator ", 0) == 0 ? actuators : others)
        .push_back(f);
  if (!actuators.empty()) {
    std::printf("\ncoordinate actuators, used by static optimization (%zu):\n", actuators.size());
    for (const auto& f : actuators) std::printf("  %s\n", f.c_str());
  }
  if (!others.empty()) {
    std::printf("\nother forces, kept but not simulated (%zu):\n", others.size());
    for (const auto& f : others) std::printf("  %s\n", f.c_str());
  }
  if (!s.markers.empty()) std::printf("\nmarkers (for marker IK, docs/ik.md): %zu\n", s.markers.size());
  if (!s.ignored.empty()) std::printf("\nother components, not simulated: %zu (probes, contact geometry, ...)\n", s.ignored.size());
  for (const auto& w : model->warnings()) std::printf("\nwarning: %s\n", w.c_str());
  std::printf("\ntotal mass %.4f kg, %d coordinates, %d unlocked degrees of freedom, %d muscles\n", model->totalMass(),
              model->ncoord(), model->numUnlockedDofs(), model->nmuscle());
  return 0;
}

int runPaths(Registry& registry, const std::vector<std::string>& args) {
  Options o("paths", {{"model"}, {"poses"}, {"out"}}, args);
  if (!o.positional().empty()) throw UsageError("paths: unexpected argument '" + o.positional()[0] + "'");
  auto model = loadModel(o.require("model"), registry);
  Table poses = readTsv(o.require("poses"));
  requireRows(poses, 1, "poses");
  const std::string outDir = o.require("out");
  // Every pose column must be a coordinate; every unlocked independent coordinate must be given.
  std::vector<int> cols(model->ncoord(), -1);
  for (const auto& l : poses.labels)
    if (model->coordinateIndex(l) < 0)
      throw InputError(SourceLoc{poses.source, 0, l}, "column '" + l + "' is not a coordinate of model '" + model->name() + "'");
  for (int c = 0; c < model->ncoord(); ++c) {
    cols[c] = poses.findColumn(model->coordinates()[c].name);
    const CoordinateInfo& ci = model->coordinates()[c];
    if (cols[c] < 0 && !ci.locked && ci.independent < 0)
      throw InputError(SourceLoc{poses.source, 0, ci.name}, "poses have no column for coordinate '" + ci.name + "'");
  }
  ModelData data(*model);
  PathData paths(*model);
  std::ostringstream lengths, arms;
  lengths << "# gaitapp paths: musculotendon length, m\npose_id\tmuscle\tlength\n";
  arms << "# gaitapp paths: moment arm r = -dL/dq, m (rows with |r| > 1e-6)\npose_id\tmuscle\tcoordinate\tmoment_arm\n";
  Eigen::VectorXd q = model->defaultCoordinates(), u = Eigen::VectorXd::Zero(model->ncoord());
  for (int r = 0; r < poses.nrow(); ++r) {
    for (int c = 0; c < model->ncoord(); ++c) {
      const CoordinateInfo& ci = model->coordinates()[c];
      if (cols[c] >= 0) q[c] = poses.data(r, cols[c]);
      else if (ci.independent >= 0) q[c] = ci.coupling->value(q[ci.independent]);
    }
    setCoordinatesAndSpeeds(*model, data, q, u);
    computeMusclePaths(*model, data, paths);
    std::string pid = formatDouble(poses.time[r]);
    // No output file holds a NaN or an infinity (docs/errors.md): a pose that breaks the
    // path geometry is a numerical failure, and nothing is written.
    for (int m = 0; m < model->nmuscle(); ++m)
      if (!std::isfinite(paths.length[m]) || !paths.momentArm.row(m).allFinite())
        throw NumericalError("paths", poses.time[r], "muscle '" + model->muscles()[m].name + "'",
                             "length or moment arm not finite at pose_id " + pid + " (" + poses.source + " line " +
                                 std::to_string(poses.lines.empty() ? 0 : poses.lines[r]) + ")");
    for (int m = 0; m < model->nmuscle(); ++m) {
      const std::string& mn = model->muscles()[m].name;
      lengths << pid << '\t' << mn << '\t' << formatDouble(paths.length[m]) << '\n';
      for (int c = 0; c < model->ncoord(); ++c)
        if (std::abs(paths.momentArm(m, c)) > 1e-6)
          arms << pid << '\t' << mn << '\t' << model->coordinates()[c].name << '\t' << formatDouble(paths.momentArm(m, c)) << '\n';
    }
  }
  // The folder only now: a pose that fails leaves no empty folder behind.
  OutputDir out(outDir);
  writeTextAtomically(out.file("lengths.tsv"), lengths.str());
  writeTextAtomically(out.file("moment_arms.tsv"), arms.str());
  std::printf("wrote %s and %s (%d poses x %d muscles)\n", out.file("lengths.tsv").c_str(),
              out.file("moment_arms.tsv").c_str(), poses.nrow(), model->nmuscle());
  return 0;
}

}  // namespace gaitapp::app
