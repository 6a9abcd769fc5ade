#include "core/so/static_optimization.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace gaitapp {

std::string SoIssue::describe() const {
  std::ostringstream os;
  if (!note.empty()) {
    os << "static optimization at t=" << time << " s: " << note;
    return os.str();
  }
  os << "static optimization at t=" << time << " s: coordinate " << coordinate << " short by " << shortfall;
  return os.str();
}

namespace {
std::vector<int> defaultRows(const Model& model) {
  std::vector<int> rows;
  for (int c = 0; c < model.ncoord(); ++c)
    if (!model.coordinates()[c].locked && model.coordinates()[c].independent < 0) rows.push_back(c);
  return rows;
}
}  // namespace

StaticOptimizer::StaticOptimizer(const Model& model, std::vector<BoundActuator> actuators, SoOptions options)
    : model_(model),
      actuators_(std::move(actuators)),
      options_(std::move(options)),
      rows_(options_.drivenCoordinates.empty() ? defaultRows(model) : options_.drivenCoordinates),
      data_(model),
      paths_(model),
      id_(model),
      actData_(model),
      qp_(model.nmuscle() + static_cast<int>(actuators_.size()), static_cast<int>(rows_.size())) {
  if (!options_.muscleForceScale.empty() && static_cast<int>(options_.muscleForceScale.size()) != model.nmuscle())
    throw InternalError("StaticOptimizer", "muscleForceScale",
                        "expected " + std::to_string(model.nmuscle()) + " values, got " +
                            std::to_string(options_.muscleForceScale.size()));
  if (!(options_.activationExponent >= 1))
    throw InputError("activation exponent must be >= 1, got " + std::to_string(options_.activationExponent));
  const int nm = model.nmuscle(), na = static_cast<int>(actuators_.size()), n = nm + na;
  const int nr = static_cast<int>(rows_.size());
  A_.resize(nr, n);
  b_.resize(nr);
  w_.resize(n);
  c_.resize(n);
  lb_.resize(n);
  ub_.resize(n);
  x_ = Eigen::VectorXd::Zero(n);
  fopt_.resize(nm);
  passive_.resize(nm);
  for (int m = 0; m < nm; ++m) {
    const HillParameters& hp = model.muscles()[m].model->params();
    lb_[m] = hp.minControl;
    ub_[m] = hp.maxControl;
    x_[m] = std::max(hp.minControl, 0.0);
  }
  for (int k = 0; k < na; ++k) {
    lb_[nm + k] = actuators_[k].spec.minControl;
    ub_[nm + k] = actuators_[k].spec.maxControl;
  }
  x0_ = x_;
  compliant_.assign(nm, 0);
  if (options_.tendon == SoTendon::Compliant)
    for (int m = 0; m < nm; ++m)
      compliant_[m] = model.muscles()[m].appliesForce && model.muscles()[m].model->hasCompliantTendon();
  force_ = Eigen::VectorXd::Zero(nm);
  slope_ = prevSlope_ = prevX_ = curvature_ = Eigen::VectorXd::Zero(nm);
  hessW_ = Eigen::VectorXd::Ones(n);
  hessC_ = Eigen::VectorXd::Zero(n);
  guess_ = Eigen::VectorXd::Constant(nm, -1.0);
  frame_.fiberLength = Eigen::VectorXd::Zero(nm);
  frame_.equilibriumResidual = Eigen::VectorXd::Zero(nm);
  frame_.activation.resize(nm);
  frame_.muscleForce.resize(nm);
  frame_.control.resize(na);
  frame_.actuatorForce.resize(na);
}

