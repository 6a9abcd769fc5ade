#include "core/dynamics/contact_split.h"

#include "core/common/simtk_eigen.h"

#include <algorithm>
#include <cmath>

#include "core/common/smooth_step.h"
#include "core/kinematics/foot_trajectory.h"

namespace gaitapp {

namespace {
SimTK::Vec3 toVec3(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }

}  // namespace

GroundWrench wrenchAtCentreOfPressure(const Eigen::Vector3d& force, const Eigen::Vector3d& momentAboutOrigin,
                                      const Eigen::Vector3d& fallback, double minVertical) {
  GroundWrench w;
  w.force = force;
  if (std::abs(force.y()) > minVertical)
    w.point = Eigen::Vector3d(momentAboutOrigin.z() / force.y(), 0.0, -momentAboutOrigin.x() / force.y());
  else
    w.point = fallback;
  w.torque = momentAboutOrigin - w.point.cross(force);
  if (std::abs(force.y()) > minVertical) w.torque.x() = w.torque.z() = 0;  // zero up to rounding
  return w;
}

std::array<FootContact, 2> defaultFootContacts(const Model& model, double halfWidth) {
  std::array<FootContact, 2> out;
  const char* side[2] = {"r", "l"};
  for (int s = 0; s < 2; ++s) {
    const FootGeometry g = footGeometryFromModel(model, side[s]);
    // Lateral direction of the flat foot in the calcn frame: ground z mapped into calcn.
    const Eigen::Vector3d lat = g.R_flat.transpose() * Eigen::Vector3d::UnitZ();
    // Along the mtp line on the ground, scaled to advance 1 along ground z; in the toes frame.
    Eigen::Vector3d d(g.axis.x(), 0, g.axis.z());
    d /= d.z();
    const Eigen::Vector3d dt = g.R_toes_flat.transpose() * d;
    // The toe tip line along ground z (in the toes frame): the line the foot rolls about at the
    // end of push-off (FootTrajectory), so both tip corners stay on the ground during the roll.
    const Eigen::Vector3d latToes = g.R_toes_flat.transpose() * Eigen::Vector3d::UnitZ();
    // The forefoot pad: the ball line moved back along the flat foot, on the calcn.
    const Eigen::Vector3d dc = g.R_flat.transpose() * d;
    const Eigen::Vector3d pad = g.ball - kForefootPadLength * (g.R_flat.transpose() * Eigen::Vector3d::UnitX());
    FootContact& f = out[s];
    f.corners = {BodyPoint{g.body, g.heel - halfWidth * lat}, BodyPoint{g.body, g.heel + halfWidth * lat},
                 BodyPoint{g.toes, g.ballInToes - halfWidth * dt}, BodyPoint{g.toes, g.ballInToes + halfWidth * dt},
                 BodyPoint{g.toes, g.tip - halfWidth * latToes},   BodyPoint{g.toes, g.tip + halfWidth * latToes},
                 BodyPoint{g.body, pad - halfWidth * dc},          BodyPoint{g.body, pad + halfWidth * dc}};
    f.center = BodyPoint{g.body, 0.5 * (g.heel + g.ball)};
    f.toesCenter = BodyPoint{g.toes, 0.5 * (g.ballInToes + g.tip)};
  }
  return out;
}

ContactSplitter::ContactSplitter(const Model& model, std::array<FootContact, 2> feet, ContactSplitSettings settings)
    : model_(model),
      feet_(std::move(feet)),
      settings_(settings),
      id_(model),
      bodyForces_(model.matter().getNumBodies()),
      mobility_(model.nu()) {
  const int nf = 2 * kPerFoot;
  for (int c = 0; c < model.ncoord(); ++c)
    if (model.coordinates()[c].body == 1) pelvis_.push_back(c);  // the root body's joint
  w_.setOnes(model.ncoord());
  for (int c : pelvis_) w_[c] = settings_.pelvisWeight;
  lb_.resize(nf);
  ub_.resize(nf);
  x_.setZero(nf);
  B_.setZero(model.ncoord(), nf);
  H_.resize(nf, nf);
  g_.resize(nf);
  tau0_.resize(model.ncoord());
  // Contact unknowns in body weights keep the problem well scaled.
  forceScale_ = model.totalMass() * std::max(1.0, model.spec().gravity.norm());
}

// Primal active-set method for min 1/2 x'Hx + g'x, lb <= x <= ub (H positive definite).
bool ContactSplitter::solveBoxLeastSquares() {
  const int n = static_cast<int>(x_.size());
  x_ = x_.cwiseMax(lb_).cwiseMin(ub_);
  std::vector<int> freeIdx;
  std::vector<char> atBound(n, 0);
  for (int i = 0; i < n; ++i) atBound[i] = (lb_[i] == ub_[i]) || x_[i] == lb_[i] || x_[i] == ub_[i];
  // A bound released on a multiplier at rounding level can come back at once: the free-set
  // minimizer (H's condition number reaches 1e14 here) moves it outward, so the step is zero
  // and the method returns to the face it left, forever. Such a bound is held ("stuck") until
  // a step of nonzero length changes the face. Without this the method cycled to its iteration
  // limit on the GMED optimum (t = 0.24 s: multiplier 9.5e-7, free-set value -8.7e-5).
  std::vector<char> stuck(n, 0);
  int released = -1;
  for (int iter = 0; iter < 100; ++iter) {
    freeIdx.clear();
    for (int i = 0; i < n; ++i)
      if (!atBound[i]) freeIdx.push_back(i);
    const int nfree = static_cast<int>(freeIdx.size());
    // Minimizer over the free set with the others at their bounds.
    Eigen::VectorXd z = x_;
    if (nfree > 0) {
      Eigen::MatrixXd Hf(nfree, nfree);
      Eigen::VectorXd rhs(nfree);
      for (int a = 0; a < nfree; ++a) {
        rhs[a] = -g_[freeIdx[a]];
        for (int j = 0; j < n; ++j)
          if (atBound[j]) rhs[a] -= H_(freeIdx[a], j) * x_[j];
        for (int b = 0; b < nfree; ++b) Hf(a, b) = H_(freeIdx[a], freeIdx[b]);
      }
      Eigen::VectorXd zf = Hf.ldlt().solve(rhs);
      for (int a = 0; a < nfree; ++a) z[freeIdx[a]] = zf[a];
    }
    // Step toward z until the first bound.
    double alpha = 1;
    int hit = -1;
    for (int i : freeIdx) {
      const double d = z[i] - x_[i];
      if (d < 0 && z[i] < lb_[i]) {
        const double a = (lb_[i] - x_[i]) / d;
        if (a < alpha) alpha = a, hit = i;
      } else if (d > 0 && z[i] > ub_[i]) {
        const double a = (ub_[i] - x_[i]) / d;
        if (a < alpha) alpha = a, hit = i;
      }
    }
    bool moved = false;
    for (int i : freeIdx) {
      const double next = x_[i] + alpha * (z[i] - x_[i]);
      moved = moved || next != x_[i];
      x_[i] = next;
    }
    if (moved) std::fill(stuck.begin(), stuck.end(), 0);
    if (hit >= 0 && hit == released && alpha == 0) stuck[hit] = 1;
    released = -1;
    if (hit >= 0) {
      x_[hit] = (z[hit] < lb_[hit]) ? lb_[hit] : ub_[hit];
      atBound[hit] = 1;
      continue;
    }
    // Optimal on this face: release the bound variable whose multiplier has the wrong sign.
    Eigen::VectorXd grad = H_ * x_ + g_;
    int release = -1;
    double worst = 1e-12 * (1 + grad.cwiseAbs().maxCoeff());
    for (int i = 0; i < n; ++i) {
      if (!atBound[i] || lb_[i] == ub_[i] || stuck[i]) continue;
      const double v = (x_[i] == lb_[i]) ? -grad[i] : grad[i];  // > 0: moving inward decreases
      if (v > worst) worst = v, release = i;
    }
    if (release < 0) return true;
    atBound[release] = 0;
    released = release;
  }
  return false;
}

bool ContactSplitter::solve(ModelData& data, const Eigen::VectorXd& udot, const std::array<bool, 2>& stance,
                            Eigen::VectorXd& tau, std::array<FootLoad, 2>& loads, const DoubleSupportShare& share) {
  const int nc = model_.ncoord();
  const SimTK::SimbodyMatterSubsystem& matter = model_.matter();
  inverseDynamics(model_, data, id_, udot, {}, tau0_);
  for (int s = 0; s < 2; ++s) {
    const FootContact& f = feet_[s];
    auto ground = [&](const BodyPoint& bp) {
      const SimTK::MobilizedBody& mb = matter.getMobilizedBody(model_.bodies()[bp.body].mobod);
      return toEigen(mb.getBodyTransform(data.state) * toVec3(bp.point));
    };
    for (int k = 0; k < kCorners; ++k) cornersG_[s][k] = ground(f.corners[k]);
    // The lowest corners can push when the foot is in stance, with a bound that falls
    // smoothly to zero at contactHeight above the lowest corner.
    double lowest = 1e9;
    for (int k = 0; k < kCorners; ++k) lowest = std::min(lowest, cornersG_[s][k].y());
    const int base = s * kPerFoot;
    auto reach = [&](int k) {  // 1 on the ground .. 0 at (and above) the band's top
      const double x = (cornersG_[s][k].y() - std::max(lowest, 0.0)) / settings_.contactHeight;
      return stance[s] ? 1.0 - cubicStepClamped(x) : 0.0;
    };
    // The heel's part: 1 with a heel corner on the ground, 0 with both above the band.
    double heelDown = 0;
    for (int k = 0; k < FootContact::kHeelCorners; ++k) heelDown = std::max(heelDown, reach(k));
    heelUp_[s] = 1.0 - heelDown;
    for (int k = 0; k < kCorners; ++k) {
      // The forefoot pad lies inside the heel-ball support while the heel is down: it pushes
      // only as the heel comes up (redundant corners made the active set cycle).
      const double cap = reach(k) * (k >= FootContact::kPadCorner ? heelUp_[s] : 1.0);
      lb_[base + k] = 0;
      ub_[base + k] = cap > 0 ? settings_.cornerCapacity * cap : 0;
    }
    for (int k = kCorners; k < kPerFoot; ++k) {
      lb_[base + k] = stance[s] ? -SimTK::Infinity : 0;
      ub_[base + k] = stance[s] ? SimTK::Infinity : 0;
    }
    // Horizontal forces and the free moment act at ground level under the loaded part's
    // centre: calcn's, moving to the toes' as the heel comes up (split between the two bodies).
    centerG_[s] = ground(f.center);
    centerG_[s].y() = 0;
    toesCenterG_[s] = ground(f.toesCenter);
    toesCenterG_[s].y() = 0;
    // Columns: generalized force of each unit contact force (J^T F) on its body.
    auto column = [&](int k, int body, const Eigen::Vector3d& point, const Eigen::Vector3d& force,
                      const Eigen::Vector3d& torque) {
      const SimTK::MobilizedBody& mb = matter.getMobilizedBody(model_.bodies()[body].mobod);
      bodyForces_.setToZero();
      const SimTK::Vec3 o = mb.getBodyOriginLocation(data.state);
      bodyForces_[mb.getMobilizedBodyIndex()] =
          SimTK::SpatialVec((toVec3(point) - o) % toVec3(force) + toVec3(torque), toVec3(force));
      matter.multiplyBySystemJacobianTranspose(data.state, bodyForces_, mobility_);
      for (int c = 0; c < nc; ++c) B_(c, base + k) = forceScale_ * mobility_[model_.coordinates()[c].uIndex];
    };
    for (int k = 0; k < kCorners; ++k) {
      Eigen::Vector3d p = cornersG_[s][k];
      p.y() = std::max(p.y(), 0.0);
      column(k, f.corners[k].body, p, Eigen::Vector3d::UnitY(), Eigen::Vector3d::Zero());
    }
    // The shared unknowns: a part 1 - heelUp on calcn's centre, heelUp on the toes' centre.
    auto sharedColumn = [&](int k, const Eigen::Vector3d& force, const Eigen::Vector3d& torque) {
      const double b = heelUp_[s];
      column(k, f.toesCenter.body, toesCenterG_[s], b * force, b * torque);
      const Eigen::VectorXd toesPart = B_.col(base + k);
      column(k, f.center.body, centerG_[s], (1 - b) * force, (1 - b) * torque);
      B_.col(base + k) += toesPart;
    };
    sharedColumn(kCorners, Eigen::Vector3d::UnitX(), Eigen::Vector3d::Zero());
    sharedColumn(kCorners + 1, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero());
    sharedColumn(kCorners + 2, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY());
  }
  H_.noalias() = B_.transpose() * w_.asDiagonal() * B_;
  H_.diagonal().array() += settings_.forceRegularization;
  // Double support: the leading foot carries `share` of the total, row r'f = (1 - S) F_lead -
  // S F_trail = 0 for the vertical and both horizontal forces, weighted (docs/gait_pipeline.md).
  if (share.lead >= 0 && stance[0] && stance[1]) {
    const int lead = share.lead, trail = 1 - lead;
    const double S = share.share;
    Eigen::VectorXd r = Eigen::VectorXd::Zero(2 * kPerFoot);
    for (int row = 0; row < 3; ++row) {
      r.setZero();
      if (row == 0) {
        for (int k = 0; k < kCorners; ++k) r[lead * kPerFoot + k] = 1 - S, r[trail * kPerFoot + k] = -S;
      } else {
        r[lead * kPerFoot + kCorners + row - 1] = 1 - S;
        r[trail * kPerFoot + kCorners + row - 1] = -S;
      }
      H_.noalias() += settings_.shareWeight * r * r.transpose();
    }
  }
  g_.noalias() = -(B_.transpose() * (w_.asDiagonal() * tau0_));
  const bool ok = solveBoxLeastSquares();
  tau = tau0_ - B_ * x_;
  x_ *= forceScale_;
  // Foot loads and the equivalent body loads. The horizontal forces act at the loaded part's
  // centre, not at the COP: stated at the COP their moment about the vertical joins the free
  // moment (the ExternalLoads form OpenSim applies, a force at the COP plus a vertical torque).
  bodyLoads_.clear();
  const double minVertical = 1e-6 * forceScale_;
  for (int s = 0; s < 2; ++s) {
    const int base = s * kPerFoot;
    const size_t first = bodyLoads_.size();
    if (stance[s]) {
      for (int k = 0; k < kCorners; ++k)
        if (x_[base + k] > 0) {
          Eigen::Vector3d p = cornersG_[s][k];
          p.y() = std::max(p.y(), 0.0);
          bodyLoads_.push_back(BodyLoad{feet_[s].corners[k].body, Eigen::Vector3d(0, x_[base + k], 0), p, Eigen::Vector3d::Zero()});
        }
      const Eigen::Vector3d Fh(x_[base + kCorners], 0, x_[base + kCorners + 1]);
      const Eigen::Vector3d Mv(0, x_[base + kCorners + 2], 0);
      const double b = heelUp_[s];
      if (b < 1) bodyLoads_.push_back(BodyLoad{feet_[s].center.body, (1 - b) * Fh, centerG_[s], (1 - b) * Mv});
      if (b > 0) bodyLoads_.push_back(BodyLoad{feet_[s].toesCenter.body, b * Fh, toesCenterG_[s], b * Mv});
    }
    // Force and moment about the ground origin: the whole foot, and by body (calcn, toes).
    Eigen::Vector3d F = Eigen::Vector3d::Zero(), M = Eigen::Vector3d::Zero();
    std::array<Eigen::Vector3d, 2> Fb = {F, F}, Mb = {F, F};
    const int calcn = feet_[s].center.body;
    for (size_t i = first; i < bodyLoads_.size(); ++i) {
      const BodyLoad& b = bodyLoads_[i];
      const Eigen::Vector3d m = b.point.cross(b.force) + b.torque;
      const int part = b.body == calcn ? 0 : 1;
      F += b.force;
      M += m;
      Fb[part] += b.force;
      Mb[part] += m;
    }
    FootLoad& l = loads[s];
    Eigen::Vector3d centre = heelUp_[s] > 0.5 ? toesCenterG_[s] : centerG_[s];
    const GroundWrench whole = wrenchAtCentreOfPressure(F, M, centre, minVertical);
    l.force = F;
    l.loaded = F.y() > minVertical;
    l.cop = l.loaded ? whole.point : Eigen::Vector3d::Zero();
    l.freeMoment = l.loaded ? whole.torque.y() : 0.0;
    for (int part = 0; part < 2; ++part) l.bodies[part] = wrenchAtCentreOfPressure(Fb[part], Mb[part], centre, minVertical);
  }
  x_ /= forceScale_;  // back to the solver's units (warm start)
  return ok;
}

}  // namespace gaitapp
