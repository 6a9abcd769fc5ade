#include "core/setup/tool_output.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/common/version.h"
#include "core/io/atomic_file.h"
#include "core/dynamics/kinematics_input.h"
#include "core/setup/tool_models.h"

namespace gaitapp {

Table coordinatesTable(const Model& model, const Eigen::VectorXd& time, const Eigen::MatrixXd& q, bool inDegrees,
                       const std::string& name) {
  Table t;
  t.name = name;
  t.time = time;
  t.data = q;
  for (int c = 0; c < model.ncoord(); ++c) {
    const CoordinateInfo& ci = model.coordinates()[c];
    t.labels.push_back(ci.name);
    if (inDegrees && ci.motionType == MotionType::Rotational) t.data.col(c) *= 180.0 / M_PI;
  }
  t.header["inDegrees"] = inDegrees ? "yes" : "no";
  t.comments = unitsComments();
  return t;
}

std::vector<std::string> unitsComments(const std::string& what) {
  std::vector<std::string> c = {""};
  if (!what.empty()) c.push_back(what);
  for (const char* line : {"Units are S.I. units (second, meters, Newtons, ...)",
                           "If the header above contains a line with 'inDegrees', this indicates whether rotational "
                           "values are in degrees (yes) or radians (no).",
                           ""})
    c.push_back(line);
  return c;
}

std::vector<int> framesAtOrBefore(const Eigen::VectorXd& time, double startTime, double endTime) {
  auto lastAtOrBefore = [&](double t) {
    int i = 0;
    while (i < time.size() && !(t < time[i])) ++i;
    return std::max(i - 1, 0);
  };
  std::vector<int> rows;
  for (int r = lastAtOrBefore(startTime); r <= lastAtOrBefore(endTime); ++r) rows.push_back(r);
  return rows;
}

Motion selectFrames(const Motion& m, const std::vector<int>& rows) {
  Motion s;
  s.coordinates = m.coordinates;
  const int n = static_cast<int>(rows.size());
  s.time.resize(n);
  s.q.resize(n, m.ncoord()), s.u.resize(n, m.ncoord()), s.udot.resize(n, m.ncoord());
  for (int i = 0; i < n; ++i) {
    s.time[i] = m.time[rows[i]];
    s.q.row(i) = m.q.row(rows[i]), s.u.row(i) = m.u.row(rows[i]), s.udot.row(i) = m.udot.row(rows[i]);
  }
  return s;
}

namespace {
// out.loads from out.loadsSpec, checked to cover out.motion's times (which motionFile holds).
void bindMotionLoads(const Model& model, const std::string& motionFile, TrialInputs& out) {
  const Motion& m = out.motion;
  requireTimeRange(out.loadsSpec.data, m.time[0], m.time[m.nframe() - 1], "motion " + motionFile);
  out.loads = bindExternalLoads(model, out.loadsSpec);
}
}  // namespace

void readMotionLoads(const Model& model, const std::string& file, const std::string& motionFile, TrialInputs& out) {
  out.haveLoads = !file.empty();
  if (!out.haveLoads) return;
  out.loadsSpec = readExternalLoads(file);
  bindMotionLoads(model, motionFile, out);
}

void readTrialInputs(const Model& model, const std::string& coordinatesFile, double lowpassHz, double startTime,
                     double endTime, const std::string& externalLoadsFile, TrialInputs& out, ToolModels* shared) {
  // OpenSim's tools run from the last frame at or before the start time to the last at or
  // before the end time (Storage::findIndex), e.g. 0.59999926 s for a start of 0.6 s.
  auto select = [&](const Motion& all) { out.motion = selectFrames(all, framesAtOrBefore(all.time, startTime, endTime)); };
  if (shared) {
    select(shared->kinematics(model, coordinatesFile, lowpassHz));
  } else {
    KinematicsOptions k;
    k.coordinatesFile = coordinatesFile;
    k.lowpassHz = lowpassHz;
    select(readKinematics(model, k));
  }
  if (!shared) {
    readMotionLoads(model, externalLoadsFile, coordinatesFile, out);
    return;
  }
  out.haveLoads = !externalLoadsFile.empty();
  if (!out.haveLoads) return;
  out.loadsSpec = shared->externalLoads(externalLoadsFile);
  bindMotionLoads(model, coordinatesFile, out);
}

void readTrialInputs(const Model& model, const KinematicsOptions& k, const std::string& externalLoadsFile,
                     TrialInputs& out) {
  out.motion = readKinematics(model, k);
  readMotionLoads(model, externalLoadsFile, k.coordinatesFile, out);
}

Table generalizedForcesTable(const Model& model, const Eigen::VectorXd& time, const Eigen::MatrixXd& tau,
                             const std::vector<int>& order) {
  Table t;
  t.name = "Inverse Dynamics Generalized Forces";
  t.time = time;
  t.data.resize(tau.rows(), static_cast<Eigen::Index>(order.size()));
  for (size_t j = 0; j < order.size(); ++j) {
    const CoordinateInfo& ci = model.coordinates()[order[j]];
    t.labels.push_back(ci.name + (ci.motionType == MotionType::Rotational ? "_moment" : "_force"));
    t.data.col(static_cast<Eigen::Index>(j)) = tau.col(order[j]);
  }
  t.header["inDegrees"] = "no";
  return t;
}

Table staticOptimizationTable(const SoResult& r, const std::string& which) {
  const bool act = which == "activation";
  Table t;
  t.name = act ? "Static Optimization" : "ModelForces";
  t.labels = r.muscleNames;
  t.labels.insert(t.labels.end(), r.actuatorNames.begin(), r.actuatorNames.end());
  t.time = r.time;
  t.data = act ? r.activation : r.force;
  t.header["inDegrees"] = "no";
  t.comments = {act ? "This file contains static optimization results."
                    : "This file contains the forces exerted on a model during a simulation.",
                ""};
  return t;
}

void writeControlSet(const SoResult& r, const std::string& path, AtomicFileSet& files) {
  std::vector<std::string> names = r.muscleNames;
  names.insert(names.end(), r.actuatorNames.begin(), r.actuatorNames.end());
  // One string, numbers by std::to_chars as %.17g (OpenSim's text).
  std::string o;
  o.reserve(names.size() * (300 + r.time.size() * 130));
  auto g17 = [&](double v) {
    char num[32];
    o.append(num, std::to_chars(num, num + sizeof num, v, std::chars_format::general, 17).ptr);
  };
  // Each frame's time, formatted once (it is written under every control).
  std::vector<std::string> times(static_cast<size_t>(r.time.size()));
  for (int f = 0; f < r.time.size(); ++f) {
    char num[32];
    times[f].assign(num, std::to_chars(num, num + sizeof num, r.time[f], std::chars_format::general, 17).ptr);
  }
  o += "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n<!-- " + versionLine() + " -->\n";
  o += "<OpenSimDocument Version=\"40600\">\n\t<ControlSet name=\"Control Set\">\n\t\t<objects>\n";
  for (size_t j = 0; j < names.size(); ++j) {
    // ControlLinear's defaults (default_min 0.02, default_max 1, kp, kv), as OpenSim writes them.
    o += "\t\t\t<ControlLinear name=\"" + names[j] + "\">\n";
    o += "\t\t\t\t<is_model_control>true</is_model_control>\n\t\t\t\t<extrapolate>true</extrapolate>\n"
         "\t\t\t\t<default_min>0.02</default_min>\n\t\t\t\t<default_max>1</default_max>\n"
         "\t\t\t\t<filter_on>false</filter_on>\n\t\t\t\t<use_steps>false</use_steps>\n\t\t\t\t<x_nodes>\n";
    for (int f = 0; f < r.time.size(); ++f) {
      o += "\t\t\t\t\t<ControlLinearNode>\n\t\t\t\t\t\t<t>";
      o += times[f];
      o += "</t>\n\t\t\t\t\t\t<value>";
      g17(r.activation(f, j));
      o += "</value>\n\t\t\t\t\t</ControlLinearNode>\n";
    }
    o += "\t\t\t\t</x_nodes>\n\t\t\t\t<min_nodes />\n\t\t\t\t<max_nodes />\n\t\t\t\t<kp>100</kp>\n"
         "\t\t\t\t<kv>20</kv>\n\t\t\t</ControlLinear>\n";
  }
  o += "\t\t</objects>\n\t\t<groups />\n\t</ControlSet>\n</OpenSimDocument>\n";
  files.write(path, [&](std::ostream& os) { os << o; });
}

}  // namespace gaitapp
