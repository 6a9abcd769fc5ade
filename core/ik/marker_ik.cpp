#include "core/ik/marker_ik.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include "core/model/model_data.h"
#include "core/model/system_jacobian.h"

namespace gaitapp {

namespace {

struct CompiledMarker {
  int column = -1;               // marker index in the trajectory
  SimTK::MobilizedBodyIndex mobod;
  SimTK::Vec3 station;           // in the body frame, m
  double weight = 0;
};

struct CompiledCoordinateTask {
  int coordinate = -1;
  double weight = 0;
  const IkCoordinateTask* task = nullptr;
};

// d q_k / d x_f for the coordinates k moved by free variable f: itself (1) and the
// coordinates coupled to it (coupling'(x_f)).
struct FreeVariable {
  int coordinate = -1;
  std::vector<int> dependents;
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
};

Eigen::Matrix3d rotationXYZ(const Eigen::Vector3d& a) {
  return (Eigen::AngleAxisd(a.x(), Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(a.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(a.z(), Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

class FrameSolver {
 public:
  FrameSolver(const Model& model, std::vector<CompiledMarker> markers, std::vector<CompiledCoordinateTask> tasks,
              const IkSettings& settings)
      : model_(model), data_(model), markers_(std::move(markers)), tasks_(std::move(tasks)), settings_(settings) {
    for (int c = 0; c < model.ncoord(); ++c) {
      const CoordinateInfo& ci = model.coordinates()[c];
      if (ci.locked || ci.independent >= 0) continue;
      FreeVariable f;
      f.coordinate = c;
      for (int k = 0; k < model.ncoord(); ++k)
        if (model.coordinates()[k].independent == c) f.dependents.push_back(k);
      if (ci.clamped) f.lower = ci.rangeMin, f.upper = ci.rangeMax;
      free_.push_back(f);
    }
    for (const JointSpec& j : model.spec().joints)
      if (j.kind == JointType::Ball || j.kind == JointType::Free) qdotIsU_ = false;
    q_ = model.defaultCoordinates();
  }

  // Solves the frame with measured positions `m` (3 nmarker, NaN = missing) at time t,
  // starting from the previous solution. Returns the number of iterations.
  int solve(const Eigen::VectorXd& m, double t) {
    // Active markers and the weight normalisation of this frame.
    double wtot = 0;
    active_.clear();
    for (size_t i = 0; i < markers_.size(); ++i) {
      const int c = markers_[i].column;
      if (markers_[i].weight > 0 && std::isfinite(m[3 * c]) && std::isfinite(m[3 * c + 1]) && std::isfinite(m[3 * c + 2])) {
        active_.push_back(static_cast<int>(i));
        wtot += markers_[i].weight;
      }
    }
    targets_.resize(tasks_.size());
    for (size_t j = 0; j < tasks_.size(); ++j) targets_[j] = tasks_[j].task->target(t);
    const int nr = 3 * static_cast<int>(active_.size()) + static_cast<int>(tasks_.size());
    const int nx = static_cast<int>(free_.size());
    if (nx == 0) return 0;
    Eigen::VectorXd x(nx), r(nr), rTrial(nr), g(nx), step(nx), xTrial(nx);
    Eigen::MatrixXd J(nr, nx), A(nx, nx);
    for (int f = 0; f < nx; ++f) x[f] = std::clamp(q_[free_[f].coordinate], free_[f].lower, free_[f].upper);
    double cost = evaluate(x, m, wtot, r, &J);
    double lambda = -1;
    Ad_.resize(nx, nx);
    for (int it = 1; it <= settings_.maxIterations; ++it) {
      g.noalias() = J.transpose() * r;
      normalMatrix(J, A);
      // Variables at a bound that the gradient pushes outward stay there.
      for (int f = 0; f < nx; ++f)
        if ((x[f] <= free_[f].lower && g[f] > 0) || (x[f] >= free_[f].upper && g[f] < 0))
          A.row(f).setZero(), A.col(f).setZero(), A(f, f) = 1, g[f] = 0;
      if (lambda < 0) lambda = 1e-12 * A.diagonal().maxCoeff();
      bool accepted = false;
      for (int tries = 0; tries < 40 && !accepted; ++tries) {
        Ad_ = A;
        Ad_.diagonal().array() += lambda;
        llt_.compute(Ad_);
        step = -llt_.solve(g);
        // Converged when the (undamped) Gauss-Newton model predicts a decrease that the cost
        // itself cannot resolve (below 1e-14 of it): a further step could be neither accepted
        // nor refused.
        if (tries == 0 && lambda <= 1e-9 * A.diagonal().maxCoeff() && -(g.dot(step) + 0.5 * step.dot(A.selfadjointView<Eigen::Lower>() * step)) <= 1e-14 * cost) {
          store(x);
          return it;
        }
        for (int f = 0; f < nx; ++f) xTrial[f] = std::clamp(x[f] + step[f], free_[f].lower, free_[f].upper);
        const double trial = evaluate(xTrial, m, wtot, rTrial, nullptr);
        if (std::isfinite(trial) && trial <= cost) {
          const double moved = (xTrial - x).cwiseAbs().maxCoeff();
          const double decrease = cost - trial;
          // The state is at xTrial and rTrial holds its residuals: only the Jacobian is new.
          x = xTrial;
          r.swap(rTrial);
          cost = trial;
          jacobianAtCurrentState(x, wtot, J);
          lambda = std::max(lambda / 3, 1e-12 * A.diagonal().maxCoeff());
          accepted = true;
          if (moved < settings_.stepTolerance || decrease <= 1e-16 * cost) {
            store(x);
            return it;
          }
        } else {
          lambda *= 4;
        }
      }
      if (!accepted) {  // no decrease along any damped step: a (bounded) stationary point
        store(x);
        return it;
      }
    }
    throw NumericalError("marker inverse kinematics", t, "coordinates",
                         "no convergence in " + std::to_string(settings_.maxIterations) + " iterations");
  }

  // A = J^T J, its lower triangle only (all that the Cholesky factorisation reads), from the
  // nonzeros: a marker moves with the variables of its body's chain to the ground only (6-13 of
  // subject01's 23), so each marker's three rows add the outer products of their few nonzero
  // columns, and a coordinate task's row its one entry. docs/ik.md, "Speed".
  void normalMatrix(const Eigen::MatrixXd& J, Eigen::MatrixXd& A) {
    const int nr = static_cast<int>(J.rows()), nx = static_cast<int>(J.cols());
    const int markerRows = 3 * static_cast<int>(active_.size());
    A.setZero();
    // J's and A's column-major storage directly, the nonzeros gathered in scratch reused per row.
    const double* jd = J.data();
    double* ad = A.data();
    auto at = [&](int r, int f) { return jd[r + static_cast<Eigen::Index>(f) * nr]; };
    nzCol_.resize(nx);
    nzVal_.resize(3 * static_cast<size_t>(nx));
    for (int r = 0; r < nr; r += r < markerRows ? 3 : 1) {
      const int rows = r < markerRows ? 3 : 1;
      int k = 0;
      for (int f = 0; f < nx; ++f) {
        bool any = false;
        for (int d = 0; d < rows; ++d) any |= at(r + d, f) != 0;
        if (!any) continue;
        nzCol_[k] = f;
        for (int d = 0; d < 3; ++d) nzVal_[3 * k + d] = d < rows ? at(r + d, f) : 0.0;
        ++k;
      }
      for (int b = 0; b < k; ++b) {
        double* col = ad + static_cast<Eigen::Index>(nzCol_[b]) * nx;
        const double* vb = &nzVal_[3 * b];
        for (int a = b; a < k; ++a) {
          const double* va = &nzVal_[3 * a];
          col[nzCol_[a]] += va[0] * vb[0] + va[1] * vb[1] + va[2] * vb[2];
        }
      }
    }
  }

  const Eigen::VectorXd& q() const { return q_; }
  /// The start of the next solve (clamped to the ranges there; coupled coordinates follow).
  void startFrom(const Eigen::VectorXd& q) { q_ = q; }

  // Model marker locations (3 nmarker) and unweighted squared errors (0 if missing) of every
  // compiled marker at the current solution.
  void markerErrors(const Eigen::VectorXd& m, Eigen::VectorXd& locations, Eigen::VectorXd& e2) {
    setCoordinates(model_, data_, q_);
    e2.resize(markers_.size());
    locations.resize(3 * markers_.size());
    for (size_t i = 0; i < markers_.size(); ++i) {
      const int c = markers_[i].column;
      const SimTK::Vec3 p = model_.matter().getMobilizedBody(markers_[i].mobod).findStationLocationInGround(data_.state, markers_[i].station);
      const Eigen::Vector3d x(p[0], p[1], p[2]), obs = m.segment<3>(3 * c);
      locations.segment<3>(3 * i) = x;
      e2[i] = obs.allFinite() ? (x - obs).squaredNorm() : 0;
    }
  }

 private:
  void expand(const Eigen::VectorXd& x, Eigen::VectorXd& q) const {
    for (size_t f = 0; f < free_.size(); ++f) q[free_[f].coordinate] = x[f];
    for (int k = 0; k < model_.ncoord(); ++k) {
      const CoordinateInfo& ci = model_.coordinates()[k];
      if (ci.independent >= 0) q[k] = ci.coupling->value(q[ci.independent]);
    }
  }
  void store(const Eigen::VectorXd& x) { expand(x, q_); }

  // Residuals r (and their Jacobian J when asked) at x; returns 0.5 |r|^2.
  double evaluate(const Eigen::VectorXd& x, const Eigen::VectorXd& m, double wtot, Eigen::VectorXd& r,
                  Eigen::MatrixXd* J) {
    Eigen::VectorXd q = q_;
    expand(x, q);
    setCoordinates(model_, data_, q);
    int row = 0;
    std::vector<SimTK::Vec3>& rel = rel_;
    rel.resize(active_.size());
    for (size_t a = 0; a < active_.size(); ++a) {
      const CompiledMarker& mk = markers_[active_[a]];
      const SimTK::Transform& X = model_.matter().getMobilizedBody(mk.mobod).getBodyTransform(data_.state);
      rel[a] = X.R() * mk.station;
      const SimTK::Vec3 p = X.p() + rel[a];
      const double s = std::sqrt(mk.weight / wtot);
      for (int d = 0; d < 3; ++d) r[row + d] = s * (p[d] - m[3 * mk.column + d]);
      row += 3;
    }
    for (size_t j = 0; j < tasks_.size(); ++j)
      r[row + j] = std::sqrt(tasks_[j].weight) * (q[tasks_[j].coordinate] - targets_[j]);
    if (J) jacobian(q, wtot, rel, *J);
    return 0.5 * r.squaredNorm();
  }

  // The Jacobian at x, where the last evaluate() left the state (and rel_).
  void jacobianAtCurrentState(const Eigen::VectorXd& x, double wtot, Eigen::MatrixXd& J) {
    Eigen::VectorXd q = q_;
    expand(x, q);
    jacobian(q, wtot, rel_, J);
  }

  // nonzero_ = the (mobility, du) pairs, in mobility order, of the u that moves the system
  // like dx_f = 1 (mobilityDirection's nonzero entries; without it when q' = u).
  void mobilityTerms(const Eigen::VectorXd& q, int f, SimTK::Vector& du) {
    nonzero_.clear();
    if (qdotIsU_) {
      const FreeVariable& fv = free_[f];
      nonzero_.emplace_back(model_.coordinates()[fv.coordinate].uIndex, 1.0);
      for (int k : fv.dependents)
        nonzero_.emplace_back(model_.coordinates()[k].uIndex, model_.coordinates()[k].coupling->deriv1(q[fv.coordinate]));
      std::sort(nonzero_.begin(), nonzero_.end());
      nonzero_.erase(std::remove_if(nonzero_.begin(), nonzero_.end(), [](const auto& t) { return t.second == 0; }),
                     nonzero_.end());
      return;
    }
    mobilityDirection(q, f, du);
    for (int k = 0; k < model_.nu(); ++k)
      if (const double d = du[k]; d != 0) nonzero_.emplace_back(k, d);
  }

  // dq(state)/dx_f as a mobility-space vector (the u that moves the system like dx_f = 1).
  void mobilityDirection(const Eigen::VectorXd& q, int f, SimTK::Vector& du) {
    const FreeVariable& fv = free_[f];
    du.resize(model_.nu());
    du = 0;
    auto add = [&](int k, double factor) {
      if (qdotIsU_) {
        du[model_.coordinates()[k].uIndex] += factor;
      } else {
        SimTK::Vector qdot(model_.nq(), 0.0), u;
        qdot[model_.coordinates()[k].qIndex] = factor;
        model_.matter().multiplyByNInv(data_.state, false, qdot, u);
        du += u;
      }
    };
    add(fv.coordinate, 1.0);
    for (int k : fv.dependents) add(k, model_.coordinates()[k].coupling->deriv1(q[fv.coordinate]));
  }

  void jacobian(const Eigen::VectorXd& q, double wtot, const std::vector<SimTK::Vec3>& rel, Eigen::MatrixXd& J) {
    calcSystemJacobian(model_, data_.state, data_.J);
    J.setZero();
    // Element access of SimTK matrices and vectors is an out-of-line call (it was 80 % of the
    // IK's time when made for every marker, variable and mobility): the entries of the markers'
    // bodies are looked up once per Jacobian, and each variable's few mobilities (its own, its
    // coupled coordinates') are listed directly.
    const int nu = model_.nu();
    jrow_.assign(active_.size() * nu, nullptr);
    for (size_t a = 0; a < active_.size(); ++a) {
      const SimTK::MobilizedBodyIndex b = markers_[active_[a]].mobod;
      size_t same = a;  // an earlier marker on the same body
      for (size_t e = 0; e < a && same == a; ++e)
        if (markers_[active_[e]].mobod == b) same = e;
      for (int k = 0; k < nu; ++k) jrow_[a * nu + k] = same < a ? jrow_[same * nu + k] : &data_.J(b, k);
    }
    // Each marker's residual weight, once (it was a division and a square root per variable).
    rowScale_.resize(active_.size());
    for (size_t a = 0; a < active_.size(); ++a) rowScale_[a] = std::sqrt(markers_[active_[a]].weight / wtot);
    SimTK::Vector du;
    for (size_t f = 0; f < free_.size(); ++f) {
      mobilityTerms(q, static_cast<int>(f), du);
      for (size_t a = 0; a < active_.size(); ++a) {
        // Mobilities outside the chain from the marker's body to the ground have a zero
        // Jacobian block: skipped (adding their +-0 left v as it was), and when all of the
        // variable's are, its entries stay the zeros J was set to.
        SimTK::Vec3 v(0);
        bool moves = false;
        for (const auto& [k, d] : nonzero_) {
          const SimTK::SpatialVec& Jk = *jrow_[a * nu + k];
          if (Jk[0][0] == 0 && Jk[0][1] == 0 && Jk[0][2] == 0 && Jk[1][0] == 0 && Jk[1][1] == 0 && Jk[1][2] == 0)
            continue;
          moves = true;
          v += d * (Jk[1] + Jk[0] % rel[a]);
        }
        if (!moves) continue;
        for (int d = 0; d < 3; ++d) J(3 * a + d, f) = rowScale_[a] * v[d];
      }
      const int row0 = 3 * static_cast<int>(active_.size());
      for (size_t j = 0; j < tasks_.size(); ++j) {
        const int c = tasks_[j].coordinate;
        double dqdx = 0;
        if (c == free_[f].coordinate) dqdx = 1;
        for (int k : free_[f].dependents)
          if (k == c) dqdx = model_.coordinates()[k].coupling->deriv1(q[free_[f].coordinate]);
        J(row0 + j, f) = std::sqrt(tasks_[j].weight) * dqdx;
      }
    }
  }

  const Model& model_;
  ModelData data_;
  Eigen::MatrixXd Ad_;                            // nx x nx: damped normal matrix (lower triangle)
  Eigen::LLT<Eigen::MatrixXd> llt_;               // its factorisation
  std::vector<std::pair<int, double>> nonzero_;  // (mobility, du) of one variable (jacobian)
  std::vector<SimTK::Vec3> rel_;                  // marker stations from their body origins, ground axes
  std::vector<const SimTK::SpatialVec*> jrow_;    // J(body of active marker a, k) at [a nu + k]
  std::vector<double> rowScale_;                  // sqrt(w / W) of each active marker (jacobian)
  std::vector<int> nzCol_;                        // the nonzero columns of one row (normalMatrix)
  std::vector<double> nzVal_;                     // and their values, 3 per column (a marker's rows)
  std::vector<CompiledMarker> markers_;
  std::vector<CompiledCoordinateTask> tasks_;
  IkSettings settings_;
  std::vector<FreeVariable> free_;
  bool qdotIsU_ = true;
  Eigen::VectorXd q_;
  std::vector<int> active_;
  std::vector<double> targets_;
};

}  // namespace

IkResult solveMarkerIk(const Model& model, const MarkerTrajectories& traj, const std::vector<IkMarkerTask>& markerTasks,
                       const std::vector<IkCoordinateTask>& coordinateTasks, const IkSettings& settings) {
  IkResult out;
  // Markers in use, in the trajectory's order: those with a task and a model marker.
  std::vector<CompiledMarker> markers;
  for (int c = 0; c < traj.nmarker(); ++c) {
    const IkMarkerTask* task = nullptr;
    for (const auto& t : markerTasks)
      if (t.name == traj.names[c]) task = &t;
    if (!task) continue;
    if (task->weight < 0 || !std::isfinite(task->weight))
      throw InputError(task->loc, "marker task '" + task->name + "' has a negative or non-finite weight");
    const MarkerSpec* spec = nullptr;
    for (const auto& ms : model.spec().markers)
      if (ms.name == task->name) spec = &ms;
    if (!spec) continue;  // OpenSim ignores markers the model does not have
    const int b = spec->frame.body == "ground" ? 0 : model.bodyIndex(spec->frame.body);
    if (b < 0) throw InputError(spec->loc, "marker '" + spec->name + "' is on a missing body '" + spec->frame.body + "'");
    const Eigen::Vector3d s = spec->frame.translation + rotationXYZ(spec->frame.orientation) * spec->location;
    CompiledMarker cm;
    cm.column = c;
    cm.mobod = model.bodies()[b].mobod;
    cm.station = SimTK::Vec3(s.x(), s.y(), s.z());
    cm.weight = task->weight;
    markers.push_back(cm);
    out.markers.push_back(task->name);
  }
  std::vector<CompiledCoordinateTask> tasks;
  for (const auto& t : coordinateTasks) {
    const int c = model.coordinateIndex(t.name);
    if (c < 0) throw InputError(t.loc, "coordinate task names a coordinate '" + t.name + "' the model does not have");
    if (t.weight < 0 || !std::isfinite(t.weight))
      throw InputError(t.loc, "coordinate task '" + t.name + "' has a negative or non-finite weight");
    if (model.coordinates()[c].locked) continue;  // held at its value, as OpenSim's lockQ
    tasks.push_back({c, t.weight, &t});
  }
  if (markers.empty() && tasks.empty())
    throw InputError(SourceLoc{traj.source, 0, ""}, "no marker of the tasks is both in the model and in this file");

  const int r0 = traj.nearestRow(std::max(settings.startTime, traj.time[0]));
  const int r1 = traj.nearestRow(std::min(settings.endTime, traj.time[traj.nframe() - 1]));
  if (r1 < r0) throw InputError(SourceLoc{traj.source, 0, "time_range"}, "the time range ends before it starts");
  const int n = r1 - r0 + 1;
  out.time = traj.time.segment(r0, n);
  out.q.resize(n, model.ncoord());
  out.markerErrors.resize(n, 3);
  out.markerLocations.resize(n, 3 * static_cast<int>(markers.size()));
  out.iterations.resize(n);
  const int nm = static_cast<int>(markers.size());
  FrameSolver solver(model, std::move(markers), std::move(tasks), settings);
  Eigen::VectorXd m, e2, locations;
  for (int f = 0; f < n; ++f) {
    m = traj.xyz.row(r0 + f).transpose();
    // From the second frame on, the start is the line through the last two solutions at this
    // frame's time (a walking trial moves smoothly between frames): about 3 fewer iterations
    // per frame than the last solution alone, and the same optimum.
    if (f >= 2) {
      const double a = (out.time[f] - out.time[f - 1]) / (out.time[f - 1] - out.time[f - 2]);
      solver.startFrom(out.q.row(f - 1).transpose() + a * (out.q.row(f - 1) - out.q.row(f - 2)).transpose());
    }
    out.iterations[f] = solver.solve(m, out.time[f]);
    out.q.row(f) = solver.q().transpose();
    solver.markerErrors(m, locations, e2);
    out.markerLocations.row(f) = locations.transpose();
    const double total = e2.sum();
    out.markerErrors(f, 0) = total;
    out.markerErrors(f, 1) = nm > 0 ? std::sqrt(total / nm) : 0;
    out.markerErrors(f, 2) = nm > 0 ? std::sqrt(e2.maxCoeff()) : 0;
  }
  return out;
}

}  // namespace gaitapp
