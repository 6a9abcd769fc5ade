#include "core/gait/gait_pipeline.h"

#include <chrono>
#include <cmath>

#include "core/dynamics/sampled_motion.h"
#include "core/gait/double_support_share.h"
#include "core/gait/gait_roles.h"
#include "core/gait/leg_height.h"
#include "core/gait/periodic_start.h"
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
  o.tendon = p.settings().compliantTendons ? SoTendon::Compliant : SoTendon::Rigid;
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
  pelvis_ = model.bodyIndex(settings_.pelvisBody);
  if (pelvis_ < 0)
    throw InputError(SourceLoc{model.spec().file, 0, "BodySet"}, "model '" + model.name() + "' has no body '" +
                                                                   settings_.pelvisBody +
                                                                   "' (the gait pipeline reports its residuals)");
  torso_ = settings_.torsoBody.empty() ? -1 : model.bodyIndex(settings_.torsoBody);
  if (!settings_.footMeasures) settings_.footMeasures = measureFoot(model);
  settings_.ik.sampleRate = settings_.sampleRate;
  if (settings_.heightFromLegs && settings_.measuredHeight) {
    height_ = settings_.measuredHeight;
  } else if (settings_.heightFromLegs) {
    measureHeightFromLegs(initialParameters(planner_));
  }
  // A p0 whose run-in cannot be followed (e.g. a knee stretched in the second cycle) leaves
  // the evaluations starting from rest, with a warning in every result.
  if (settings_.steadyStart && settings_.storedSteadyStart) {
    const SteadyStart& st = *settings_.storedSteadyStart;
    settings_.ik.seedQ = st.q;
    settings_.ik.seedU = st.u;
    settings_.ik.sagittalOffset = st.sagittalOffset;
    steadyStartWarning_ = st.warning;
    p0_ = st.p0;
    dzdp_ = st.dzdp;
    closureRunIn_ = st.closureRunIn;
    closure_ = st.closure;
    periodicCycles_ = st.cycles;
  } else if (settings_.steadyStart) {
    try {
      storeSteadyStart();
    } catch (const NumericalError& e) {
      steadyStartWarning_ = std::string("no steady start (evaluations start from rest): ") + e.what();
    }
  }
}

std::unique_ptr<GaitPlan> GaitPipeline::planOf(const Eigen::VectorXd& p) const {
  if (!height_) return planner_.plan(p);
  std::unique_ptr<GaitPlan> plan = planner_.planWithHeight(p, height_);
  if (!plan) throw InputError(SourceLoc{"", 0, "height.from_legs"}, "the planner does not take a COG height from the legs");
  return plan;
}

// The IK settings of a run-in over `cycles` cycles of T from `start` (seed state and sagittal
// constant; empty seed: from rest), sampled at `rate`: the sagittal constant adapted every half
// cycle, as in the run-in cycles of an evaluation.
WholeBodyIkSettings GaitPipeline::runInSettings(double T, int cycles, double rate, const Eigen::VectorXd& seedQ,
                                                const Eigen::VectorXd& seedU, double seedOffset) const {
  WholeBodyIkSettings ik = settings_.ik;
  ik.seedQ = seedQ;
  ik.seedU = seedU;
  ik.sagittalOffset = seedOffset;
  ik.sampleRate = rate;
  if (settings_.adaptSagittalMomentum) {
    ik.sagittalPeriod = 0.5 * T;
    ik.sagittalFreeze = cycles * T;
  }
  return ik;
}

// Two cycles from rest at p0, first with the planner's own height, then with the height the
// legs allowed on the previous pass (settings.heightFromLegs->iterations passes): the COG
// height over the last cycle of each pass from the hips' reach (heightFromLegs).
void GaitPipeline::measureHeightFromLegs(const Eigen::VectorXd& p0) {
  constexpr int kRunIn = 2, kPerHalf = 64;
  const StanceKnee& knee = *settings_.heightFromLegs;
  const LegLength leg = measureLegLength(model_);
  Eigen::VectorXd seedQ, seedU;  // each pass starts where the previous one ended
  double seedOffset = settings_.ik.sagittalOffset;
  for (int pass = 0; pass < knee.iterations; ++pass) {
    std::unique_ptr<GaitPlan> plan = planOf(p0);
    const double T = plan->cycleTime();
    const PlanTargets targets = planTargets(*plan, kRunIn * T);
    WholeBodyIkSettings ik = runInSettings(T, kRunIn, 2 * kPerHalf / T, seedQ, seedU, seedOffset);
    ik.checkRanges = false;  // a knee past straight here only lowers the next pass's height
    const WholeBodyMotion wm = solveWholeBodyMotion(model_, targets, 0.0, kRunIn * T, ik);
    LegHeights h = gaitapp::heightFromLegs(model_, *plan, wm, (kRunIn - 1) * T, kPerHalf, knee, leg);
    h.realized.relaxTowards(h.legs, knee.relaxation);
    height_ = std::make_shared<PhaseHeight>(std::move(h.realized));
    seedQ = wm.q.row(wm.nframe() - 1).transpose();
    seedU = wm.u.row(wm.nframe() - 1).transpose();
    seedOffset = wm.sagittalOffset[wm.nframe() - 1];
  }
}

