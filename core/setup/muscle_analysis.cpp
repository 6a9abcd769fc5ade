#include "core/setup/muscle_analysis.h"

#include <cmath>
#include <cstdio>

#include "core/model/model_data.h"
#include "core/setup/tool_output.h"

namespace gaitapp {

namespace {

const char* const kMuscleAnalysisComment =
    "This analysis gathers basic information about muscles during a simulation (e.g., forces, tendon lengths, moment arms, etc).";

// A MuscleAnalysis table: one column per muscle, OpenSim's header.
Table muscleTable(const Model& model, const std::vector<int>& muscles, const Eigen::VectorXd& time,
                  const Eigen::MatrixXd& v, const std::string& name) {
  Table t;
  t.name = name;
  for (int i : muscles) t.labels.push_back(model.muscles()[i].name);
  t.time = time;
  t.data = v;
  t.header["inDegrees"] = "no";
  t.comments = unitsComments(kMuscleAnalysisComment);
  return t;
}

// The fiber-state tables in OpenSim's storage order, with the member each one reports.
struct FiberColumn {
  const char* name;
  double FiberState::*member;
};
const FiberColumn kFiberColumns[] = {
    {"PennationAngle", &FiberState::pennationAngle},
    {"FiberLength", &FiberState::fiberLength},
    {"NormalizedFiberLength", &FiberState::normFiberLength},
    {"TendonLength", &FiberState::tendonLength},
    {"FiberVelocity", &FiberState::fiberVelocity},
    {"NormFiberVelocity", &FiberState::normFiberVelocity},
    {"PennationAngularVelocity", &FiberState::pennationAngularVelocity},
    {"TendonForce", &FiberState::tendonForce},
    {"FiberForce", &FiberState::fiberForce},
    {"ActiveFiberForce", &FiberState::activeFiberForce},
    {"PassiveFiberForce", &FiberState::passiveFiberForce},
    {"ActiveFiberForceAlongTendon", &FiberState::activeFiberForceAlongTendon},
    {"PassiveFiberForceAlongTendon", &FiberState::passiveFiberForceAlongTendon},
    {"FiberActivePower", &FiberState::fiberActivePower},
    {"FiberPassivePower", &FiberState::fiberPassivePower},
    {"TendonPower", &FiberState::tendonPower},
    {"MuscleActuatorPower", &FiberState::musclePower},
};

}  // namespace

int firstMuscleWithoutFiberState(const Model& model, const std::vector<int>& muscles) {
  for (int i : muscles)
    if (!model.muscles()[i].model->hasFiberState()) return i;
  return -1;
}

void muscleFiberStates(const Model& model, const PathData& paths, const std::vector<int>& muscles, bool equilibrate,
                       double time, std::vector<FiberState>& out, std::vector<std::string>& warnings) {
  out.resize(model.nmuscle());
  for (int i : muscles) {
    const MuscleInfo& mi = model.muscles()[i];
    const MuscleModel& mm = *mi.model;
    const double a = mm.params().defaultActivation, l = paths.length[i], v = paths.speed[i];
    double fiber = mm.params().defaultFiberLength;
    // OpenSim's equilibrateMuscles skips the muscles that apply no force.
    if (equilibrate && mi.appliesForce) {
      const double e = mm.equilibriumFiberLength(l, v, a);
      if (std::isfinite(e)) {
        fiber = e;
      } else {
        char buf[240];
        std::snprintf(buf, sizeof buf,
                      "t = %.6f s: muscle '%s' could not be put in equilibrium (length %.6g m); its fiber is at "
                      "default_fiber_length %.6g m, as OpenSim leaves it",
                      time, mi.name.c_str(), l, fiber);
        warnings.push_back(buf);
      }
    }
    out[i] = mm.fiberState(l, v, a, fiber);
  }
}

std::vector<Table> muscleAnalysisTables(const Model& model, const Motion& m, const std::vector<int>& muscles,
                                        const std::vector<int>& momentCoordinates, bool equilibrate,
                                        std::vector<std::string>& warnings) {
  ModelData data(model);
  PathData paths(model);
  std::vector<FiberState> states;
  const int nf = m.nframe(), nm = static_cast<int>(muscles.size()), nc = static_cast<int>(momentCoordinates.size());
  const int nfiber = static_cast<int>(std::size(kFiberColumns));
  Eigen::MatrixXd length(nf, nm);
  std::vector<Eigen::MatrixXd> fiber(nfiber, Eigen::MatrixXd(nf, nm));
  std::vector<Eigen::MatrixXd> arm(nc, Eigen::MatrixXd(nf, nm)), moment(nc, Eigen::MatrixXd(nf, nm));
  for (int f = 0; f < nf; ++f) {
    setCoordinatesAndSpeeds(model, data, m.q.row(f).transpose(), m.u.row(f).transpose());
    computeMusclePaths(model, data, paths);
    muscleFiberStates(model, paths, muscles, equilibrate, m.time[f], states, warnings);
    for (int j = 0; j < nm; ++j) {
      const int i = muscles[j];
      length(f, j) = paths.length[i];
      for (int k = 0; k < nfiber; ++k) fiber[k](f, j) = states[i].*kFiberColumns[k].member;
      // OpenSim: moment = moment arm x the muscle's actuation (its tendon force).
      for (int c = 0; c < nc; ++c) {
        arm[c](f, j) = paths.momentArm(i, momentCoordinates[c]);
        moment[c](f, j) = arm[c](f, j) * states[i].tendonForce;
      }
    }
  }
  std::vector<Table> out;
  out.push_back(muscleTable(model, muscles, m.time, length, "Length"));
  for (int k = 0; k < nfiber; ++k) out.push_back(muscleTable(model, muscles, m.time, fiber[k], kFiberColumns[k].name));
  for (int c = 0; c < nc; ++c) {
    const std::string& name = model.coordinates()[momentCoordinates[c]].name;
    out.push_back(muscleTable(model, muscles, m.time, arm[c], "MomentArm_" + name));
    out.push_back(muscleTable(model, muscles, m.time, moment[c], "Moment_" + name));
  }
  return out;
}

Eigen::MatrixXd forwardAccelerationsOverMotion(const Model& model, const Motion& m, const BoundExternalLoads* loads,
                                               bool equilibrate, std::vector<std::string>& warnings) {
  ModelData data(model);
  PathData paths(model);
  IdData id(model);
  std::vector<FiberState> states;
  std::vector<int> all(model.nmuscle());
  for (int i = 0; i < model.nmuscle(); ++i) all[i] = i;
  std::vector<BodyLoad> bl;
  Eigen::VectorXd udot;
  Eigen::MatrixXd out(m.nframe(), model.ncoord());
  for (int f = 0; f < m.nframe(); ++f) {
    setCoordinatesAndSpeeds(model, data, m.q.row(f).transpose(), m.u.row(f).transpose());
    computeMusclePaths(model, data, paths);
    muscleFiberStates(model, paths, all, equilibrate, m.time[f], states, warnings);
    // A path's tension F does the power -F dL/dt: mobility forces -F dL/du.
    id.mobilityForces = 0;
    for (int i = 0; i < model.nmuscle(); ++i)
      if (model.muscles()[i].appliesForce)
        for (int u = 0; u < model.nu(); ++u) id.mobilityForces[u] -= states[i].tendonForce * paths.dLdu(i, u);
    if (loads) sampleBodyLoads(model, data, *loads, m.time[f], bl);
    forwardDynamics(model, data, id, bl, udot);
    out.row(f) = udot.transpose();
  }
  return out;
}

}  // namespace gaitapp
