#include "core/gait/gait_metrics.h"

#include <algorithm>
#include <cmath>

#include "core/common/error.h"
#include "core/io/table.h"

namespace gaitapp {

namespace {

constexpr double kDeg = 180.0 / M_PI;
const char* const kSide[2] = {"r", "l"};

// Index of name in names, or -1.
int indexOf(const std::vector<std::string>& names, const std::string& name) {
  auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

// Smallest and largest of column col over [a, b]: the samples inside and the interpolated ends.
std::pair<double, double> extremaOver(const Eigen::VectorXd& t, const Eigen::MatrixXd& y, int col, double a, double b) {
  double lo = interpolateAt(t, y, col, a), hi = lo;
  const double vb = interpolateAt(t, y, col, b);
  lo = std::min(lo, vb), hi = std::max(hi, vb);
  for (int i = 0; i < t.size(); ++i)
    if (t[i] > a && t[i] < b) lo = std::min(lo, y(i, col)), hi = std::max(hi, y(i, col));
  return {lo, hi};
}

// The first time in `times` after `after` (+inf if none).
double firstAfter(const std::vector<double>& times, double after) {
  for (double x : times)
    if (x > after) return x;
  return INFINITY;
}

// A leg's step: its heel strike at or after the cycle start (else the last one before) with
// the toe off and heel strike that follow it inside the record.
bool legStep(const GaitEvents& e, int side, LegEvents& out) {
  const std::vector<double>& hs = e.heelStrikes[side];
  auto complete = [&](double h, LegEvents& s) {
    s.heelStrike = h;
    s.toeOff = firstAfter(e.toeOffs[side], h);
    s.nextHeelStrike = firstAfter(hs, s.toeOff);
    return std::isfinite(s.nextHeelStrike);
  };
  for (double h : hs)
    if (h >= e.cycleStart - 1e-12 && complete(h, out)) return true;
  for (auto it = hs.rbegin(); it != hs.rend(); ++it)
    if (*it < e.cycleStart && complete(*it, out)) return true;
  return false;
}

// Value at t* of the quadratic through the last three samples (linear with two).
double extrapolateEnd(const Eigen::VectorXd& t, const Eigen::MatrixXd& y, int col, double ts) {
  const int n = static_cast<int>(t.size());
  if (n < 3) return y(n - 1, col) + (y(n - 1, col) - y(n - 2, col)) * (ts - t[n - 1]) / (t[n - 1] - t[n - 2]);
  double v = 0;
  for (int i = n - 3; i < n; ++i) {
    double l = 1;
    for (int j = n - 3; j < n; ++j)
      if (j != i) l *= (ts - t[j]) / (t[i] - t[j]);
    v += l * y(i, col);
  }
  return v;
}

// SO force smoothness over the cycle (WalkMetrics::forceJump).
void measureSmoothness(const WalkRecord& r, const WalkMetricsOptions& o, WalkMetrics& m) {
  if (r.muscles.empty() || r.nframe() < 2) return;
  const bool periodic = r.period > 0;
  const double lo = periodic ? r.time[0] : m.events.cycleStart;
  const double hi = periodic ? r.time[r.nframe() - 1] : m.events.cycleEnd;
  std::vector<double> grid;
  for (int k = 0; lo + k * o.smoothnessFrame <= hi + 1e-9; ++k) grid.push_back(lo + k * o.smoothnessFrame);
  const int ng = static_cast<int>(grid.size());
  m.forceJump = 0;
  for (int mu = 0; mu < static_cast<int>(r.muscles.size()); ++mu) {
    std::vector<double> f(ng);
    for (int k = 0; k < ng; ++k) f[k] = interpolateAt(r.time, r.muscleForce, mu, grid[k]);
    // A periodic cycle: the last frame is followed by the next cycle's first.
    if (periodic) f.push_back(r.muscleForce(0, mu));
    double peak = 0;
    for (double v : f) peak = std::max(peak, std::abs(v));
    if (peak < o.smoothnessMinPeak) continue;
    for (size_t k = 0; k + 1 < f.size(); ++k) {
      const double jump = std::abs(f[k + 1] - f[k]) / peak;
      if (jump <= m.forceJump) continue;
      m.forceJump = jump;
      m.forceJumpMuscle = r.muscles[mu];
      m.forceJumpTime = grid[std::min<size_t>(k, grid.size() - 1)];
      m.forceJumpPeak = peak;
    }
  }
  const double c = m.cycleTime;
  double phase = std::fmod(m.forceJumpTime - m.events.cycleStart, c);
  if (phase < 0) phase += c;
  m.forceJumpPercent = 100 * phase / c;
}

// End minus start of the cycle per coordinate (WalkMetrics::closure).
void measureClosure(const WalkRecord& r, const WalkMetrics& m, WalkMetrics& out) {
  const int nc = static_cast<int>(r.coordinates.size());
  out.closure.assign(nc, 0.0);
  const int tx = r.coordinateIndex("pelvis_tx");
  for (int c = 0; c < nc; ++c) {
    double d;
    if (r.period > 0) {
      d = extrapolateEnd(r.time, r.q, c, r.time[0] + r.period) - r.q(0, c);
      if (c == tx) d -= r.advance;
    } else {
      // A measured cycle: its forward advance is what it is.
      d = c == tx ? 0.0
                  : interpolateAt(r.time, r.q, c, m.events.cycleEnd) - interpolateAt(r.time, r.q, c, m.events.cycleStart);
    }
    d *= r.rotational[c] ? kDeg : 1000;
    out.closure[c] = d;
    if (std::abs(d) > std::abs(out.closureWorst)) out.closureWorst = d, out.closureWorstCoordinate = r.coordinates[c];
  }
}

}  // namespace

int WalkRecord::coordinateIndex(const std::string& name) const { return indexOf(coordinates, name); }
int WalkRecord::muscleIndex(const std::string& name) const { return indexOf(muscles, name); }

double interpolateAt(const Eigen::VectorXd& t, const Eigen::MatrixXd& y, int col, double s) {
  const int n = static_cast<int>(t.size());
  if (s <= t[0]) return y(0, col);
  if (s >= t[n - 1]) return y(n - 1, col);
  const int i = static_cast<int>(std::upper_bound(t.data(), t.data() + n, s) - t.data()) - 1;
  const double w = (s - t[i]) / (t[i + 1] - t[i]);
  return (1 - w) * y(i, col) + w * y(i + 1, col);
}

std::vector<double> thresholdCrossings(const Eigen::VectorXd& t, const Eigen::VectorXd& f, double threshold,
                                       bool rising) {
  std::vector<double> out;
  for (int i = 0; i + 1 < t.size(); ++i) {
    const bool up = f[i] < threshold && f[i + 1] >= threshold;
    const bool down = f[i] >= threshold && f[i + 1] < threshold;
    if (rising ? up : down) out.push_back(t[i] + (threshold - f[i]) * (t[i + 1] - t[i]) / (f[i + 1] - f[i]));
  }
  return out;
}

WalkRecord unrollPeriodic(const WalkRecord& r, int cycles) {
  if (!(r.period > 0)) return r;
  WalkRecord u = r;
  const int n = r.nframe(), ng = static_cast<int>(r.grfTime.size());
  const int tx = r.coordinateIndex("pelvis_tx");
  auto repeat = [&](const Eigen::MatrixXd& m) {
    Eigen::MatrixXd out(m.rows() * cycles, m.cols());
    for (int k = 0; k < cycles; ++k) out.middleRows(k * m.rows(), m.rows()) = m;
    return out;
  };
  u.time.resize(n * cycles);
  u.grfTime.resize(ng * cycles);
  u.q = repeat(r.q);
  for (int k = 0; k < cycles; ++k) {
    u.time.segment(k * n, n) = r.time.array() + k * r.period;
    u.grfTime.segment(k * ng, ng) = r.grfTime.array() + k * r.period;
    if (tx >= 0) u.q.col(tx).segment(k * n, n).array() += k * r.advance;
  }
  u.grfVertical = repeat(r.grfVertical);
  if (r.angMom.size()) u.angMom = repeat(r.angMom);
  if (r.tau.size()) u.tau = repeat(r.tau);
  if (r.muscleForce.size()) u.muscleForce = repeat(r.muscleForce);
  if (r.activation.size()) u.activation = repeat(r.activation);
  u.period = 0;
  return u;
}

GaitEvents findGaitEvents(const WalkRecord& r, const WalkMetricsOptions& o) {
  GaitEvents e;
  if (r.grfTime.size() < 2 || r.grfVertical.cols() != 2)
    throw InputError("gait events: the walk has no vertical ground force per foot");
  for (int s = 0; s < 2; ++s) {
    e.heelStrikes[s] = thresholdCrossings(r.grfTime, r.grfVertical.col(s), o.contactThreshold, true);
    e.toeOffs[s] = thresholdCrossings(r.grfTime, r.grfVertical.col(s), o.contactThreshold, false);
  }
  if (e.heelStrikes[0].size() < 2)
    throw InputError("gait events: the walk has " + std::to_string(e.heelStrikes[0].size()) +
                     " right heel strikes (vertical force rising through " + formatDouble(o.contactThreshold) +
                     " N); a cycle needs 2");
  e.cycleStart = e.heelStrikes[0][0];
  e.cycleEnd = e.heelStrikes[0][1];
  for (int s = 0; s < 2; ++s)
    if (!legStep(e, s, e.legs[s]))
      throw InputError(std::string("gait events: no complete ") + (s ? "left" : "right") +
                       " step (heel strike, toe off, heel strike) in the walk");
  return e;
}

WalkMetrics measureWalk(const WalkRecord& record, const WalkMetricsOptions& o) {
  const WalkRecord u = unrollPeriodic(record, 3);
  WalkMetrics m;
  m.events = findGaitEvents(u, o);
  const GaitEvents& e = m.events;
  m.cycleTime = e.cycleEnd - e.cycleStart;
  m.cadence = 120.0 / m.cycleTime;
  if (int tx = u.coordinateIndex("pelvis_tx"); tx >= 0)
    m.speed = (interpolateAt(u.time, u.q, tx, e.cycleEnd) - interpolateAt(u.time, u.q, tx, e.cycleStart)) / m.cycleTime -
              u.groundSpeed;
  m.strideLength = m.speed * m.cycleTime;
  m.stepLength = 0.5 * m.strideLength;
  for (int s = 0; s < 2; ++s) {
    const LegEvents& l = e.legs[s];
    m.stanceFraction[s] = (l.toeOff - l.heelStrike) / (l.nextHeelStrike - l.heelStrike);
    if (int k = u.coordinateIndex(std::string("knee_angle_") + kSide[s]); k >= 0) {
      // Flexion is sign x the knee angle (gait2392: the negative angle).
      const double sg = u.kneeFlexionSign;
      const auto stance = extremaOver(u.time, u.q, k, l.heelStrike, l.toeOff);
      const auto swing = extremaOver(u.time, u.q, k, l.toeOff, l.nextHeelStrike);
      m.kneeFlexionAtHeelStrike[s] = sg * interpolateAt(u.time, u.q, k, l.heelStrike) * kDeg;
      m.kneeFlexionStanceMin[s] = sg * (sg < 0 ? stance.second : stance.first) * kDeg;
      m.kneeFlexionSwingPeak[s] = sg * (sg < 0 ? swing.first : swing.second) * kDeg;
    }
    if (int h = u.coordinateIndex(std::string("hip_flexion_") + kSide[s]); h >= 0 && u.tau.size() && u.mass > 0) {
      const double end = l.toeOff + o.earlySwingFraction * (l.nextHeelStrike - l.toeOff);
      m.earlySwingHipFlexionMoment[s] = std::max(0.0, extremaOver(u.time, u.tau, h, l.toeOff, end).second) / u.mass;
    }
  }
  auto range = [&](const char* name) {
    const int c = u.coordinateIndex(name);
    if (c < 0) return 0.0;
    auto [lo, hi] = extremaOver(u.time, u.q, c, e.cycleStart, e.cycleEnd);
    return (hi - lo) * (u.rotational[c] ? kDeg : 1.0);
  };
  m.pelvisListRange = range("pelvis_list");
  m.pelvisTiltRange = range("pelvis_tilt");
  m.pelvisRotationRange = range("pelvis_rotation");
  if (u.angMom.rows() == u.nframe() && u.angMom.cols() == 3) {
    auto p2p = [&](int axis) {
      auto [lo, hi] = extremaOver(u.time, u.angMom, axis, e.cycleStart, e.cycleEnd);
      return hi - lo;
    };
    m.frontalAngularMomentumP2P = p2p(0);
    m.verticalAngularMomentumP2P = p2p(1);
  }
  measureSmoothness(record, o, m);
  measureClosure(record, m, m);
  return m;
}

WalkRecord walkRecordOf(const Model& model, const GaitResult& r) {
  WalkRecord w;
  w.coordinates = r.motion.coordinates;
  for (const std::string& c : w.coordinates) {
    const int i = model.coordinateIndex(c);
    w.rotational.push_back(i < 0 || model.coordinates()[i].motionType == MotionType::Rotational);
  }
  w.time = r.motion.time;
  w.q = r.motion.q;
  w.kneeFlexionSign = r.kneeFlexionSign;
  w.grfTime = r.motion.time;
  w.grfVertical.resize(r.nframe(), 2);
  for (int s = 0; s < 2; ++s)
    if (r.feet[s].force.rows() == r.nframe()) w.grfVertical.col(s) = r.feet[s].force.col(1);
    else w.grfVertical.col(s).setZero();
  w.angMom = r.angMom;
  w.tau = r.tau;
  w.muscles = r.muscleNames;
  w.muscleForce = r.muscleForce;
  w.activation = r.activation;
  w.mass = model.totalMass();
  // The period: the planned cycle, or the sampled span and one step.
  w.period = r.cycleTime > 0 ? r.cycleTime : r.motion.time[r.nframe() - 1] - r.motion.time[0] + r.dt();
  w.advance = r.speed * w.period;
  return w;
}

}  // namespace gaitapp
