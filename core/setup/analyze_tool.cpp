#include "core/setup/analyze_tool.h"

#include <cmath>
#include <cstdio>

#include "core/dynamics/kinematics_input.h"
#include "core/io/actuator_set.h"
#include "core/io/atomic_file.h"
#include "core/io/external_loads.h"
#include "core/io/table.h"
#include "core/io/xml_util.h"
#include "core/muscle/muscle_paths.h"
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
    a.noEffect("recordAccelerations");  // dudt is not written (docs/run_tool.md)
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
    s.momentArmCoordinates = a.names("moment_arm_coordinate_list");
    a.refuseUnless("compute_moments", {"false", ""},
                   "muscle moments need compliant-tendon forces, which MuscleAnalysis does not compute in gaitapp");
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
  // Auxiliary states (compliant-tendon fiber lengths) are not part of any output gaitapp writes.
  t.noEffect("solve_for_equilibrium_for_auxiliary_states");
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

const char* const kMuscleAnalysisComment =
    "This analysis gathers basic information about muscles during a simulation (e.g., forces, tendon lengths, moment arms, etc).";

}  // namespace

ToolRun runAnalyzeTool(const AnalyzeToolSetup& s, const Registry& registry, const std::string& modelOverride, ToolModels* models) {
  const std::shared_ptr<const Model> model = toolModel(s.paths, modelOverride, registry, models);
  TrialInputs in;
  readTrialInputs(*model, s.coordinatesFile, s.lowpassHz, s.initialTime, s.finalTime, s.externalLoadsFile, in);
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
      if (!a.coordinates.empty() && a.coordinates[0] != "all") {
        std::vector<int> cols;
        for (const auto& c : a.coordinates) cols.push_back(model->coordinateIndex(c));
        for (Table* t : {&q, &u}) {
          Table r = *t;
          r.labels.clear();
          r.data.resize(t->nrow(), cols.size());
          for (size_t j = 0; j < cols.size(); ++j) r.labels.push_back(t->labels[cols[j]]), r.data.col(j) = t->data.col(cols[j]);
          *t = r;
        }
      }
      write(q, a.name + "_q");
      write(u, a.name + "_u");
    } else if (a.type == "StaticOptimization") {
      SoOptions so;
      so.activationExponent = a.activationExponent;
      SoResult r = runStaticOptimization(*model, ma, in.loadsOrNull(), actuators, so);
      write(staticOptimizationTable(r, "activation"), a.name + "_activation");
      write(staticOptimizationTable(r, "force"), a.name + "_force");
      for (const auto& issue : r.issues) run.warnings.push_back(issue.describe());
      notes += ", SO " + std::to_string(r.issues.size()) + " infeasible frames";
    } else {
      std::vector<int> muscles, coords;
      for (int i = 0; i < model->nmuscle(); ++i)
        if (a.muscles.empty() || a.muscles[0] == "all" || std::find(a.muscles.begin(), a.muscles.end(), model->muscles()[i].name) != a.muscles.end())
          muscles.push_back(i);
      for (int c = 0; c < model->ncoord(); ++c)
        if ((!a.momentArmCoordinates.empty() && a.momentArmCoordinates[0] == "all") ||
            std::find(a.momentArmCoordinates.begin(), a.momentArmCoordinates.end(), model->coordinates()[c].name) != a.momentArmCoordinates.end())
          coords.push_back(c);
      ModelData data(*model);
      PathData paths(*model);
      Eigen::MatrixXd length(ma.nframe(), muscles.size());
      std::vector<Eigen::MatrixXd> arms(coords.size(), Eigen::MatrixXd(ma.nframe(), muscles.size()));
      for (int f = 0; f < ma.nframe(); ++f) {
        setCoordinatesAndSpeeds(*model, data, ma.q.row(f).transpose(), ma.u.row(f).transpose());
        computeMusclePaths(*model, data, paths);
        for (size_t i = 0; i < muscles.size(); ++i) {
          length(f, i) = paths.length[muscles[i]];
          for (size_t c = 0; c < coords.size(); ++c) arms[c](f, i) = paths.momentArm(muscles[i], coords[c]);
        }
      }
      auto table = [&](const Eigen::MatrixXd& v, const std::string& name) {
        Table t;
        t.name = name;
        for (int i : muscles) t.labels.push_back(model->muscles()[i].name);
        t.time = ma.time;
        t.data = v;
        t.header["inDegrees"] = "no";
        t.comments = unitsComments(kMuscleAnalysisComment);
        return t;
      };
      write(table(length, "Length"), a.name + "_Length");
      for (size_t c = 0; c < coords.size(); ++c) {
        const std::string n = "MomentArm_" + model->coordinates()[coords[c]].name;
        write(table(arms[c], n), a.name + "_" + n);
      }
    }
  }
  files.commit();
  char buf[200];
  std::snprintf(buf, sizeof buf, "AnalyzeTool '%s': %zu analyses, %d frames %.4f-%.4f s", s.name.c_str(), s.analyses.size(),
                m.nframe(), m.time[0], m.time[m.nframe() - 1]);
  run.summary = buf + notes;
  return run;
}

}  // namespace gaitapp