const SoFrame& StaticOptimizer::solveFrame(double time, const Eigen::VectorXd& udot, const std::vector<BodyLoad>& loads) {
  const int nm = model_.nmuscle(), na = static_cast<int>(actuators_.size());
  const bool compliantRun = options_.tendon == SoTendon::Compliant;
  // Geometry, muscle force capacity, actuator moment arms and the torques to supply.
  computeMusclePaths(model_, data_, paths_);
  for (int m = 0; m < nm; ++m) {
    const MuscleInfo& mi = model_.muscles()[m];
    frame_.equilibriumResidual[m] = 0;
    if (!mi.appliesForce) {
      fopt_[m] = passive_[m] = 0;
      frame_.fiberLength[m] = 0;
      continue;
    }
    // The rigid-tendon capacity; for a compliant muscle it is the first linearization.
    RigidTendonForce f = mi.model->rigidTendonForce(paths_.length[m], paths_.speed[m]);
    const double k = options_.muscleForceScale.empty() ? 1.0 : options_.muscleForceScale[m];
    fopt_[m] = k * f.activeMax;
    passive_[m] = (options_.includePassive || compliantRun) ? k * f.passive : 0.0;
    frame_.fiberLength[m] = f.fiberLength;
  }
  actuatorMomentArms(model_, data_, actuators_, actData_, G_);
  inverseDynamics(model_, data_, id_, udot, loads, frame_.tau);
  // Compliant tendons: F(a) is nonlinear; solve the QP linearized at the last activations
  // (first: the previous frame's) until the activations and the true torque balance settle
  // (docs/static_optimization.md).
  frame_.tendonIterations = 1;
  frame_.tendonConverged = true;
  if (std::find(compliant_.begin(), compliant_.end(), 1) == compliant_.end()) {
    solveQp(time);  // rigid tendons (with the passive force when compliant was asked for)
    for (int m = 0; m < nm; ++m) force_[m] = passive_[m] + x_[m] * fopt_[m];
  } else {
    frame_.tendonConverged = false;
    frame_.tendonIterations = 0;
    double tauScale = 1;
    for (int j : rows_) tauScale = std::max(tauScale, 1 + std::abs(frame_.tau[j]));
    evaluateCompliant();
    curvature_.setZero();
    hessW_.setOnes();
    hessC_.setZero();
    Eigen::VectorXd prev(x_.size());
    while (frame_.tendonIterations < options_.maxTendonIterations) {
      prev = x_;
      prevSlope_ = slope_;
      solveQp(time);
      ++frame_.tendonIterations;
      evaluateCompliant();
      const double step = (x_ - prev).cwiseAbs().maxCoeff();
      updateCurvature(prev);
      // A linearization can be infeasible where the true F(a) is not (a muscle near full
      // activation); the next one, about the least-squares compromise, may not be. An
      // infeasible fixed point is reported as the frame's infeasibility.
      if (!qp_.status().converged()) {
        if (step <= options_.tendonTolerance) break;
        continue;
      }
      double residual = 0;
      for (int j : rows_) {
        double g = frame_.tau[j];
        for (int m = 0; m < nm; ++m) g -= paths_.momentArm(m, j) * force_[m];
        for (int k = 0; k < na; ++k) g -= G_(j, k) * x_[nm + k];
        residual = std::max(residual, std::abs(g));
      }
      if (step <= options_.tendonTolerance && residual <= options_.tendonTolerance * tauScale) {
        frame_.tendonConverged = true;
        break;
      }
    }
  }
  frame_.status = qp_.status();
  frame_.time = time;
  for (int m = 0; m < nm; ++m) {
    frame_.activation[m] = x_[m];
    frame_.muscleForce[m] = force_[m];
  }
  for (int k = 0; k < na; ++k) {
    frame_.control[k] = x_[nm + k];
    frame_.actuatorForce[k] = x_[nm + k] * actuators_[k].spec.optimalForce;
  }
  return frame_;
}

void StaticOptimizer::solveQp(double time) {
  const int nm = model_.nmuscle(), na = static_cast<int>(actuators_.size());
  for (int i = 0; i < static_cast<int>(rows_.size()); ++i) {
    const int j = rows_[i];
    double passiveTorque = 0;
    for (int m = 0; m < nm; ++m) {
      A_(i, m) = paths_.momentArm(m, j) * fopt_[m];
      passiveTorque += paths_.momentArm(m, j) * passive_[m];
    }
    for (int k = 0; k < na; ++k) A_(i, nm + k) = G_(j, k);
    b_[i] = frame_.tau[j] - passiveTorque;
  }
  for (int i = 0; i < b_.size(); ++i)
    if (!std::isfinite(b_[i]) || !A_.row(i).allFinite())
      throw NumericalError("static optimization", time, "coordinate " + model_.coordinates()[rows_[i]].name,
                           "torque or moment arm is not finite");

  // Objective sum x^p: p = 2 is one QP; otherwise reweighted QPs w_i = (p/2) x_i^(p-2).
  const double p = options_.activationExponent;
  if (options_.tendon == SoTendon::Compliant && p == 2.0) {
    w_ = hessW_;
    c_ = hessC_;
  } else {
    w_.setOnes();
    c_.setZero();
  }
  qp_.solve(w_, c_, A_, b_, lb_, ub_, x_);
  if (p != 2.0) {
    for (int it = 0; it < options_.maxReweightIterations && qp_.status().converged(); ++it) {
      Eigen::VectorXd prev = x_;
      for (int i = 0; i < w_.size(); ++i) w_[i] = 0.5 * p * std::pow(std::max(std::abs(x_[i]), 1e-6), p - 2);
      qp_.solve(w_, c_, A_, b_, lb_, ub_, x_);
      if ((x_ - prev).cwiseAbs().maxCoeff() < 1e-10) break;
    }
  }
}

// F_m(a) ~ F_m(x_m) + dF/da (a - x_m): the QP's slope fopt_ and offset passive_; force_ = F(x_).
void StaticOptimizer::evaluateCompliant() {
  for (int m = 0; m < model_.nmuscle(); ++m) {
    if (!compliant_[m]) {
      force_[m] = passive_[m] + x_[m] * fopt_[m];  // linear: exact
      continue;
    }
    const TendonEquilibrium e =
        model_.muscles()[m].model->tendonEquilibrium(paths_.length[m], paths_.speed[m], x_[m], guess_[m]);
    const double k = options_.muscleForceScale.empty() ? 1.0 : options_.muscleForceScale[m];
    guess_[m] = e.fiberLength;
    force_[m] = k * e.force;
    fopt_[m] = k * e.dForceDa;
    slope_[m] = fopt_[m];
    passive_[m] = k * (e.force - e.dForceDa * x_[m]);
    frame_.fiberLength[m] = e.fiberLength;
    frame_.equilibriumResidual[m] = k * e.residual;
  }
}

