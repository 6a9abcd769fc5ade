#include "core/setup/id_tool.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "core/dynamics/kinematics_input.h"
#include "core/dynamics/motion_dynamics.h"
#include "core/io/atomic_file.h"
#include "core/io/external_loads.h"
#include "core/io/table.h"
#include "core/io/xml_util.h"
#include "core/setup/tool_models.h"
#include "core/setup/tool_output.h"

namespace gaitapp {

IdToolSetup readIdTool(const SetupDocument& doc) {
  IdToolSetup s;
  s.file = doc.file;
  s.name = xml::nameAttr(doc.tool);
  SetupElement t(doc.file, doc.tool);
  s.paths = readToolPaths(doc, t);
  const std::string& inputs = s.paths.inputs;
  std::vector<double> range = t.numbers("time_range", -1);
  if (!range.empty()) {
    if (range.size() != 2) throw InputError(t.locOf("time_range"), "expected 2 numbers (start end)");
    s.startTime = range[0], s.endTime = range[1];
  }
  s.excludeLoc = t.locOf("forces_to_exclude");
  s.forcesToExclude = t.names("forces_to_exclude");
  s.externalLoadsFile = setupPath(inputs, t.text("external_loads_file"));
  s.coordinatesFile = setupPath(inputs, t.text("coordinates_file"));
  if (s.coordinatesFile.empty()) throw InputError(t.locOf("coordinates_file"), "the setup names no coordinates_file");
  s.lowpassHz = t.number("lowpass_cutoff_frequency_for_coordinates", -1);
  s.outputFile = t.text("output_gen_force_file", "inverse_dynamics.sto");
  t.refuseUnless("joints_to_report_body_forces", {""}, "joint body forces are not computed by gaitapp");
  t.refuseUnless("output_body_forces_file", {"", "body_forces_at_joints.sto"},
                 "joint body forces are not computed by gaitapp");
  t.finish();
  return s;
}

void requireForcesExcluded(const Model& model, const std::vector<std::string>& ex, const SourceLoc& where) {
  auto has = [&](const std::string& n) {
    for (const auto& e : ex) {
      std::string l = e;
      std::transform(l.begin(), l.end(), l.begin(), ::tolower);
      if (l == n) return true;
    }
    return false;
  };
  const bool allMuscles = has("all") || has("muscles") || has("actuators");
  for (const auto& m : model.muscles())
    if (m.appliesForce && !allMuscles && std::find(ex.begin(), ex.end(), m.name) == ex.end())
      throw InputError(where, "muscle '" + m.name + "' is not excluded: gaitapp's inverse dynamics applies no model "
                              "forces (exclude them: <forces_to_exclude>muscles</forces_to_exclude>)");
  if (!has("all"))
    for (const auto& f : model.otherForces())
      if (std::find(ex.begin(), ex.end(), f) == ex.end() && !has("actuators"))
        throw InputError(where, "force '" + f + "' is not excluded: gaitapp's inverse dynamics applies no model forces");
}

ToolRun runIdTool(const IdToolSetup& s, const Registry& registry, const std::string& modelOverride, ToolModels* models) {
  const std::shared_ptr<const Model> model = toolModel(s.paths, modelOverride, registry, models);
  requireForcesExcluded(*model, s.forcesToExclude, s.excludeLoc);
  TrialInputs in;
  readTrialInputs(*model, s.coordinatesFile, s.lowpassHz, s.startTime, s.endTime, s.externalLoadsFile, in, models);
  const Motion& m = in.motion;
  OutputDir out(s.paths.resultsDirectory);
  const Eigen::MatrixXd tau = inverseDynamicsOverMotion(*model, m, in.loadsOrNull());
  // OpenSim 4.6 writes the generalized forces in multibody-tree (mobility) order.
  std::vector<int> order(model->ncoord());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return model->coordinates()[a].uIndex < model->coordinates()[b].uIndex; });
  const Table t = generalizedForcesTable(*model, m.time, tau, order);
  ToolRun run;
  run.files.push_back(out.file(s.outputFile));
  writeStorage(t, run.files.back());
  char buf[200];
  std::snprintf(buf, sizeof buf, "InverseDynamicsTool '%s': %d frames %.4f-%.4f s", s.name.c_str(), m.nframe(),
                m.time[0], m.time[m.nframe() - 1]);
  run.summary = buf;
  return run;
}

}  // namespace gaitapp
