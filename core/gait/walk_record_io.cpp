#include "core/gait/walk_record_io.h"

#include <algorithm>
#include <filesystem>

#include "core/common/error.h"
#include "core/dynamics/kinematics_input.h"
#include "core/gait/gait_roles.h"
#include "core/dynamics/motion_dynamics.h"
#include "core/io/external_loads.h"
#include "core/io/table.h"
#include "core/model/model_data.h"

namespace gaitapp {

namespace fs = std::filesystem;

namespace {

// Coordinates of the model and their kind, with the motion's q.
void setCoordinates(const Model& model, const Motion& m, WalkRecord& w) {
  w.coordinates = m.coordinates;
  for (const CoordinateInfo& c : model.coordinates()) w.rotational.push_back(c.motionType == MotionType::Rotational);
  w.time = m.time;
  w.q = m.q;
  w.kneeFlexionSign = kneeFlexionSignOf(model);
}

// Columns `labels` of a table sampled at the record's times (linear; the gait's files share
// their times, so this copies them).
Eigen::MatrixXd columnsAt(const Table& t, const std::vector<std::string>& labels, const Eigen::VectorXd& time) {
  std::vector<int> cols;
  for (const std::string& l : labels) cols.push_back(t.columnIndex(l));  // throws naming the file and column
  Eigen::MatrixXd out(time.size(), labels.size());
  for (size_t k = 0; k < cols.size(); ++k)
    for (int i = 0; i < time.size(); ++i) out(i, k) = interpolateAt(t.time, t.data, cols[k], time[i]);
  return out;
}

// Velocity along ground x of the ground under the stance foot: the median, over the frames of
// single support, of the stance foot's calcaneus origin velocity (about 0 overground, the
// belt's speed on a treadmill). 0 when the model has no calcn_r / calcn_l.
double stanceGroundSpeed(const Model& model, const Motion& m, const WalkRecord& w) {
  const int body[2] = {model.bodyIndex("calcn_r"), model.bodyIndex("calcn_l")};
  if (body[0] < 0 || body[1] < 0) return 0;
  ModelData data(model);
  std::vector<double> v;
  for (int f = 0; f < m.nframe(); ++f) {
    const double fr = interpolateAt(w.grfTime, w.grfVertical, 0, m.time[f]);
    const double fl = interpolateAt(w.grfTime, w.grfVertical, 1, m.time[f]);
    const int side = fr > 20 && fl <= 20 ? 0 : fl > 20 && fr <= 20 ? 1 : -1;
    if (side < 0) continue;
    setCoordinatesAndSpeeds(model, data, m.q.row(f).transpose(), m.u.row(f).transpose());
    const SimTK::MobilizedBody& b = model.matter().getMobilizedBody(model.bodies()[body[side]].mobod);
    v.push_back(b.findStationVelocityInGround(data.state, SimTK::Vec3(0))[0]);
  }
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

WalkRecord readGaitFolder(const Model& model, const std::string& folder, double period, double advance) {
  fs::path dir = fs::path(folder).lexically_normal();
  if (dir.filename().empty()) dir = dir.parent_path();
  if (!fs::is_directory(dir)) throw InputError(SourceLoc{folder, 0, ""}, "not a gait folder (no such directory)");
  auto file = [&](const char* name) { return (dir / name).string(); };
  WalkRecord w;
  KinematicsOptions k;
  k.coordinatesFile = file("motion.mot");
  setCoordinates(model, readKinematics(model, k), w);
  const Table com = readStorage(file("com.sto"));
  w.grfTime = com.time;
  w.grfVertical.resize(com.nrow(), 2);
  w.grfVertical.col(0) = com.column("grf_r_fy");
  w.grfVertical.col(1) = com.column("grf_l_fy");
  if (fs::exists(file("angular_momentum.sto")))
    w.angMom = columnsAt(readStorage(file("angular_momentum.sto")), {"L_x", "L_y", "L_z"}, w.time);
  if (fs::exists(file("joint_torques.sto"))) {
    std::vector<std::string> labels;
    for (size_t c = 0; c < w.coordinates.size(); ++c) labels.push_back(w.coordinates[c] + (w.rotational[c] ? "_moment" : "_force"));
    w.tau = columnsAt(readStorage(file("joint_torques.sto")), labels, w.time);
  }
  if (fs::exists(file("muscle_forces.sto"))) {
    const Table f = readStorage(file("muscle_forces.sto"));
    w.muscles = f.labels;
    w.muscleForce = columnsAt(f, w.muscles, w.time);
    if (fs::exists(file("activations.sto"))) w.activation = columnsAt(readStorage(file("activations.sto")), w.muscles, w.time);
  }
  w.mass = model.totalMass();
  w.period = period;
  w.advance = advance;
  return w;
}

WalkRecord readMeasuredWalk(const Model& model, const std::string& motionFile, const std::string& externalLoadsFile) {
  WalkRecord w;
  KinematicsOptions k;
  k.coordinatesFile = motionFile;
  setCoordinates(model, readKinematics(model, k), w);
  // The angular momentum from the filtered motion (as OpenSim's tools differentiate it).
  k.lowpassHz = 6;
  const Motion filtered = readKinematics(model, k);
  const Eigen::MatrixXd L = centroidalOverMotion(model, filtered).rightCols(3);
  w.angMom.resize(w.nframe(), 3);
  for (int a = 0; a < 3; ++a)
    for (int i = 0; i < w.nframe(); ++i) w.angMom(i, a) = interpolateAt(filtered.time, L, a, w.time[i]);
  const ExternalLoadsSpec loads = readExternalLoads(externalLoadsFile);
  w.grfTime = loads.data.time;
  w.grfVertical = Eigen::MatrixXd::Zero(loads.data.nrow(), 2);
  int found[2] = {0, 0};
  for (const ExternalForceSpec& f : loads.forces) {
    const std::string& b = f.appliedToBody;
    const int side = b.size() > 2 && b.compare(b.size() - 2, 2, "_r") == 0   ? 0
                     : b.size() > 2 && b.compare(b.size() - 2, 2, "_l") == 0 ? 1
                                                                             : -1;
    if (side < 0 || f.forceColumns[1] < 0) continue;
    if (f.forceExpressedInBody != "ground")
      throw InputError(f.loc, "the force on " + b + " is expressed in " + f.forceExpressedInBody +
                                  "; gait events need it in ground");
    w.grfVertical.col(side) += loads.data.data.col(f.forceColumns[1]);
    ++found[side];
  }
  if (!found[0] || !found[1])
    throw InputError(SourceLoc{externalLoadsFile, 0, "ExternalLoads"},
                     "needs a ground force on a right (_r) and a left (_l) body, found " + std::to_string(found[0]) +
                         " and " + std::to_string(found[1]));
  w.mass = model.totalMass();
  w.groundSpeed = stanceGroundSpeed(model, filtered, w);
  return w;
}

}  // namespace gaitapp
