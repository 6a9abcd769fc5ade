#include "core/setup/analyze_tool.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/dynamics/kinematics_input.h"
#include "core/io/actuator_set.h"
#include "core/io/atomic_file.h"
#include "core/io/external_loads.h"
#include "core/io/table.h"
#include "core/io/xml_util.h"
#include "core/muscle/muscle_paths.h"
#include "core/setup/muscle_analysis.h"
#include "core/setup/tool_models.h"
#include "core/setup/tool_output.h"
#include "core/so/static_optimization.h"

namespace gaitapp {

namespace {

const char* const kNoIntegration =
    "AnalyzeTool runs along the coordinates file: nothing is integrated, so the integrator settings have no effect";

AnalysisSetup readAnalysis(const std::string& file, const tinyxml2::XMLElement* e) {
  SetupElement a(file, e);
  AnalysisSetup s;
  s.type = e->Name();
  s.name = xml::nameAttr(e);
  s.loc = a.loc();
  if (s.type != "Kinematics" && s.type != "StaticOptimization" && s.type != "MuscleAnalysis")
    throw InputError(s.loc, "analysis '" + s.type + "' is not supported (run-tool runs Kinematics, StaticOptimization, MuscleAnalysis)");
  a.refuseUnless("on", {"true", ""}, "an analysis that is off: remove it from the AnalysisSet");
  s.startTime = a.number("start_time", -HUGE_VAL, true);
  s.endTime = a.number("end_time", HUGE_VAL, true);
  const double step = a.number("step_interval", 1);
  if (step < 1 || step != std::floor(step)) throw InputError(a.locOf("step_interval"), "step_interval must be a positive integer");
  s.stepInterval = static_cast<int>(step);
  s.inDegrees = a.flag("in_degrees", true);
  if (s.type == "Kinematics") {
    s.coordinates = a.names("coordinates");
  } else if (s.type == "StaticOptimization") {
    a.refuseUnless("use_model_force_set", {"true", ""}, "the model's muscles are what gaitapp's SO distributes");
    s.activationExponent = a.number("activation_exponent", 2);
    if (!(s.activationExponent > 0)) throw InputError(a.locOf("activation_exponent"), "activation_exponent must be > 0");
    a.refuseUnless("use_muscle_physiology", {"true", ""}, "gaitapp's SO always uses force-length-velocity");
    // gaitapp solves each frame's optimum to its QP's precision; these bound OpenSim's iterative solver.
    a.noEffect("optimizer_convergence_criterion");
    a.noEffect("optimizer_max_iterations");
    a.noEffect("optimizer_algorithm");
  } else {
    s.muscles = a.names("muscle_list");
    if (a.child("moment_arm_coordinate_list")) s.momentArmCoordinates = a.names("moment_arm_coordinate_list");
    s.computeMoments = a.flag("compute_moments", true);
  }
  a.finish();
  return s;
}

}  // namespace

AnalyzeToolSetup readAnalyzeTool(const SetupDocument& doc) {
  AnalyzeToolSetup s;
  s.file = doc.file;
  s.name = xml::nameAttr(doc.tool);
  SetupElement t(doc.file, doc.tool);
  s.paths = readToolPaths(doc, t);
  const std::string& inputs = s.paths.inputs;
  t.refuseUnless("replace_force_set", {"false", ""}, "replacing the model's muscles is not supported");
  for (const auto& f : t.names("force_set_files")) s.forceSetFiles.push_back(setupPath(inputs, f));
  t.noEffect("output_precision");  // gaitapp always writes 17 significant digits
  s.initialTime = t.number("initial_time", -HUGE_VAL, true);
  s.finalTime = t.number("final_time", HUGE_VAL, true);
  // The fiber lengths of MuscleAnalysis and of Kinematics' forward dynamics (docs/run_tool.md).
  s.equilibrate = t.flag("solve_for_equilibrium_for_auxiliary_states", false);
  for (const char* n : {"maximum_number_of_integrator_steps", "maximum_integrator_step_size",
                        "minimum_integrator_step_size", "integrator_error_tolerance"}) {
    (void)kNoIntegration;
    t.noEffect(n);
  }
  t.noEffect("defaults");  // prototypes for the GUI's new objects; they define nothing here
  if (const tinyxml2::XMLElement* as = t.child("AnalysisSet")) {
    SetupElement set(doc.file, as);
    if (const tinyxml2::XMLElement* objs = set.child("objects"))
      for (const tinyxml2::XMLElement* o = objs->FirstChildElement(); o; o = o->NextSiblingElement())
        s.analyses.push_back(readAnalysis(doc.file, o));
    set.noEffect("groups");
    set.finish();
  }
  if (s.analyses.empty()) throw InputError(t.loc(), "the AnalysisSet holds no analysis");
  if (const tinyxml2::XMLElement* cs = t.child("ControllerSet")) {
    const tinyxml2::XMLElement* objs = cs->FirstChildElement("objects");
    if (objs && objs->FirstChildElement())
      throw InputError(xml::locOf(doc.file, objs->FirstChildElement()), "controllers are not supported (the analyses need none)");
  }
  s.externalLoadsFile = setupPath(inputs, t.text("external_loads_file"));
  t.refuseUnless("states_file", {""}, "give the motion as coordinates_file");
  s.coordinatesFile = setupPath(inputs, t.text("coordinates_file"));
  if (s.coordinatesFile.empty()) throw InputError(t.locOf("coordinates_file"), "the setup names no coordinates_file");
  t.refuseUnless("speeds_file", {""}, "speeds come from differentiating the coordinates");
  s.lowpassHz = t.number("lowpass_cutoff_frequency_for_coordinates", -1);
  t.finish();
  return s;
}

namespace {

// Frames of an analysis: from its start to its end time (at or before, as the tool's frames)
// every step_interval-th.
std::vector<int> analysisFrames(const Motion& m, const AnalysisSetup& a) {
  std::vector<int> rows;
  for (int r : framesAtOrBefore(m.time, a.startTime, a.endTime))
    if (r % a.stepInterval == 0) rows.push_back(r);
  return rows;
}

// The columns `cols` of t, in that order.
Table selectColumns(const Table& t, const std::vector<int>& cols) {
  Table r = t;
  r.labels.clear();
  r.data.resize(t.nrow(), cols.size());
  for (size_t j = 0; j < cols.size(); ++j) r.labels.push_back(t.labels[cols[j]]), r.data.col(j) = t.data.col(cols[j]);
  return r;
}

// MuscleAnalysis's muscles (muscle_list, model order) and moment-arm coordinates
// (moment_arm_coordinate_list, model order).
std::pair<std::vector<int>, std::vector<int>> muscleAnalysisSelection(const Model& model, const AnalysisSetup& a) {
  auto listed = [](const std::vector<std::string>& list, const std::string& name) {
    return (!list.empty() && list[0] == "all") || std::find(list.begin(), list.end(), name) != list.end();
  };
  std::vector<int> muscles, coords;
  for (int i = 0; i < model.nmuscle(); ++i)
    if (a.muscles.empty() || listed(a.muscles, model.muscles()[i].name)) muscles.push_back(i);
  for (int c = 0; c < model.ncoord(); ++c)
    if (listed(a.momentArmCoordinates, model.coordinates()[c].name)) coords.push_back(c);
  return {muscles, coords};
}

// The fiber states behind Kinematics' accelerations and MuscleAnalysis's files exist for every
// muscle they need, and nothing else in the model would add a force OpenSim applies.
void checkMuscleStates(const Model& model, const AnalysisSetup& a) {
  std::vector<int> need;
  if (a.type == "MuscleAnalysis") {
    need = muscleAnalysisSelection(model, a).first;
  } else {
    for (int i = 0; i < model.nmuscle(); ++i) need.push_back(i);
    if (!model.otherForces().empty())
      throw InputError(a.loc, "Kinematics' accelerations (_dudt.sto) would need the force '" + model.otherForces()[0] +
                                  "', which gaitapp does not simulate");
  }
  const int m = firstMuscleWithoutFiberState(model, need);
  if (m >= 0)
    throw InputError(a.loc, a.type + " needs the fiber state of muscle '" + model.muscles()[m].name + "' (" +
                                model.muscles()[m].type + "), which gaitapp computes for Thelen2003Muscle only" +
                                (a.type == "Kinematics" ? " (for the forward-dynamics accelerations of _dudt.sto)" : ""));
}

}  // namespace

ToolRun runAnalyzeTool(const AnalyzeToolSetup& s, const Registry& registry, const std::string& modelOverride, ToolModels* models) {
  const std::shared_ptr<const Model> model = toolModel(s.paths, modelOverride, registry, models);
  TrialInputs in;
  readTrialInputs(*model, s.coordinatesFile, s.lowpassHz, s.initialTime, s.finalTime, s.externalLoadsFile, in, models);
  const Motion& m = in.motion;
  std::vector<BoundActuator> actuators;
  for (const auto& f : s.forceSetFiles) {
    auto more = bindActuators(*model, readActuatorSet(f));
    actuators.insert(actuators.end(), more.begin(), more.end());
  }
  // Every name an analysis asks for is checked before any output.
  for (const auto& a : s.analyses) {
    for (const auto& c : a.coordinates)
      if (c != "all" && model->coordinateIndex(c) < 0) throw InputError(a.loc, "coordinate '" + c + "' is not in the model");
    for (const auto& c : a.momentArmCoordinates)
      if (c != "all" && model->coordinateIndex(c) < 0) throw InputError(a.loc, "coordinate '" + c + "' is not in the model");
    for (const auto& mu : a.muscles)
      if (mu != "all" && model->muscleIndex(mu) < 0) throw InputError(a.loc, "muscle '" + mu + "' is not in the model");
    if (a.type != "StaticOptimization") checkMuscleStates(*model, a);
  }
  OutputDir out(s.paths.resultsDirectory);
  ToolRun run;
  AtomicFileSet files;  // every analysis's files or none, made durable together at the end
  auto write = [&](const Table& t, const std::string& suffix) {
    run.files.push_back(out.file(s.name + "_" + suffix + ".sto"));
    writeStorage(t, run.files.back(), files);
  };
  std::string notes;
  for (const auto& a : s.analyses) {
    const Motion ma = selectFrames(m, analysisFrames(m, a));
    if (a.type == "Kinematics") {
      Table q = coordinatesTable(*model, ma.time, ma.q, a.inDegrees), u = coordinatesTable(*model, ma.time, ma.u, a.inDegrees, "Speeds");
      std::vector<int> cols;
      if (!a.coordinates.empty() && a.coordinates[0] != "all") {
        for (const auto& c : a.coordinates) cols.push_back(model->coordinateIndex(c));
        q = selectColumns(q, cols);
        u = selectColumns(u, cols);
      }
      write(q, a.name + "_q");
      write(u, a.name + "_u");
      const Eigen::MatrixXd udot = forwardAccelerationsOverMotion(*model, ma, in.loadsOrNull(), s.equilibrate, run.warnings);
      Table dudt = coordinatesTable(*model, ma.time, udot, a.inDegrees, "Accelerations");
      if (!cols.empty()) dudt = selectColumns(dudt, cols);
      write(dudt, a.name + "_dudt");
    } else if (a.type == "StaticOptimization") {
      SoOptions so;
      so.activationExponent = a.activationExponent;
      SoResult r = runStaticOptimization(*model, ma, in.loadsOrNull(), actuators, so);
      write(staticOptimizationTable(r, "activation"), a.name + "_activation");
      write(staticOptimizationTable(r, "force"), a.name + "_force");
      run.files.push_back(out.file(s.name + "_" + a.name + "_controls.xml"));
      writeControlSet(r, run.files.back(), files);
      for (const auto& issue : r.issues) run.warnings.push_back(issue.describe());
      notes += ", SO " + std::to_string(r.issues.size()) + " infeasible frames";
    } else {
      const auto [muscles, coords] = muscleAnalysisSelection(*model, a);
      for (const Table& t : muscleAnalysisTables(*model, ma, muscles, a.computeMoments ? coords : std::vector<int>{},
                                                 s.equilibrate, run.warnings))
        write(t, a.name + "_" + t.name);
    }
  }
  // Kinematics and MuscleAnalysis meet the same failed equilibria: each said once.
  std::vector<std::string> once;
  for (const auto& w : run.warnings)
    if (std::find(once.begin(), once.end(), w) == once.end()) once.push_back(w);
  run.warnings = once;
  files.commit();
  char buf[200];
  std::snprintf(buf, sizeof buf, "AnalyzeTool '%s': %zu analyses, %d frames %.4f-%.4f s", s.name.c_str(), s.analyses.size(),
                m.nframe(), m.time[0], m.time[m.nframe() - 1]);
  run.summary = buf + notes;
  return run;
}

}  // namespace gaitapp
