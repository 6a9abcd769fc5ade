#include "core/gait/gait_pipeline.h"

#include <chrono>
#include <cmath>

#include "core/gait/plan_targets.h"

namespace gaitapp {

namespace {

std::vector<int> resolveDriven(const Model& model, const std::vector<std::string>& names) {
  std::vector<int> out;
  for (const auto& n : names) {
    int c = model.coordinateIndex(n);
    if (c < 0) throw InputError("driven coordinate '" + n + "' is not a coordinate of model '" + model.name() + "'");
    out.push_back(c);
  }
  return out;
}

SoOptions soOptions(const GaitPipeline& p) {
  SoOptions o;
  o.drivenCoordinates = p.drivenCoordinates();
  o.includePassive = p.settings().includePassive;
  o.muscleForceScale = p.settings().muscleForceScale;
  return o;
}

}  // namespace

PipelineWorkspace::PipelineWorkspace(const GaitPipeline& p)
    : splitter(p.model(), defaultFootContacts(p.model(), p.settings().footHalfWidth), p.settings().contact),
      so(p.model(), p.reserves(), soOptions(p)) {}

GaitPipeline::GaitPipeline(const Model& model, const Planner& planner, PipelineSettings settings)
    : model_(model), planner_(planner), settings_(std::move(settings)) {
  driven_ = resolveDriven(model, settings_.drivenCoordinates);
  // A reserve on each driven coordinate: the torque the muscles cannot supply (paper's alpha).
  reserves_ = reserveActuators(model, driven_, settings_.reserveOptimalForce, 1e6);
  pelvis_ = model.bodyIndex("pelvis");
  if (pelvis_ < 0)
    throw InputError(SourceLoc{model.spec().file, 0, "BodySet"}, "model '" + model.name() +
                                                                   "' has no body 'pelvis' (the gait pipeline reports its residuals)");
  torso_ = model.bodyIndex("torso");
  if (!settings_.footMeasures) settings_.footMeasures = measureFoot(model);
  settings_.ik.sample_rate = settings_.sampleRate;
}

GaitResult GaitPipeline::evaluate(const Eigen::VectorXd& p, PipelineWorkspace& ws) const {
  const auto wall0 = std::chrono::steady_clock::now();
  // A pure function of p: nothing carries over from what the workspace did before.
  ws.so.resetWarmStart();
  ws.splitter.resetWarmStart();
  GaitResult r;
  for (const auto& pp : planner_.parameters()) r.parameterNames.push_back(pp.name);
  r.p = p;

  // 1. Plan and whole-body motion over the evaluated cycles.
  std::unique_ptr<GaitPlan> plan = planner_.plan(p);
  const double T = plan->cycleTime(), t1 = settings_.cycles * T;
  r.cycleTime = T;
  r.speed = plan->speed();
  r.stepLength = plan->stepLength();
  r.stepWidth = plan->stepWidth();
  r.stanceFraction = plan->stanceFraction();
  PlanTargets targets(model_, *plan, settings_.foot, *settings_.footMeasures, 0.0, t1);
  WholeBodyIkSettings ik = settings_.ik;
  // The run-in cycles estimate the sagittal momentum constant; the reported one keeps it fixed.
  if (settings_.adaptSagittalMomentum) {
    ik.sagittal_period = 0.5 * T;
    ik.sagittal_freeze = (settings_.cycles - 1) * T;
  }
  WholeBodyMotion wm = solveWholeBodyMotion(model_, targets, 0.0, t1, ik);

  // 2. The reported cycle: the last one, T*(cycles-1) .. T*cycles (both ends).
  std::vector<int> frames;
  const double tStart = (settings_.cycles - 1) * T;
  for (int k = 0; k < wm.nframe(); ++k)
    if (wm.time[k] >= tStart - 1e-9) frames.push_back(k);
  const int nf = static_cast<int>(frames.size()), nc = model_.ncoord(), nm = model_.nmuscle();
  const int nr = static_cast<int>(driven_.size());
  r.motion.coordinates = wm.coordinates;
  r.motion.time.resize(nf);
  r.motion.q.resize(nf, nc);
  r.motion.u.resize(nf, nc);
  r.motion.udot.resize(nf, nc);
  r.cogPlan.resize(nf, 3);
  r.cog.resize(nf, 3);
  r.zmpPlan.resize(nf, 3);
  r.angMomPlan.resize(nf, 3);
  r.angMom.resize(nf, 3);
  r.thoraxTilt.resize(nf);
  for (auto& f : r.feet) {
    f.force.setZero(nf, 3);
    f.cop.setZero(nf, 3);
    f.freeMoment.setZero(nf);
  }
  r.tau.resize(nf, nc);
  r.muscleForce.resize(nf, nm);
  r.activation.resize(nf, nm);
  r.reserve.resize(nf, nr);
  for (const auto& m : model_.muscles()) r.muscleNames.push_back(m.name);
  r.maxIsometricForce.resize(nm);
  for (int m = 0; m < nm; ++m)
    r.maxIsometricForce[m] = model_.muscles()[m].model->params().maxIsometricForce *
                             (settings_.muscleForceScale.empty() ? 1.0 : settings_.muscleForceScale[m]);
  for (int c : driven_) r.drivenCoordinates.push_back(model_.coordinates()[c].name);

  ModelData& data = ws.so.data();
  Eigen::VectorXd q, u, udot, tau;
  std::array<FootLoad, 2> loads;
  double peakL = 1e-9;
  PlanSample ps;
  std::vector<Eigen::Vector3d> stanceStart(2);
  for (int i = 0; i < nf; ++i) {
    const int k = frames[i];
    const double t = wm.time[k];
    q = wm.q.row(k).transpose();
    u = wm.u.row(k).transpose();
    udot = wm.udot.row(k).transpose();
    r.motion.time[i] = t;
    r.motion.q.row(i) = q.transpose();
    r.motion.u.row(i) = u.transpose();
    r.motion.udot.row(i) = udot.transpose();
    r.stance.push_back(wm.stance[k]);

    // Planned and achieved centroidal quantities, trunk tilt, task errors.
    plan->sample(t, ps);
    r.cogPlan.row(i) = ps.cog.transpose();
    r.zmpPlan.row(i) = ps.zmp.transpose();
    r.angMomPlan.row(i) = ps.angMom.transpose();
    peakL = std::max(peakL, std::hypot(ps.angMom.x(), ps.angMom.z()));
    // Task errors as the whole-body IK measured them at this sample.
    const TaskErrors& te = wm.errors[k];
    r.comMaxError = std::max(r.comMaxError, te.cog.norm());
    for (int s = 0; s < 2; ++s)
      // Slip of the contact body: the heel point, or the toe tip in push-off.
      if (wm.stance[k][s])
        r.stanceFootMaxSlip = std::max(r.stanceFootMaxSlip, (wm.push_off[k][s] ? te.toes_pos[s] : te.foot_pos[s]).norm());
    r.angMom.row(i) = (ps.angMom + te.ang_mom).transpose();
    r.cog.row(i) = (ps.cog + te.cog).transpose();
    setCoordinatesAndSpeeds(model_, data, q, u);
    if (torso_ >= 0) {
      const SimTK::Rotation& R = model_.matter().getMobilizedBody(model_.bodies()[torso_].mobod).getBodyRotation(data.state);
      r.thoraxTilt[i] = std::atan2(R[2][1], R[1][1]);
    } else {
      r.thoraxTilt[i] = 0;
    }

    // 3. Ground reaction split (and joint torques), then static optimization.
    if (!ws.splitter.solve(data, udot, wm.stance[k], tau, loads))
      r.warnings.push_back("ground-force split at t=" + std::to_string(t) + " s: active-set iteration limit");
    r.tau.row(i) = tau.transpose();
    for (int s = 0; s < 2; ++s) {
      r.feet[s].force.row(i) = loads[s].force.transpose();
      r.feet[s].cop.row(i) = loads[s].cop.transpose();
      r.feet[s].freeMoment[i] = loads[s].freeMoment;
    }
    for (int c = 0; c < nc; ++c) {
      if (model_.coordinates()[c].body != pelvis_) continue;
      double v = std::abs(tau[c]);
      if (model_.coordinates()[c].motionType == MotionType::Rotational)
        r.maxPelvisResidualMoment = std::max(r.maxPelvisResidualMoment, v);
      else
        r.maxPelvisResidualForce = std::max(r.maxPelvisResidualForce, v);
    }
    const SoFrame& fr = ws.so.solveFrame(t, udot, ws.splitter.bodyLoads());
    if (!fr.status.converged())
      r.warnings.push_back("static optimization at t=" + std::to_string(t) + " s: " +
                           (fr.status.code == QpStatus::Code::Infeasible ? "infeasible" : "not converged"));
    r.muscleForce.row(i) = fr.muscleForce.transpose();
    r.activation.row(i) = fr.activation.transpose();
    r.reserve.row(i) = fr.actuatorForce.transpose();
  }
  // Angular momentum error in the planned (sagittal and frontal) components, relative to the
  // planned peak; the vertical component is not planned (a soft IK task). The sagittal
  // constant is free when it is adapted: its error is taken about its mean over the cycle,
  // which is reported.
  double offset = 0;
  if (settings_.adaptSagittalMomentum && nf > 0) {
    for (int i = 0; i < nf; ++i) offset += r.angMom(i, 2) - r.angMomPlan(i, 2);
    offset /= nf;
  }
  r.sagittalMomentumOffset = offset;
  double worst = 0;
  for (int i = 0; i < nf; ++i)
    worst = std::max(worst, std::hypot(r.angMom(i, 0) - r.angMomPlan(i, 0), r.angMom(i, 2) - r.angMomPlan(i, 2) - offset));
  r.angMomMaxRelError = worst / peakL;
  r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

}  // namespace gaitapp
