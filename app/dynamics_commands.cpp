// `gaitapp id`: inverse dynamics from explicit states or from OpenSim motion files.
#include <cstdio>
#include <numeric>
#include <sstream>

#include "app/commands.h"
#include "app/options.h"
#include "core/dynamics/inverse_dynamics.h"
#include "core/dynamics/kinematics_input.h"
#include "core/dynamics/motion_dynamics.h"
#include "core/io/atomic_file.h"
#include "core/io/table.h"
#include "core/setup/tool_output.h"
#include "core/so/static_optimization.h"

namespace gaitapp::app {

namespace {

// --coordinates, --speeds, --accelerations, --lowpass, --start, --end (id, so, centroidal).
KinematicsOptions kinematicsOptions(const Options& o) {
  KinematicsOptions k;
  k.coordinatesFile = o.require("coordinates");
  k.speedsFile = o.get("speeds");
  k.accelerationsFile = o.get("accelerations");
  k.lowpassHz = o.getDouble("lowpass", -1);
  k.startTime = o.getDouble("start", -1e300);
  k.endTime = o.getDouble("end", 1e300);
  return k;
}

// --external-loads: "" when not given; given, it must name a file.
std::string externalLoadsFile(const Options& o, const char* command) {
  if (!o.has("external-loads")) return "";
  if (o.require("external-loads").empty()) throw UsageError(std::string(command) + ": --external-loads needs a file");
  return o.require("external-loads");
}

// `--states` layout: state_id, q_*, u_*, udot_* by coordinate name; writes state_id, tau_*.
int idFromStates(const Model& model, const Options& o) {
  Table t = readTsv(o.require("states"));
  requireRows(t, 1, "states");
  std::string outPath = o.require("out");
  std::vector<int> qc(model.ncoord()), uc(model.ncoord()), ac(model.ncoord());
  for (int c = 0; c < model.ncoord(); ++c) {
    const std::string& n = model.coordinates()[c].name;
    qc[c] = t.columnIndex("q_" + n);
    uc[c] = t.columnIndex("u_" + n);
    ac[c] = t.columnIndex("udot_" + n);
  }
  ModelData data(model);
  IdData id(model);
  Table out;
  out.firstLabel = "state_id";
  for (const auto& ci : model.coordinates()) out.labels.push_back("tau_" + ci.name);
  out.time = t.time;
  out.data.resize(t.nrow(), model.ncoord());
  Eigen::VectorXd q(model.ncoord()), u(model.ncoord()), a(model.ncoord()), tau;
  for (int r = 0; r < t.nrow(); ++r) {
    for (int c = 0; c < model.ncoord(); ++c) q[c] = t.data(r, qc[c]), u[c] = t.data(r, uc[c]), a[c] = t.data(r, ac[c]);
    setCoordinatesAndSpeeds(model, data, q, u);
    inverseDynamics(model, data, id, a, {}, tau);
    out.data.row(r) = tau.transpose();
  }
  out.comments.push_back("gaitapp id: generalized forces (N m or N) for " + model.name());
  writeTsv(out, outPath);
  std::printf("wrote %s (%d states)\n", outPath.c_str(), t.nrow());
  return 0;
}

// Motion files (+ optional external loads): OpenSim's InverseDynamics .sto columns.
int idFromMotion(const Model& model, const Options& o) {
  const KinematicsOptions k = kinematicsOptions(o);
  std::string outPath = o.require("out");
  TrialInputs in;
  readTrialInputs(model, k, externalLoadsFile(o, "id"), in);
  const Motion& m = in.motion;
  std::vector<int> order(model.ncoord());  // model coordinate order
  std::iota(order.begin(), order.end(), 0);
  writeStorage(generalizedForcesTable(model, m.time, inverseDynamicsOverMotion(model, m, in.loadsOrNull()), order),
               outPath);
  std::printf("wrote %s (%d frames, %.4f-%.4f s)\n", outPath.c_str(), m.nframe(), m.time[0], m.time[m.nframe() - 1]);
  return 0;
}

}  // namespace

int runId(Registry& registry, const std::vector<std::string>& args) {
  Options o("id", {{"model"}, {"states"}, {"coordinates"}, {"speeds"}, {"accelerations"}, {"external-loads"},
                   {"lowpass"}, {"start"}, {"end"}, {"out"}},
            args);
  if (!o.positional().empty()) throw UsageError("id: unexpected argument '" + o.positional()[0] + "'");
  if (o.has("states") == o.has("coordinates")) throw UsageError("id: give either --states or --coordinates");
  auto model = loadModel(o.require("model"), registry);
  return o.has("states") ? idFromStates(*model, o) : idFromMotion(*model, o);
}

}  // namespace gaitapp::app

