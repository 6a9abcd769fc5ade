#include "core/report/gait_series.h"

#include <algorithm>
#include <cmath>

#include "core/common/error.h"

namespace gaitapp {

namespace {

std::string shape(Eigen::Index r, Eigen::Index c) { return std::to_string(r) + " x " + std::to_string(c); }

// Throws unless m is rows x cols.
void expectShape(const std::string& which, const std::string& field, const Eigen::MatrixXd& m, Eigen::Index rows,
                 Eigen::Index cols) {
  if (m.rows() != rows || m.cols() != cols)
    throw InputError("report: " + which + ": " + field + " is " + shape(m.rows(), m.cols()) + ", expected " +
                     shape(rows, cols));
  if (!m.allFinite()) throw InputError("report: " + which + ": " + field + " has a non-finite value");
}

}  // namespace

void validateGaitResult(const GaitResult& r, const std::string& which) {
  const int n = r.nframe();
  if (n < 2) throw InputError("report: " + which + ": needs >= 2 frames, got " + std::to_string(n));
  for (int i = 1; i < n; ++i)
    if (!(r.motion.time[i] > r.motion.time[i - 1]))
      throw InputError("report: " + which + ": motion time is not increasing at frame " + std::to_string(i));
  expectShape(which, "motion.q", r.motion.q, n, r.motion.ncoord());
  if (static_cast<int>(r.stance.size()) != n)
    throw InputError("report: " + which + ": stance has " + std::to_string(r.stance.size()) + " frames, expected " +
                     std::to_string(n));
  expectShape(which, "cog", r.cog, n, 3);
  expectShape(which, "zmpPlan", r.zmpPlan, n, 3);
  expectShape(which, "angMom", r.angMom, n, 3);
  expectShape(which, "thoraxTilt", r.thoraxTilt, n, 1);
  for (int s = 0; s < 2; ++s) {
    const std::string foot = s == 0 ? "feet[right]" : "feet[left]";
    expectShape(which, foot + ".force", r.feet[s].force, n, 3);
    expectShape(which, foot + ".cop", r.feet[s].cop, n, 3);
  }
  const Eigen::Index nm = static_cast<Eigen::Index>(r.muscleNames.size());
  expectShape(which, "muscleForce", r.muscleForce, n, nm);
  expectShape(which, "activation", r.activation, n, nm);
  if (r.cycleTime < 0 || r.speed < 0 || !std::isfinite(r.cycleTime) || !std::isfinite(r.speed))
    throw InputError("report: " + which + ": negative or non-finite cycleTime or speed");
}

double cyclePeriod(const GaitResult& r) {
  if (r.cycleTime > 0) return r.cycleTime;
  return r.motion.time[r.nframe() - 1] - r.motion.time[0] + r.dt();
}

int framesPerCycle(const GaitResult& r) {
  const int n = r.nframe();
  const double dt = r.dt();
  const double span = r.motion.time[n - 1] - r.motion.time[0];
  return std::abs(span - cyclePeriod(r)) < 0.5 * dt ? n - 1 : n;
}

Eigen::Vector3d cycleAdvance(const GaitResult& r) {
  if (r.speed > 0) return Eigen::Vector3d(r.speed * cyclePeriod(r), 0, 0);
  // Without a speed: where the COG is one period after frame 0.
  const int n = r.nframe();
  Eigen::Vector3d next = r.cog.row(n - 1).transpose();
  if (framesPerCycle(r) == n) next += (r.cog.row(n - 1) - r.cog.row(n - 2)).transpose();
  Eigen::Vector3d d = next - r.cog.row(0).transpose();
  d.y() = 0;
  return d;
}

std::vector<double> cyclePercent(const GaitResult& r) {
  std::vector<double> p(r.nframe());
  const double T = cyclePeriod(r);
  for (int i = 0; i < r.nframe(); ++i) p[i] = 100 * (r.motion.time[i] - r.motion.time[0]) / T;
  return p;
}

std::vector<MuscleGroup> supportLegGroups(const GaitResult& r) { return supportLegPanels(r.muscleNames); }

std::string muscleSetLabel(const std::vector<std::string>& muscles) {
  if (muscles.empty()) return "";
  std::vector<std::string> sorted = muscles;
  std::sort(sorted.begin(), sorted.end());
  for (const MuscleGroup& g : supportLegPanels(muscles)) {
    std::vector<std::string> names = g.muscles;
    std::sort(names.begin(), names.end());
    if (names == sorted) return g.label;
  }
  if (muscles.size() == 1) return muscles[0];
  return muscles[0] + " +" + std::to_string(muscles.size() - 1) + " more";
}

Eigen::VectorXd groupForce(const GaitResult& r, const std::vector<std::string>& muscles) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(r.nframe());
  int found = 0;
  for (const std::string& name : muscles) {
    const auto it = std::find(r.muscleNames.begin(), r.muscleNames.end(), name);
    if (it == r.muscleNames.end()) continue;
    f += r.muscleForce.col(it - r.muscleNames.begin());
    ++found;
  }
  if (found == 0) {
    std::string list;
    for (const std::string& m : muscles) list += (list.empty() ? "" : ", ") + m;
    throw InputError("report: none of the muscles " + list + " is in the gait result");
  }
  return f;
}

