#include "core/muscle/muscle_paths.h"

#include "core/common/simtk_eigen.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "core/model/system_jacobian.h"

namespace gaitapp {

namespace {
constexpr int kMaxPathBodies = 16;
}  // namespace

PathData::PathData(const Model& model)
    : length(Eigen::VectorXd::Zero(model.nmuscle())),
      speed(Eigen::VectorXd::Zero(model.nmuscle())),
      dLdu(Eigen::MatrixXd::Zero(model.nmuscle(), model.nu())),
      momentArm(Eigen::MatrixXd::Zero(model.nmuscle(), model.ncoord())),
      X_GB(model.nbody()) {
  int capacity = 2;
  size_t maxWraps = 0;
  for (const auto& m : model.muscles()) {
    capacity = std::max(capacity, pathNodeCapacity(m));
    maxWraps = std::max(maxWraps, m.wraps.size());
  }
  nodes.resize(capacity);
  nodes.surface.resize(maxWraps);
}

void computeMusclePaths(const Model& model, ModelData& data, PathData& out) {
  const SimTK::State& s = data.state;
  const auto& coords = model.coordinates();
  const SimTK::Vector& Q = s.getQ();
  const SimTK::Vector& U = s.getU();
  calcSystemJacobian(model, s, data.J);
  for (int b = 0; b < model.nbody(); ++b)
    out.X_GB[b] = model.matter().getMobilizedBody(model.bodies()[b].mobod).getBodyTransform(s);

  for (int m = 0; m < model.nmuscle(); ++m) {
    const MuscleInfo& mi = model.muscles()[m];
    // 1. Active points in ground, with the tangent points of the wraps inserted.
    PathNodes& nodes = out.nodes;
    buildPathNodes(model, mi, s, out.X_GB, nodes);
    const int n = nodes.n;
    const bool wraps = !mi.wraps.empty();

    // 2. Length and per-point coefficient f_k = e_{k-1} - e_k (dL = sum f_k . dp_k).
    double L = 0;
    Eigen::Vector3d ePrev = Eigen::Vector3d::Zero();
    int bodyIds[kMaxPathBodies];
    Eigen::Vector3d F[kMaxPathBodies], M[kMaxPathBodies];
    int nb = 0;
    auto rowRef = out.dLdu.row(m);
    rowRef.setZero();
    // An arc over a wrap surface adds its length and, its tangent points being fixed to the
    // surface at a stationary length (docs/wrapping.md), no direction term (e = 0).
    for (int k = 0; k < n; ++k) {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      if (k + 1 < n && nodes.onSurface(mi, k + 1)) {
        L += nodes.arc[k + 1];
      } else if (k + 1 < n) {
        Eigen::Vector3d d = nodes.pL.col(k + 1) - nodes.pL.col(k);
        double len = d.norm();
        L += len;
        // A wrapping path pulls only where it passes between bodies, as OpenSim's
        // GeometryPath::produceForces (the same sum up to the stale tangent points of several wraps).
        if (len > 1e-12 && !(wraps && nodes.body[k + 1] == nodes.body[k])) e = d / len;
      }
      Eigen::Vector3d f = ePrev - e;
      ePrev = e;
      const int body = nodes.body[k];
      if (body == 0) continue;  // ground does not move
      const SimTK::Transform& X_GB = out.X_GB[body];
      Eigen::Vector3d r = nodes.p.col(k) - toEigen(X_GB.p());
      int slot = 0;
      while (slot < nb && bodyIds[slot] != body) ++slot;
      if (slot == nb) {
        GAITAPP_DEMAND(nb < kMaxPathBodies, "path crosses too many bodies");
        bodyIds[nb] = body;
        F[nb].setZero();
        M[nb].setZero();
        ++nb;
      }
      F[slot] += f;
      M[slot] += r.cross(f);
      // Moving point: its location also moves with its coordinate(s) in the body frame.
      if (nodes.point[k] >= 0 && mi.path[nodes.point[k]].kind == PathPointKind::Moving) {
        const CompiledPathPoint& p = mi.path[nodes.point[k]];
        Eigen::Matrix3d R_GF = toEigen(X_GB.R()) * p.R_BF;
        for (int i = 0; i < 3; ++i) {
          int c = p.functionCoordinates[i];
          if (c < 0) continue;
          double dsdq = p.functions[i]->deriv1(Q[coords[c].qIndex]);
          rowRef(coords[c].uIndex) += f.dot(R_GF.col(i)) * dsdq;
        }
      }
    }
    out.length[m] = L;

    // 3. dL/du_j = sum_b F_b . v_bj + M_b . w_bj  (body-origin Jacobian columns). Only the
    // mobilities between the path's bodies can change its length: ancestors of all of them
    // move the whole path rigidly (their terms cancel exactly and are left at zero).
    for (int slot = 0; slot < nb; ++slot) {
      SimTK::MobilizedBodyIndex mb = model.bodies()[bodyIds[slot]].mobod;
      for (int c : mi.spannedCoordinates) {
        const int j = coords[c].uIndex;
        const SimTK::SpatialVec& Jc = data.J(mb, j);
        rowRef(j) += F[slot][0] * Jc[1][0] + F[slot][1] * Jc[1][1] + F[slot][2] * Jc[1][2] +
                     M[slot][0] * Jc[0][0] + M[slot][1] * Jc[0][1] + M[slot][2] * Jc[0][2];
      }
    }

    // 4. Speed and moment arms (coordinate order; couplings as total derivatives).
    double v = 0;
    out.momentArm.row(m).setZero();
    for (int c : mi.spannedCoordinates) {
      v += rowRef(coords[c].uIndex) * U[coords[c].uIndex];
      out.momentArm(m, c) = -rowRef(coords[c].uIndex);
    }
    out.speed[m] = v;
    for (int c = 0; c < model.ncoord(); ++c) {
      const CoordinateInfo& ci = coords[c];
      if (ci.independent < 0) continue;
      double slope = ci.coupling->deriv1(Q[coords[ci.independent].qIndex]);
      out.momentArm(m, ci.independent) += slope * out.momentArm(m, c);
    }
    for (int c = 0; c < model.ncoord(); ++c) {
      const CoordinateInfo& ci = coords[c];
      if (ci.independent < 0) continue;
      double slope = ci.coupling->deriv1(Q[coords[ci.independent].qIndex]);
      out.momentArm(m, c) = std::abs(slope) > 1e-12 ? out.momentArm(m, ci.independent) / slope : 0.0;
    }
  }
}

int activePathPoints(const Model& model, const ModelData& data, int muscle,
                     Eigen::Matrix<double, 3, Eigen::Dynamic>& points) {
  if (muscle < 0 || muscle >= model.nmuscle())
    throw InputError("activePathPoints: muscle index " + std::to_string(muscle) + " out of range, expected 0.." +
                     std::to_string(model.nmuscle() - 1));
  const MuscleInfo& mi = model.muscles()[muscle];
  std::vector<SimTK::Transform> X_GB(model.nbody());
  for (int b = 0; b < model.nbody(); ++b)
    X_GB[b] = model.matter().getMobilizedBody(model.bodies()[b].mobod).getBodyTransform(data.state);
  PathNodes nodes(pathNodeCapacity(mi));
  buildPathNodes(model, mi, data.state, X_GB, nodes);
  return samplePathNodes(model, mi, X_GB, nodes, 0.005, points);
}

}  // namespace gaitapp