namespace gaitapp::app {

// `gaitapp so`: OpenSim-compatible static optimization files.
int runSo(Registry& registry, const std::vector<std::string>& args) {
  Options o("so", {{"model"}, {"coordinates"}, {"speeds"}, {"accelerations"}, {"external-loads"}, {"actuators"},
                   {"lowpass"}, {"start"}, {"end"}, {"activation-exponent"}, {"include-passive", false}, {"tendon"}, {"out"}},
            args);
  if (!o.positional().empty()) throw UsageError("so: unexpected argument '" + o.positional()[0] + "'");
  const std::string tendon = o.get("tendon", "rigid");
  if (tendon != "rigid" && tendon != "compliant")
    throw UsageError("so: --tendon must be rigid or compliant, got '" + tendon + "'");
  auto model = loadModel(o.require("model"), registry);
  const KinematicsOptions k = kinematicsOptions(o);
  SoOptions so;
  so.activationExponent = o.getDouble("activation-exponent", 2.0);
  so.includePassive = o.has("include-passive");
  so.tendon = tendon == "compliant" ? SoTendon::Compliant : SoTendon::Rigid;
  // Everything is read and checked before the output folder is touched.
  TrialInputs in;
  readTrialInputs(*model, k, externalLoadsFile(o, "so"), in);
  const Motion& m = in.motion;
  // The model's own coordinate actuators, then the file's (OpenSim's StaticOptimization uses both).
  std::vector<ActuatorSpec> actuatorSpecs = modelCoordinateActuators(*model);
  if (o.has("actuators")) {
    std::vector<ActuatorSpec> fromFile = readActuatorSet(o.require("actuators"));
    actuatorSpecs.insert(actuatorSpecs.end(), fromFile.begin(), fromFile.end());
  }
  std::vector<BoundActuator> actuators = bindActuators(*model, actuatorSpecs);
  OutputDir out(o.require("out"));
  SoResult r = runStaticOptimization(*model, m, in.loadsOrNull(), actuators, so);
  for (const auto& issue : r.issues) std::fprintf(stderr, "gaitapp: warning: %s\n", issue.describe().c_str());

  // OpenSim's two files: activations/controls and forces, muscles then actuators.
  // Both files or neither, made durable together (one commit point, core/io/atomic_file.h).
  std::string base = model->name() + "_StaticOptimization_";
  AtomicFileSet files;
  writeStorage(staticOptimizationTable(r, "activation"), out.file(base + "activation.sto"), files);
  writeStorage(staticOptimizationTable(r, "force"), out.file(base + "force.sto"), files);
  if (so.tendon == SoTendon::Compliant) {
    // The equilibrium fiber lengths (rigid-tendon ones for the muscles the file makes rigid).
    Table fl;
    fl.name = "FiberLength";
    fl.labels = r.muscleNames;
    fl.time = r.time;
    fl.data = r.fiberLength;
    fl.header["inDegrees"] = "no";
    fl.comments = {"Fiber lengths (m) of static optimization with compliant tendons.", ""};
    writeStorage(fl, out.file(base + "fiber_length.sto"), files);
    std::printf("compliant tendons: %d muscles in fiber-tendon equilibrium, %.2f QP solves per frame, "
                "max equilibrium residual %.1e F0\n",
                r.compliantMuscles, m.nframe() ? double(r.tendonIterations) / m.nframe() : 0.0,
                r.maxEquilibriumResidual);
  }
  files.commit();
  std::printf("wrote %s and %s (%d frames, %zu infeasible)\n", out.file(base + "activation.sto").c_str(),
              out.file(base + "force.sto").c_str(), m.nframe(), r.issues.size());
  return r.issues.empty() ? 0 : 3;
}

}  // namespace gaitapp::app

namespace gaitapp::app {

// `gaitapp centroidal`: whole-body COG and angular momentum about it along a motion
// (e.g. a measured walk), for comparison with planned gaits (paper Fig. 5b).
int runCentroidal(Registry& registry, const std::vector<std::string>& args) {
  Options o("centroidal", {{"model"}, {"coordinates"}, {"speeds"}, {"accelerations"}, {"lowpass"}, {"start"}, {"end"}, {"out"}},
            args);
  if (!o.positional().empty()) throw UsageError("centroidal: unexpected argument '" + o.positional()[0] + "'");
  auto model = loadModel(o.require("model"), registry);
  const KinematicsOptions k = kinematicsOptions(o);
  const std::string outPath = o.require("out");
  Motion m = readKinematics(*model, k);
  Table out;
  out.name = "Centroidal quantities";
  out.labels = {"cog_x", "cog_y", "cog_z", "cog_vx", "cog_vy", "cog_vz", "L_x", "L_y", "L_z"};
  out.time = m.time;
  out.data = centroidalOverMotion(*model, m);
  out.header["inDegrees"] = "no";
  writeStorage(out, outPath);
  std::printf("wrote %s (%d frames)\n", outPath.c_str(), m.nframe());
  return 0;
}

}  // namespace gaitapp::app
