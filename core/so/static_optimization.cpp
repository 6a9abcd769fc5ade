#include "core/so/static_optimization.h"

#include <cmath>
#include <sstream>

namespace gaitapp {

std::string SoIssue::describe() const {
  std::ostringstream os;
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
  frame_.activation.resize(nm);
  frame_.muscleForce.resize(nm);
  frame_.control.resize(na);
  frame_.actuatorForce.resize(na);
}

const SoFrame& StaticOptimizer::solveFrame(double time, const Eigen::VectorXd& udot, const std::vector<BodyLoad>& loads) {
  const int nm = model_.nmuscle(), na = static_cast<int>(actuators_.size());
  // Geometry, muscle force capacity, actuator moment arms and the torques to supply.
  computeMusclePaths(model_, data_, paths_);
  for (int m = 0; m < nm; ++m) {
    const MuscleInfo& mi = model_.muscles()[m];
    if (!mi.appliesForce) {
      fopt_[m] = passive_[m] = 0;
      continue;
    }
    RigidTendonForce f = mi.model->rigidTendonForce(paths_.length[m], paths_.speed[m]);
    const double k = options_.muscleForceScale.empty() ? 1.0 : options_.muscleForceScale[m];
    fopt_[m] = k * f.activeMax;
    passive_[m] = options_.includePassive ? k * f.passive : 0.0;
  }
  actuatorMomentArms(model_, data_, actuators_, actData_, G_);
  inverseDynamics(model_, data_, id_, udot, loads, frame_.tau);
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
  w_.setOnes();
  c_.setZero();
  qp_.solve(w_, c_, A_, b_, lb_, ub_, x_);
  if (p != 2.0) {
    for (int it = 0; it < options_.maxReweightIterations && qp_.status().converged(); ++it) {
      Eigen::VectorXd prev = x_;
      for (int i = 0; i < w_.size(); ++i) w_[i] = 0.5 * p * std::pow(std::max(std::abs(x_[i]), 1e-6), p - 2);
      qp_.solve(w_, c_, A_, b_, lb_, ub_, x_);
      if ((x_ - prev).cwiseAbs().maxCoeff() < 1e-10) break;
    }
  }
  frame_.status = qp_.status();
  frame_.time = time;
  for (int m = 0; m < nm; ++m) {
    frame_.activation[m] = x_[m];
    frame_.muscleForce[m] = passive_[m] + x_[m] * fopt_[m];
  }
  for (int k = 0; k < na; ++k) {
    frame_.control[k] = x_[nm + k];
    frame_.actuatorForce[k] = x_[nm + k] * actuators_[k].spec.optimalForce;
  }
  return frame_;
}

void StaticOptimizer::resetWarmStart() {
  qp_.resetWarmStart();
  x_ = x0_;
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
  std::vector<BodyLoad> bl;
  for (int f = 0; f < motion.nframe(); ++f) {
    setCoordinatesAndSpeeds(model, so.data(), motion.q.row(f).transpose(), motion.u.row(f).transpose());
    if (loads) sampleBodyLoads(model, so.data(), *loads, motion.time[f], bl);
    const SoFrame& fr = so.solveFrame(motion.time[f], motion.udot.row(f).transpose(), bl);
    r.activation.row(f) << fr.activation.transpose(), fr.control.transpose();
    r.force.row(f) << fr.muscleForce.transpose(), fr.actuatorForce.transpose();
    r.tau.row(f) = fr.tau.transpose();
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
