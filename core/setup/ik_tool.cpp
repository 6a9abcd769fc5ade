#include "core/setup/ik_tool.h"

#include <cmath>
#include <filesystem>
#include <memory>

#include "core/io/atomic_file.h"
#include "core/io/table.h"
#include "core/io/xml_util.h"
#include "core/setup/tool_models.h"
#include "core/setup/tool_output.h"
#include "core/signal/gcv_spline.h"
#include "core/signal/lowpass.h"

namespace gaitapp {

IkToolSetup readIkTool(const SetupDocument& doc) {
  IkToolSetup s;
  s.file = doc.file;
  SetupElement t(doc.file, doc.tool);
  s.name = xml::nameAttr(doc.tool);
  s.paths = readToolPaths(doc, t);
  const std::string& inputs = s.paths.inputs;
  s.constraintWeightLoc = t.locOf("constraint_weight");
  s.constraintWeight = t.number("constraint_weight", HUGE_VAL, true);
  if (!(s.constraintWeight >= 0)) throw InputError(t.locOf("constraint_weight"), "constraint_weight must be >= 0");
  s.accuracy = t.number("accuracy", 1e-5);
  if (!(s.accuracy > 0)) throw InputError(t.locOf("accuracy"), "accuracy must be > 0");
  s.markerFile = setupPath(inputs, t.text("marker_file"));
  if (s.markerFile.empty()) throw InputError(t.locOf("marker_file"), "the setup names no marker_file");
  s.coordinateFile = setupPath(inputs, t.text("coordinate_file"));
  std::vector<double> range = t.numbers("time_range", -1);
  if (!range.empty()) {
    if (range.size() != 2) throw InputError(t.locOf("time_range"), "expected 2 numbers (start end)");
    s.startTime = range[0], s.endTime = range[1];
  }
  s.reportErrors = t.flag("report_errors", true);
  s.reportMarkerLocations = t.flag("report_marker_locations", false);
  s.outputMotionFile = setupPath(doc.folder, t.text("output_motion_file"));
  if (const tinyxml2::XMLElement* ts = t.child("IKTaskSet")) {
    SetupElement set(doc.file, ts);
    if (const tinyxml2::XMLElement* objs = set.child("objects")) {
      for (const tinyxml2::XMLElement* o = objs->FirstChildElement(); o; o = o->NextSiblingElement()) {
        SetupElement task(doc.file, o);
        const std::string type = o->Name(), name = xml::nameAttr(o);
        if (type != "IKMarkerTask" && type != "IKCoordinateTask")
          throw InputError(task.loc(), "unknown task type in IKTaskSet (expected IKMarkerTask or IKCoordinateTask)");
        if (name.empty()) throw InputError(task.loc(), type + " has no name");
        const bool apply = task.flag("apply", true);
        const double weight = task.number("weight", 1.0);
        if (weight < 0) throw InputError(task.locOf("weight"), "weight must be >= 0");
        if (type == "IKMarkerTask") {
          task.finish();
          if (apply) s.markerTasks.push_back({name, weight, task.loc()});
        } else {
          IkCoordinateTaskSetup c;
          c.name = name;
          c.weight = weight;
          c.loc = task.loc();
          c.valueType = task.text("value_type", "default_value");
          c.value = task.number("value", 0.0);
          if (c.valueType != "default_value" && c.valueType != "manual_value" && c.valueType != "from_file")
            throw InputError(task.locOf("value_type"), "value_type must be default_value, manual_value or from_file");
          task.finish();
          if (apply) s.coordinateTasks.push_back(c);
        }
      }
    }
    set.noEffect("groups");  // task groups only organise the GUI's list
    set.finish();
  }
  t.finish();
  return s;
}

ToolRun runIkTool(const IkToolSetup& s, const Registry& registry, const std::string& modelOverride, ToolModels* models) {
  const std::shared_ptr<const Model> model = toolModel(s.paths, modelOverride, registry, models);
  if (std::isfinite(s.constraintWeight))
    for (const auto& c : model->spec().constraints)
      if (c.enforced)
        throw InputError(s.constraintWeightLoc, "a finite constraint_weight with enforced constraints (" + c.name +
                                                    ") is not supported: gaitapp enforces constraints exactly (use Infinity)");
  MarkerTrajectories traj = readTrc(s.markerFile);

  // Coordinate targets: the model default, a manual value or the coordinate file (OpenSim:
  // degrees to radians, then GCVSplineSet(5) interpolation).
  std::shared_ptr<GcvSplineSet> splines;
  std::shared_ptr<Table> coords;
  std::vector<IkCoordinateTask> tasks;
  for (const auto& c : s.coordinateTasks) {
    const int ci = model->coordinateIndex(c.name);
    if (ci < 0) throw InputError(c.loc, "IKCoordinateTask names a coordinate '" + c.name + "' the model does not have");
    IkCoordinateTask task{c.name, c.weight, {}, c.loc};
    if (c.valueType == "default_value") {
      const double v = model->coordinates()[ci].defaultValue;
      task.target = [v](double) { return v; };
    } else if (c.valueType == "manual_value") {
      const double v = c.value;
      task.target = [v](double) { return v; };
    } else {
      if (s.coordinateFile.empty())
        throw InputError(c.loc, "value_type from_file needs a coordinate_file");
      if (!splines) {
        coords = std::make_shared<Table>(readStorage(s.coordinateFile));
        if (coords->inDegrees()) {
          std::vector<std::string> rot;
          for (const auto& l : coords->labels) {
            const int k = model->coordinateIndex(l);
            if (k >= 0 && model->coordinates()[k].motionType == MotionType::Rotational) rot.push_back(l);
          }
          degreesToRadians(*coords, rot);
        }
        splines = std::make_shared<GcvSplineSet>(*coords);
      }
      const int col = coords->columnIndex(c.name);
      task.target = [splines, col](double t) { return splines->spline(col).eval(t, 0); };
    }
    tasks.push_back(std::move(task));
  }
  IkSettings settings;
  settings.startTime = s.startTime;
  settings.endTime = s.endTime;
  IkResult r = solveMarkerIk(*model, traj, s.markerTasks, tasks, settings);

  ToolRun run;
  std::unique_ptr<OutputDir> results;
  if (s.reportErrors || s.reportMarkerLocations) results = std::make_unique<OutputDir>(s.paths.resultsDirectory);
  if (!s.outputMotionFile.empty()) {
    std::filesystem::path parent = std::filesystem::path(s.outputMotionFile).parent_path();
    if (!parent.empty()) OutputDir check(parent.string());
    writeStorage(coordinatesTable(*model, r.time, r.q, true), s.outputMotionFile);
    run.files.push_back(s.outputMotionFile);
  }
  // OpenSim's two marker tables: errors and, when asked, model marker locations.
  auto writeMarkerTable = [&](const std::string& name, std::vector<std::string> labels, const Eigen::MatrixXd& data,
                              const std::string& suffix) {
    Table t;
    t.name = name;
    t.labels = std::move(labels);
    t.time = r.time;
    t.data = data;
    t.header["inDegrees"] = "no";
    run.files.push_back(results->file(s.name + suffix));
    writeStorage(t, run.files.back());
  };
  if (s.reportErrors)
    writeMarkerTable("Model Marker Errors from IK", {"total_squared_error", "marker_error_RMS", "marker_error_max"},
                     r.markerErrors, "_ik_marker_errors.sto");
  if (s.reportMarkerLocations) {
    std::vector<std::string> labels;
    for (const auto& n : r.markers)
      for (const char* a : {"_tx", "_ty", "_tz"}) labels.push_back(n + a);
    writeMarkerTable("Model Marker Locations from IK", labels, r.markerLocations, "_ik_model_marker_locations.sto");
  }
  double rmsMax = 0, rmsSum = 0, iterations = 0;
  for (int f = 0; f < r.nframe(); ++f)
    rmsSum += r.markerErrors(f, 1), rmsMax = std::max(rmsMax, r.markerErrors(f, 1)), iterations += r.iterations[f];
  char buf[240];
  std::snprintf(buf, sizeof buf,
                "InverseKinematicsTool '%s': %d frames %.4f-%.4f s, %zu markers; marker RMS mean %.6g m, max %.6g m; "
                "%.1f iterations per frame",
                s.name.c_str(), r.nframe(), r.time[0], r.time[r.nframe() - 1], r.markers.size(), rmsSum / r.nframe(), rmsMax,
                iterations / r.nframe());
  run.summary = buf;
  return run;
}

}  // namespace gaitapp