// Two cycles from rest at the planner's initial p (the sagittal momentum constant adapted
// every half cycle, as in run-in cycles): the state at their end seeds every evaluation.
void GaitPipeline::storeSteadyStart() {
  constexpr int kRunIn = 2;
  std::unique_ptr<GaitPlan> plan = planOf(initialParameters(planner_));
  const double T = plan->cycleTime();
  const PlanTargets targets = planTargets(*plan, kRunIn * T);
  // Samples at 0, T, 2T; the seed the study's settings hold (from rest by default).
  const WholeBodyIkSettings ik =
      runInSettings(T, kRunIn, 1.0 / T, settings_.ik.seedQ, settings_.ik.seedU, settings_.ik.sagittalOffset);
  const WholeBodyMotion wm = solveWholeBodyMotion(model_, targets, 0.0, kRunIn * T, ik);
  const int last = wm.nframe() - 1;
  settings_.ik.seedQ = wm.q.row(last).transpose();
  settings_.ik.seedU = wm.u.row(last).transpose();
  settings_.ik.sagittalOffset = wm.sagittalOffset[last];
  if (settings_.periodicStart) solvePeriodicStart();
}

// Newton on the cycle map at p0 from the run-in's state (docs/whole_body_ik.md, "Periodic
// start"): one cycle [0, T] with the sagittal constant fixed, sampled at 0 and T only.
void GaitPipeline::solvePeriodicStart() {
  const int n = model_.ncoord();
  const int tx = model_.coordinateIndex("pelvis_tx");
  const CycleFunction cycle = [&](const Eigen::VectorXd& p, const Eigen::VectorXd& z) {
    std::unique_ptr<GaitPlan> plan = planOf(p);
    const double T = plan->cycleTime();
    const PlanTargets targets = planTargets(*plan, T);
    WholeBodyIkSettings ik = runInSettings(T, 1, 1.0 / T, z.head(n), z.segment(n, n), z[2 * n]);
    ik.sagittalPeriod = 0;
    const WholeBodyMotion wm = solveWholeBodyMotion(model_, targets, 0.0, T, ik);
    CycleEnds e;
    e.start.resize(2 * n);
    e.end.resize(2 * n);
    e.start << wm.q.row(0).transpose(), wm.u.row(0).transpose();
    e.end << wm.q.row(1).transpose(), wm.u.row(1).transpose();
    PlanSample a, b;
    plan->sample(0.0, a);
    plan->sample(T, b);
    if (tx >= 0) e.end[tx] -= b.cog.x() - a.cog.x();
    return e;
  };
  Eigen::VectorXd scale(n);
  std::vector<int> inert;  // the pelvis translations: the start puts the COG on its target
  for (int c = 0; c < n; ++c) {
    const CoordinateInfo& ci = model_.coordinates()[c];
    scale[c] = ci.motionType == MotionType::Rotational ? 180 / M_PI : 1000;
    if (ci.body == pelvis_ && ci.motionType != MotionType::Rotational) inert.push_back(c);
  }
  Eigen::VectorXd z0(2 * n + 1);
  z0 << settings_.ik.seedQ, settings_.ik.seedU, settings_.ik.sagittalOffset;
  PeriodicStartOptions o;
  if (!settings_.linearStart) o.parameterStep = 0;
  p0_ = initialParameters(planner_);
  const PeriodicStart ps = gaitapp::solvePeriodicStart(cycle, p0_, z0, scale, inert, o);
  settings_.ik.seedQ = ps.z.head(n);
  settings_.ik.seedU = ps.z.segment(n, n);
  settings_.ik.sagittalOffset = ps.z[2 * n];
  dzdp_ = ps.dzdp;
  closureRunIn_ = ps.closure0;
  closure_ = ps.closure;
  periodicCycles_ = ps.cycles;
}

PlanTargets GaitPipeline::planTargets(const GaitPlan& plan, double t1) const {
  return PlanTargets(model_, plan, settings_.foot, *settings_.footMeasures, 0.0, t1, stanceKnee(), settings_.ik.trunkTarget);
}

WholeBodyIkSettings GaitPipeline::startSettings(const Eigen::VectorXd& p) const {
  WholeBodyIkSettings ik = settings_.ik;
  // The periodic start at p: the one at p0 to first order in p - p0.
  if (dzdp_.size() > 0 && p.size() == dzdp_.cols() && p0_.size() == p.size()) {
    const int n = model_.ncoord();
    const Eigen::VectorXd dz = dzdp_ * (p - p0_);
    ik.seedQ += dz.head(n);
    ik.seedU += dz.segment(n, n);
    ik.sagittalOffset += dz[2 * n];
  }
  return ik;
}

std::shared_ptr<const SteadyStart> GaitPipeline::steadyStart() const {
  SteadyStart s{settings_.ik.seedQ, settings_.ik.seedU, settings_.ik.sagittalOffset, steadyStartWarning_};
  s.p0 = p0_;
  s.dzdp = dzdp_;
  s.closureRunIn = closureRunIn_;
  s.closure = closure_;
  s.cycles = periodicCycles_;
  return std::make_shared<const SteadyStart>(std::move(s));
}