// Newton-SQP: the Hessian of the Lagrangian 1/2 |x|^2 - lambda'(R'F(a) + G c - tau) in a_m is
// 1 - (R lambda)_m F_m''(a_m); F'' from the secant of the exact slopes of the last two
// linearizations. The QP about a^k, 1/2 H (x - a^k)^2 + a^k (x - a^k), has w = H and
// c = a^k (1 - H); its fixed point is unchanged (stationarity x = A'lambda at x = a^k).
void StaticOptimizer::updateCurvature(const Eigen::VectorXd& prevX) {
  const int nm = model_.nmuscle();
  const Eigen::VectorXd& lambda = qp_.multipliers();
  for (int m = 0; m < nm; ++m) {
    if (!compliant_[m]) continue;
    const double da = x_[m] - prevX[m];
    if (std::abs(da) > 1e-6) curvature_[m] = (slope_[m] - prevSlope_[m]) / da;
    double rl = 0;
    for (int i = 0; i < static_cast<int>(rows_.size()); ++i) rl += paths_.momentArm(m, rows_[i]) * lambda[i];
    // Kept convex and within a decade of the plain linearization.
    const double h = std::min(10.0, std::max(0.1, 1 - rl * curvature_[m]));
    hessW_[m] = h;
    hessC_[m] = x_[m] * (1 - h);
  }
}

void StaticOptimizer::resetWarmStart() {
  qp_.resetWarmStart();
  x_ = x0_;
  guess_.setConstant(-1.0);
}

Eigen::VectorXd StaticOptimizer::suppliedGeneralizedForce() const {
  Eigen::VectorXd g = paths_.momentArm.transpose() * frame_.muscleForce;
  g += G_ * frame_.control;
  return g;
}

SoResult runStaticOptimization(const Model& model, const Motion& motion, const BoundExternalLoads* loads,
                               const std::vector<BoundActuator>& actuators, const SoOptions& options) {
  StaticOptimizer so(model, actuators, options);
  const int nm = model.nmuscle(), na = static_cast<int>(actuators.size());
  SoResult r;
  for (const auto& m : model.muscles()) r.muscleNames.push_back(m.name);
  for (const auto& a : actuators) r.actuatorNames.push_back(a.spec.name);
  r.time = motion.time;
  r.activation.resize(motion.nframe(), nm + na);
  r.force.resize(motion.nframe(), nm + na);
  r.tau.resize(motion.nframe(), model.ncoord());
  r.fiberLength.resize(motion.nframe(), nm);
  r.compliantMuscles = so.compliantMuscleCount();
  std::vector<BodyLoad> bl;
  for (int f = 0; f < motion.nframe(); ++f) {
    setCoordinatesAndSpeeds(model, so.data(), motion.q.row(f).transpose(), motion.u.row(f).transpose());
    if (loads) sampleBodyLoads(model, so.data(), *loads, motion.time[f], bl);
    const SoFrame& fr = so.solveFrame(motion.time[f], motion.udot.row(f).transpose(), bl);
    r.activation.row(f) << fr.activation.transpose(), fr.control.transpose();
    r.force.row(f) << fr.muscleForce.transpose(), fr.actuatorForce.transpose();
    r.tau.row(f) = fr.tau.transpose();
    r.fiberLength.row(f) = fr.fiberLength.transpose();
    r.tendonIterations += fr.tendonIterations;
    for (int m = 0; m < nm; ++m)
      r.maxEquilibriumResidual = std::max(r.maxEquilibriumResidual,
          std::abs(fr.equilibriumResidual[m]) / model.muscles()[m].model->params().maxIsometricForce);
    if (fr.status.converged() && !fr.tendonConverged) {
      SoIssue issue;
      issue.time = motion.time[f];
      issue.note = "the compliant-tendon linearizations did not converge";
      r.issues.push_back(issue);
    }
    if (fr.status.converged()) {
      r.maxEqualityResidual = std::max(r.maxEqualityResidual, fr.status.equalityResidual);
    } else {
      // Report the worst row.
      SoIssue issue;
      issue.time = motion.time[f];
      Eigen::Index worst = 0;
      if (fr.status.shortfall.size() > 0) fr.status.shortfall.cwiseAbs().maxCoeff(&worst);
      issue.coordinate = model.coordinates()[so.rows()[worst]].name;
      issue.shortfall = fr.status.shortfall.size() > 0 ? fr.status.shortfall[worst] : fr.status.equalityResidual;
      r.issues.push_back(issue);
    }
  }
  return r;
}

}  // namespace gaitapp
