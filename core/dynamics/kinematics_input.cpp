#include "core/dynamics/kinematics_input.h"

#include <cmath>

#include "core/io/table.h"
#include "core/signal/gcv_spline.h"
#include "core/signal/lowpass.h"

namespace gaitapp {

namespace {

// Checks every column names a model coordinate; returns file column per model coordinate (-1 absent).
std::vector<int> mapColumns(const Model& model, const Table& t, const std::string& what) {
  for (const auto& l : t.labels)
    if (model.coordinateIndex(l) < 0)
      throw InputError(SourceLoc{t.source, 0, l}, what + " column '" + l + "' is not a coordinate of model '" +
                                                      model.name() + "'");
  std::vector<int> cols(model.ncoord(), -1);
  for (int c = 0; c < model.ncoord(); ++c) {
    const CoordinateInfo& ci = model.coordinates()[c];
    cols[c] = t.findColumn(ci.name);
    if (cols[c] < 0 && !ci.locked && ci.independent < 0)
      throw InputError(SourceLoc{t.source, 0, ci.name},
                       what + " file has no column for coordinate '" + ci.name + "' (only locked or coupled "
                              "coordinates may be left out)");
  }
  return cols;
}

// Radians for the rotational columns when the file is in degrees. A file that says radians
// but holds angles beyond 3 pi is almost surely in degrees: that is an error, not a guess.
void toRadians(const Model& model, Table& t, bool isCoordinates) {
  if (!t.inDegrees()) {
    if (!isCoordinates) return;
    for (int c = 0; c < t.ncol(); ++c) {
      if (model.coordinates()[model.coordinateIndex(t.labels[c])].motionType != MotionType::Rotational) continue;
      Eigen::Index r;
      double v = t.data.col(c).cwiseAbs().maxCoeff(&r);
      if (v > 3 * M_PI)
        throw InputError(SourceLoc{t.source, t.lines.empty() ? 0 : t.lines[r], t.labels[c]},
                         "rotational coordinate '" + t.labels[c] + "' reaches " + std::to_string(v) +
                             " rad but the header says inDegrees=no (is the file in degrees?)");
    }
    return;
  }
  std::vector<std::string> rot;
  for (const auto& l : t.labels)
    if (model.coordinates()[model.coordinateIndex(l)].motionType == MotionType::Rotational) rot.push_back(l);
  degreesToRadians(t, rot);
}

// Fills absent coordinates: locked at default, dependent from their coupling.
void completeFrame(const Model& model, const std::vector<int>& cols, Motion& m, int k) {
  auto q = m.q.row(k);
  auto u = m.u.row(k);
  auto a = m.udot.row(k);
  for (int c = 0; c < model.ncoord(); ++c) {
    if (cols[c] >= 0) continue;
    const CoordinateInfo& ci = model.coordinates()[c];
    if (ci.independent >= 0) {
      double x = q[ci.independent], xd = u[ci.independent], xdd = a[ci.independent];
      q[c] = ci.coupling->value(x);
      u[c] = ci.coupling->deriv1(x) * xd;
      a[c] = ci.coupling->deriv2(x) * xd * xd + ci.coupling->deriv1(x) * xdd;
    } else {
      q[c] = ci.defaultValue;
      u[c] = 0;
      a[c] = 0;
    }
  }
}

}  // namespace

Motion readKinematics(const Model& model, const KinematicsOptions& o) {
  Table coords = readStorage(o.coordinatesFile);
  requireTimeSeries(coords, 1, "coordinates");
  std::vector<int> cols = mapColumns(model, coords, "coordinates");
  if (!o.speedsFile.empty() != !o.accelerationsFile.empty())
    throw InputError("--speeds and --accelerations must be given together");
  const double t0 = coords.time[0], t1 = coords.time[coords.nrow() - 1];
  Motion m;
  for (const auto& ci : model.coordinates()) m.coordinates.push_back(ci.name);

  if (!o.speedsFile.empty()) {
    // Explicit q, u, udot: same times and columns in all three files.
    Table speeds = readStorage(o.speedsFile), accs = readStorage(o.accelerationsFile);
    requireTimeSeries(speeds, 1, "speeds");
    requireTimeSeries(accs, 1, "accelerations");
    for (Table* t : {&coords, &speeds, &accs}) {
      mapColumns(model, *t, t == &coords ? "coordinates" : t == &speeds ? "speeds" : "accelerations");
      toRadians(model, *t, t == &coords);
      if (t->nrow() != coords.nrow() || (t->time - coords.time).cwiseAbs().maxCoeff() > 1e-9)
        throw InputError(SourceLoc{t->source, 0, "time"}, "times differ from those of " + coords.source);
    }
    std::vector<int> keep;
    for (int r = 0; r < coords.nrow(); ++r)
      if (coords.time[r] >= o.startTime - 1e-12 && coords.time[r] <= o.endTime + 1e-12) keep.push_back(r);
    if (keep.empty()) throw InputError(SourceLoc{coords.source, 0, "time"}, "no frame in the requested time range");
    m.time.resize(keep.size());
    m.q.setZero(keep.size(), model.ncoord());
    m.u = m.q;
    m.udot = m.q;
    for (size_t k = 0; k < keep.size(); ++k) {
      int r = keep[k];
      m.time[k] = coords.time[r];
      for (int c = 0; c < model.ncoord(); ++c) {
        if (cols[c] < 0) continue;
        const std::string& n = model.coordinates()[c].name;
        m.q(k, c) = coords.data(r, cols[c]);
        m.u(k, c) = speeds.data(r, speeds.columnIndex(n));
        m.udot(k, c) = accs.data(r, accs.columnIndex(n));
      }
      completeFrame(model, cols, m, static_cast<int>(k));
    }
    return m;
  }

  // OpenSim's pipeline: pad + low-pass (if asked), radians, quintic spline derivatives.
  Table work = coords;
  if (o.lowpassHz > 0) work = lowpassIIRTable(padTable(coords, coords.nrow() / 2), o.lowpassHz);
  toRadians(model, work, true);
  if (work.nrow() < 6)
    throw InputError(SourceLoc{coords.source, 0, ""}, "at least 6 frames are needed to differentiate a motion");
  GcvSplineSet splines(work);
  std::vector<double> times;
  for (int r = 0; r < work.nrow(); ++r) {
    double t = work.time[r];
    if (t >= t0 - 1e-9 && t <= t1 + 1e-9 && t >= o.startTime - 1e-9 && t <= o.endTime + 1e-9) times.push_back(t);
  }
  if (times.empty()) throw InputError(SourceLoc{coords.source, 0, "time"}, "no frame in the requested time range");
  m.time = Eigen::Map<Eigen::VectorXd>(times.data(), static_cast<Eigen::Index>(times.size()));
  m.q.setZero(m.nframe(), model.ncoord());
  m.u = m.q;
  m.udot = m.q;
  Eigen::VectorXd v(work.ncol());
  for (int k = 0; k < m.nframe(); ++k) {
    for (int order = 0; order < 3; ++order) {
      splines.eval(m.time[k], order, v);
      Eigen::MatrixXd& dst = order == 0 ? m.q : order == 1 ? m.u : m.udot;
      for (int c = 0; c < model.ncoord(); ++c)
        if (cols[c] >= 0) dst(k, c) = v[work.columnIndex(model.coordinates()[c].name)];
    }
    completeFrame(model, cols, m, static_cast<int>(k));
  }
  return m;
}

}  // namespace gaitapp