GaitResult GaitPipeline::evaluate(const Eigen::VectorXd& p, PipelineWorkspace& ws) const {
  const auto wall0 = std::chrono::steady_clock::now();
  // A pure function of p: nothing carries over from what the workspace did before.
  ws.so.resetWarmStart();
  ws.splitter.resetWarmStart();
  GaitResult r;
  if (!steadyStartWarning_.empty()) r.warnings.push_back(steadyStartWarning_);
  for (const auto& pp : planner_.parameters()) r.parameterNames.push_back(pp.name);
  r.p = p;
  r.kneeFlexionSign = kneeFlexionSignOf(model_);

  // 1. Plan and whole-body motion over the evaluated cycles.
  std::unique_ptr<GaitPlan> plan = planOf(p);
  const double T = plan->cycleTime(), t1 = settings_.cycles * T;
  r.cycleTime = T;
  r.speed = plan->speed();
  r.stepLength = plan->stepLength();
  r.stepWidth = plan->stepWidth();
  r.stanceFraction = plan->stanceFraction();
  const PlanTargets targets = planTargets(*plan, t1);
  WholeBodyIkSettings ik = startSettings(p);
  // The run-in cycles estimate the sagittal momentum constant; the reported one keeps it fixed.
  if (settings_.adaptSagittalMomentum) {
    ik.sagittalPeriod = 0.5 * T;
    ik.sagittalFreeze = (settings_.cycles - 1) * T;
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
    for (auto& b : f.bodies) b.force.setZero(nf, 3), b.point.setZero(nf, 3), b.torque.setZero(nf, 3);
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

  for (int i = 0; i < nf; ++i) {
    r.motion.time[i] = wm.time[frames[i]];
    r.motion.q.row(i) = wm.q.row(frames[i]);
    r.motion.u.row(i) = wm.u.row(frames[i]);
    r.motion.udot.row(i) = wm.udot.row(frames[i]);
  }
  // The dynamics of the motion as written (docs/gait_pipeline.md, "The motion as written"):
  // speeds and accelerations from the spline through the reported samples, as OpenSim's ID
  // and `gaitapp id` reconstruct them from motion.mot, so that motion.mot, the ground
  // reaction files and joint_torques.sto are one dynamically consistent set.
  if (settings_.dynamicsAsWritten && nf >= 6) differentiateAsWritten(r.motion);

  ModelData& data = ws.so.data();
  Eigen::VectorXd q, u, udot, tau;
  std::array<FootLoad, 2> loads;
  double peakL = 1e-9;
  PlanSample ps;
  const DoubleSupportShares shares(*plan, 0.0, t1);
  for (int i = 0; i < nf; ++i) {
    const int k = frames[i];
    const double t = wm.time[k];
    q = r.motion.q.row(i).transpose();
    u = r.motion.u.row(i).transpose();
    udot = r.motion.udot.row(i).transpose();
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
        r.stanceFootMaxSlip = std::max(r.stanceFootMaxSlip, (wm.pushOff[k][s] ? te.toesPos[s] : te.footPos[s]).norm());
    r.angMom.row(i) = (ps.angMom + te.angMom).transpose();
    r.cog.row(i) = (ps.cog + te.cog).transpose();
    setCoordinatesAndSpeeds(model_, data, q, u);
    if (torso_ >= 0) {
      const SimTK::Rotation& R = model_.matter().getMobilizedBody(model_.bodies()[torso_].mobod).getBodyRotation(data.state);
      r.thoraxTilt[i] = std::atan2(R[2][1], R[1][1]);
    } else {
      r.thoraxTilt[i] = 0;
    }

    // 3. Ground reaction split (and joint torques), then static optimization.
    if (!ws.splitter.solve(data, udot, wm.stance[k], tau, loads, shares.at(t, wm.stance[k])))
      r.warnings.push_back("ground-force split at t=" + std::to_string(t) + " s: active-set iteration limit");
    r.tau.row(i) = tau.transpose();
    for (int s = 0; s < 2; ++s) {
      r.feet[s].force.row(i) = loads[s].force.transpose();
      r.feet[s].cop.row(i) = loads[s].cop.transpose();
      r.feet[s].freeMoment[i] = loads[s].freeMoment;
      for (int b = 0; b < 2; ++b) {
        r.feet[s].bodies[b].force.row(i) = loads[s].bodies[b].force.transpose();
        r.feet[s].bodies[b].point.row(i) = loads[s].bodies[b].point.transpose();
        r.feet[s].bodies[b].torque.row(i) = loads[s].bodies[b].torque.transpose();
      }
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
    // A NaN here (e.g. a reserve_optimal_force that overflows the QP) must stop, not be written.
    if (!fr.muscleForce.allFinite() || !fr.activation.allFinite() || !fr.actuatorForce.allFinite())
      throw NumericalError("static optimization", t, "muscle forces and reserve controls",
                           "not finite (reserve optimal force " + std::to_string(settings_.reserveOptimalForce) + " N m)");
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
