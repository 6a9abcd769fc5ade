#include "core/muscle/path_wrapping.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "core/common/error.h"
#include "core/common/simtk_eigen.h"

namespace gaitapp {

namespace {

constexpr int kMaxWraps = 32;
// OpenSim stops iterating several wraps when the path length changes by less than this (m).
constexpr double kWrapIterationTolerance = 0.0005;

bool pointActive(const Model& model, const CompiledPathPoint& p, const SimTK::Vector& Q) {
  if (p.kind != PathPointKind::Conditional) return true;
  const double qc = Q[model.coordinates()[p.coordinate].qIndex];
  return !(qc < p.rangeMin || qc > p.rangeMax);
}

Eigen::Vector3d pointInGround(const Model& model, const CompiledPathPoint& p, const SimTK::Vector& Q,
                              const SimTK::Transform& X_GB) {
  Eigen::Vector3d loc = p.location;
  if (p.kind == PathPointKind::Moving) {
    Eigen::Vector3d sF;
    for (int i = 0; i < 3; ++i) {
      const int c = p.functionCoordinates[i];
      sF[i] = p.functions[i]->value(c >= 0 ? Q[model.coordinates()[c].qIndex] : 0.0);
    }
    loc = p.p_BF + p.R_BF * sF;
  }
  return toEigen(X_GB.p()) + toEigen(X_GB.R()) * loc;
}

void insertNode(PathNodes& nodes, int at, const Eigen::Vector3d& p, int body, int wrap, int side, double arc) {
  GAITAPP_DEMAND(nodes.n < nodes.capacity(), "path node capacity exceeded");
  for (int k = nodes.n; k > at; --k) {
    nodes.p.col(k) = nodes.p.col(k - 1);
    nodes.body[k] = nodes.body[k - 1];
    nodes.point[k] = nodes.point[k - 1];
    nodes.wrap[k] = nodes.wrap[k - 1];
    nodes.arc[k] = nodes.arc[k - 1];
  }
  nodes.p.col(at) = p;
  nodes.body[at] = body;
  nodes.point[at] = -side;
  nodes.wrap[at] = wrap;
  nodes.arc[at] = arc;
  ++nodes.n;
}

// Removes the two tangent points of PathWrap w, if present.
void removeWrap(PathNodes& nodes, int w) {
  int at = 0;
  while (at < nodes.n && nodes.wrap[at] != w) ++at;
  if (at == nodes.n) return;
  for (int k = at; k + 2 < nodes.n; ++k) {
    nodes.p.col(k) = nodes.p.col(k + 2);
    nodes.body[k] = nodes.body[k + 2];
    nodes.point[k] = nodes.point[k + 2];
    nodes.wrap[k] = nodes.wrap[k + 2];
    nodes.arc[k] = nodes.arc[k + 2];
  }
  nodes.n -= 2;
}

// The ground position OpenSim measures node k with. OpenSim caches a point's ground location
// the first time it is asked in an evaluation (Point::getLocationInGround), and a tangent
// point that a later iteration moves keeps that first location for every distance (its new
// location in its body is still used to wrap the other surfaces). docs/wrapping.md.
Eigen::Vector3d measured(PathNodes& nodes, int k) {
  if (nodes.point[k] >= 0) return nodes.p.col(k);
  const int slot = 2 * nodes.wrap[k] + (-nodes.point[k] - 1);
  if (!nodes.isCached[slot]) {
    nodes.cached.col(slot) = nodes.p.col(k);
    nodes.isCached[slot] = 1;
  }
  return nodes.cached.col(slot);
}

double pathLength(const MuscleInfo& mi, PathNodes& nodes) {
  double L = 0;
  Eigen::Vector3d prev = nodes.n > 0 ? measured(nodes, 0) : Eigen::Vector3d::Zero();
  for (int k = 1; k < nodes.n; ++k) {
    const Eigen::Vector3d cur = measured(nodes, k);
    L += nodes.onSurface(mi, k) ? nodes.arc[k] : (cur - prev).norm();
    prev = cur;
  }
  return L;
}

// Wrap object frame W in ground.
struct WrapFrame {
  Eigen::Matrix3d R_GW;
  Eigen::Vector3d o_GB;
  Eigen::Matrix3d R_GB;
  const CompiledWrapObject* obj;
  Eigen::Vector3d toW(const Eigen::Vector3d& pG) const {
    const Eigen::Vector3d pB = R_GB.transpose() * (pG - o_GB);
    return obj->R_BW.transpose() * (pB - obj->p_BW);
  }
  Eigen::Vector3d toG(const Eigen::Vector3d& pW) const {
    const Eigen::Vector3d pB = obj->p_BW + obj->R_BW * pW;
    return o_GB + R_GB * pB;
  }
};

WrapFrame wrapFrame(const Model& model, int object, const std::vector<SimTK::Transform>& X_GB) {
  WrapFrame f;
  f.obj = &model.wrapObjects()[object];
  const SimTK::Transform& X = X_GB[f.obj->body];
  f.R_GB = toEigen(X.R());
  f.o_GB = toEigen(X.p());
  f.R_GW = f.R_GB * f.obj->R_BW;
  return f;
}

SurfaceWrap wrapSegment(const CompiledWrapObject& obj, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                        bool singleWrap) {
  WrapSurface s{obj.radius, obj.length, obj.wrapAxis, obj.wrapSign};
  if (obj.kind == WrapKind::Sphere) return wrapSphere(s, p1, p2);
  return wrapCylinder(s, p1, p2, singleWrap);
}

// OpenSim's GeometryPath::applyWrapObjects over the nodes (which hold the active points).
void applyWraps(const Model& model, const MuscleInfo& mi, const SimTK::Vector& Q,
                const std::vector<SimTK::Transform>& X_GB, PathNodes& nodes) {
  const int nw = static_cast<int>(mi.wraps.size());
  GAITAPP_DEMAND(nw <= kMaxWraps, "too many PathWraps on one path");
  int order[kMaxWraps], result[kMaxWraps];
  for (int i = 0; i < nw; ++i) order[i] = i;
  const int maxIterations = nw < 2 ? 1 : 8;
  double lastLength = std::numeric_limits<double>::infinity();
  for (int kk = 0; kk < maxIterations; ++kk) {
    for (int i = 0; i < nw; ++i) {
      result[i] = 0;
      const int wi = order[i];
      const CompiledPathWrap& pw = mi.wraps[wi];
      const CompiledWrapObject& obj = model.wrapObjects()[pw.object];
      removeWrap(nodes, wi);
      if (!obj.active) continue;
      // First and last active path points of the PathWrap's range, as nodes.
      int jfwd = pw.rangeStart, jrev = pw.rangeEnd;
      while (jfwd <= pw.rangeEnd && !pointActive(model, mi.path[jfwd], Q)) ++jfwd;
      if (jfwd > pw.rangeEnd) return;
      while (jrev >= pw.rangeStart && !pointActive(model, mi.path[jrev], Q)) --jrev;
      if (jrev < pw.rangeStart) return;
      int start = -1, end = -1;
      for (int k = 0; k < nodes.n; ++k) {
        if (nodes.point[k] == jfwd) start = k;
        if (nodes.point[k] == jrev) end = k;
      }
      if (start < 0 || end < 0) return;
      // Each segment of the range may wrap; a crossing segment must, otherwise the one whose
      // length grows least.
      const WrapFrame F = wrapFrame(model, pw.object, X_GB);
      bool have = false;
      SurfaceWrap best;
      int bestEnd = -1;
      double minChange = std::numeric_limits<double>::infinity();
      for (int a = start; a < end; ++a) {
        const int b = a + 1;
        if (nodes.wrap[a] >= 0 && nodes.wrap[b] >= 0 &&
            mi.wraps[nodes.wrap[a]].object == mi.wraps[nodes.wrap[b]].object)
          continue;
        const SurfaceWrap w = wrapSegment(obj, F.toW(nodes.p.col(a)), F.toW(nodes.p.col(b)), nw == 1);
        result[i] = static_cast<int>(w.status);
        if (!w.wraps) continue;
        if (w.status == WrapStatus::Mandatory) {
          have = true;
          best = w;
          bestEnd = b;
          break;
        }
        const Eigen::Vector3d pa = measured(nodes, a), pb = measured(nodes, b);
        const double change =
            (pa - F.toG(w.r1)).norm() + w.length + (pb - F.toG(w.r2)).norm() - (pa - pb).norm();
        if (change < minChange) {
          have = true;
          best = w;
          bestEnd = b;
          minChange = change;
        }
      }
      if (have) {
        insertNode(nodes, bestEnd, F.toG(best.r1), obj.body, wi, 1, 0.0);
        insertNode(nodes, bestEnd + 1, F.toG(best.r2), obj.body, wi, 2, best.length);
        nodes.surface[wi] = best;
      }
    }
    const double length = pathLength(mi, nodes);
    if (std::abs(length - lastLength) < kWrapIterationTolerance) break;
    lastLength = length;
    // First wrap missed and the second had a point inside: swap them and try again.
    if (kk == 0 && nw > 1 && result[0] == static_cast<int>(WrapStatus::NoWrap) &&
        result[1] == static_cast<int>(WrapStatus::InsideRadius)) {
      order[0] = 1;
      order[1] = 0;
      removeWrap(nodes, 0);
    }
  }
}

}  // namespace

PathNodes::PathNodes(int capacity) { resize(capacity); }

void PathNodes::resize(int capacity) {
  p.resize(3, capacity);
  pL.resize(3, capacity);
  body.resize(capacity);
  point.resize(capacity);
  wrap.resize(capacity);
  arc.resize(capacity);
  n = 0;
}

bool PathNodes::onSurface(const MuscleInfo& mi, int k) const {
  return k > 0 && wrap[k] >= 0 && wrap[k - 1] >= 0 && mi.wraps[wrap[k]].object == mi.wraps[wrap[k - 1]].object;
}

int pathNodeCapacity(const MuscleInfo& mi) { return static_cast<int>(mi.path.size() + 2 * mi.wraps.size()); }

void buildPathNodes(const Model& model, const MuscleInfo& mi, const SimTK::State& s,
                    const std::vector<SimTK::Transform>& X_GB, PathNodes& nodes) {
  if (nodes.capacity() < pathNodeCapacity(mi)) nodes.resize(pathNodeCapacity(mi));
  if (nodes.surface.size() < mi.wraps.size()) nodes.surface.resize(mi.wraps.size());
  if (nodes.isCached.size() < 2 * mi.wraps.size()) {
    nodes.isCached.resize(2 * mi.wraps.size());
    nodes.cached.resize(3, static_cast<Eigen::Index>(2 * mi.wraps.size()));
  }
  std::fill(nodes.isCached.begin(), nodes.isCached.end(), 0);
  const SimTK::Vector& Q = s.getQ();
  nodes.n = 0;
  for (int k = 0; k < static_cast<int>(mi.path.size()); ++k) {
    const CompiledPathPoint& p = mi.path[k];
    if (!pointActive(model, p, Q)) continue;
    nodes.p.col(nodes.n) = pointInGround(model, p, Q, X_GB[p.body]);
    nodes.body[nodes.n] = p.body;
    nodes.point[nodes.n] = k;
    nodes.wrap[nodes.n] = -1;
    nodes.arc[nodes.n] = 0;
    ++nodes.n;
  }
  if (!mi.wraps.empty()) applyWraps(model, mi, Q, X_GB, nodes);
  for (int k = 0; k < nodes.n; ++k) nodes.pL.col(k) = measured(nodes, k);
}

int samplePathNodes(const Model& model, const MuscleInfo& mi, const std::vector<SimTK::Transform>& X_GB,
                    const PathNodes& nodes, double step, Eigen::Matrix<double, 3, Eigen::Dynamic>& out) {
  // Count first, then fill.
  auto samplesOf = [&](int k) {
    return nodes.onSurface(mi, k) ? std::max(1, static_cast<int>(std::abs(nodes.arc[k]) / step)) : 1;
  };
  int total = nodes.n > 0 ? 1 : 0;
  for (int k = 1; k < nodes.n; ++k) total += samplesOf(k);
  if (out.cols() < total) out.resize(3, total);
  int m = 0;
  for (int k = 0; k < nodes.n; ++k) {
    if (k > 0 && nodes.onSurface(mi, k)) {
      const int w = nodes.wrap[k];
      const CompiledPathWrap& pw = mi.wraps[w];
      const WrapFrame F = wrapFrame(model, pw.object, X_GB);
      const SurfaceWrap& sw = nodes.surface[w];
      const int ns = samplesOf(k);
      for (int j = 1; j < ns; ++j) {
        const double t = static_cast<double>(j) / ns;
        Eigen::Vector3d pW;
        if (model.wrapObjects()[pw.object].kind == WrapKind::Sphere) {
          // Slerp on the great circle from r1 to r2 (the short or the long way, as the arc's sign).
          const Eigen::Vector3d a = sw.r1.normalized(), b = sw.r2.normalized();
          Eigen::Vector3d axis = a.cross(b);
          axis = axis.norm() > 1e-12 ? axis.normalized() : a.unitOrthogonal();
          const double ang = t * sw.theta;
          pW = sw.r1.norm() * (a * std::cos(ang) + axis.cross(a) * std::sin(ang));
        } else {
          pW = cylinderWrapPoint(sw, t);
        }
        out.col(m++) = F.toG(pW);
      }
    }
    out.col(m++) = nodes.p.col(k);
  }
  return m;
}

}  // namespace gaitapp