std::vector<Step> cycleSteps(const GaitResult& r) {
  const int nc = framesPerCycle(r);
  const Eigen::Vector3d advance = cycleAdvance(r);
  std::vector<Step> steps;
  for (int s = 0; s < 2; ++s) {
    // Contiguous stance runs [begin, end) within one cycle.
    std::vector<std::pair<int, int>> runs;
    for (int i = 0; i < nc;) {
      if (!r.stance[i][s]) {
        ++i;
        continue;
      }
      int j = i;
      while (j < nc && r.stance[j][s]) ++j;
      runs.push_back({i, j});
      i = j;
    }
    if (runs.empty()) continue;
    // A stance over the cycle end: the first run belongs to the last one, one stride later.
    const bool wraps = runs.size() > 1 && runs.front().first == 0 && runs.back().second == nc;
    for (size_t k = wraps ? 1 : 0; k < runs.size(); ++k) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      int count = 0;
      for (int i = runs[k].first; i < runs[k].second; ++i, ++count) sum += r.feet[s].cop.row(i).transpose();
      if (wraps && k + 1 == runs.size())
        for (int i = runs[0].first; i < runs[0].second; ++i, ++count)
          sum += r.feet[s].cop.row(i).transpose() + advance;
      Step step;
      step.print.center = sum / count;
      step.print.center.y() = 0;
      step.print.right = s == 0;
      step.startFrame = runs[k].first;
      steps.push_back(step);
    }
  }
  return steps;
}

PlaybackFrame playbackAt(const GaitResult& r, double t) {
  const double T = cyclePeriod(r);
  const int nc = framesPerCycle(r);
  PlaybackFrame f;
  f.cycle = static_cast<int>(std::floor(std::max(0.0, t) / T));
  const double tau = std::max(0.0, t) - f.cycle * T;
  f.frame = static_cast<int>(std::lround(tau / r.dt()));
  if (f.frame >= nc) f.frame = 0, ++f.cycle;
  f.shift = f.cycle * cycleAdvance(r);
  f.percent = 100 * (r.motion.time[f.frame] - r.motion.time[0]) / T;
  return f;
}

GaitModelMap mapToModel(const Model& model, const GaitResult& r, const std::string& forwardCoordinate) {
  GaitModelMap map;
  map.coordinate.assign(model.ncoord(), -1);
  for (int c = 0; c < r.motion.ncoord(); ++c) {
    const int i = model.coordinateIndex(r.motion.coordinates[c]);
    if (i < 0) throw InputError("report: gait result coordinate '" + r.motion.coordinates[c] + "' is not in the model");
    map.coordinate[i] = c;
  }
  map.muscle.assign(model.nmuscle(), -1);
  for (size_t m = 0; m < r.muscleNames.size(); ++m) {
    const int i = model.muscleIndex(r.muscleNames[m]);
    if (i >= 0) map.muscle[i] = static_cast<int>(m);
  }
  map.forward = model.coordinateIndex(forwardCoordinate);
  return map;
}

void playbackState(const Model& model, const GaitResult& r, const GaitModelMap& map, const PlaybackFrame& f,
                   Eigen::VectorXd& q, Eigen::VectorXd& activation) {
  q = model.defaultCoordinates();
  for (int i = 0; i < model.ncoord(); ++i)
    if (map.coordinate[i] >= 0) q[i] = r.motion.q(f.frame, map.coordinate[i]);
  if (map.forward >= 0) q[map.forward] += f.shift.x();
  activation.setZero(model.nmuscle());
  for (int m = 0; m < model.nmuscle(); ++m)
    if (map.muscle[m] >= 0) activation[m] = std::clamp(r.activation(f.frame, map.muscle[m]), 0.0, 1.0);
}

SceneOverlay playbackOverlay(const GaitResult& r, const std::vector<Step>& steps, const PlaybackFrame& f) {
  SceneOverlay o;
  for (int s = 0; s < 2; ++s) {
    if (!r.stance[f.frame][s]) continue;
    GroundForce g;
    g.cop = r.feet[s].cop.row(f.frame).transpose() + f.shift;
    g.force = r.feet[s].force.row(f.frame).transpose();
    o.forces.push_back(g);
  }
  o.zmp = Eigen::Vector3d(r.zmpPlan.row(f.frame).transpose() + f.shift);
  // The trail: steps of the two previous strides, and this stride's steps begun so far.
  const Eigen::Vector3d advance = cycleAdvance(r);
  for (int k = f.cycle - 2; k <= f.cycle; ++k)
    for (const Step& s : steps) {
      if (k == f.cycle && s.startFrame > f.frame) continue;
      Footprint p = s.print;
      p.center += k * advance;
      o.footprints.push_back(p);
    }
  return o;
}

}  // namespace gaitapp
