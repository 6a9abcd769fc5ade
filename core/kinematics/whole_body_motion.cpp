// solveWholeBodyMotion (declared in whole_body_ik.h): CVODE integration of (q, u) with the
// accelerations of the whole-body QP, sampled into a Motion.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <sstream>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "core/common/error.h"
#include "core/kinematics/whole_body_ik.h"

namespace gaitapp {

namespace {

const char* const kStage = "whole-body IK";

// What the CVODE right-hand side needs; exceptions are parked here (never thrown through C).
struct RhsContext {
  const Model* model;
  WholeBodyIkData* w;
  const WholeBodyTargets* targets;
  Eigen::VectorXd q, u, udot;
  std::exception_ptr error;
};

int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  RhsContext& c = *static_cast<RhsContext*>(user);
  const int n = static_cast<int>(c.q.size());
  const double* Y = N_VGetArrayPointer(y);
  double* Yd = N_VGetArrayPointer(ydot);
  for (int i = 0; i < n; ++i) {
    c.q[i] = Y[i];
    c.u[i] = Y[n + i];
  }
  try {
    wholeBodyAcceleration(*c.model, *c.w, *c.targets, t, c.q, c.u, c.udot);
  } catch (...) {
    c.error = std::current_exception();
    return -1;  // unrecoverable
  }
  // qdot = u holds for every coordinate of the bundled model (function-based mobilizers).
  for (int i = 0; i < n; ++i) {
    Yd[i] = c.u[i];
    Yd[n + i] = c.udot[i];
  }
  return 0;
}

// Throws NumericalError naming the first coordinate outside its range.
void checkRanges(const Model& model, double t, const Eigen::VectorXd& q) {
  for (int i = 0; i < model.ncoord(); ++i) {
    const CoordinateInfo& ci = model.coordinates()[i];
    if (q[i] < ci.rangeMin - 1e-9 || q[i] > ci.rangeMax + 1e-9) {
      std::ostringstream os;
      os << "value " << q[i] << " outside its range [" << ci.rangeMin << ", " << ci.rangeMax << "]";
      // A knee past its extension limit means a leg stretched beyond straight.
      if (ci.name.rfind("knee", 0) == 0 && q[i] > ci.rangeMax)
        os << ": the leg is stretched past straight, the cog and foot_" << ci.name.back()
           << " targets are farther apart than the leg length";
      throw NumericalError(kStage, t, ci.name, os.str());
    }
  }
}

// Throws NumericalError naming the task whose error exceeds the settings' bounds.
void checkTasks(const TaskErrors& e, const WholeBodyIkSettings& s, double t) {
  auto fail = [&](const char* task, double err) {
    std::ostringstream os;
    os << "task error " << err << " exceeds its bound: the plan cannot be followed";
    throw NumericalError(kStage, t, task, os.str());
  };
  if (e.cog.norm() > s.maxPositionError) fail("cog", e.cog.norm());
  const char* pos[2] = {"foot_r.position", "foot_l.position"};
  const char* rot[2] = {"foot_r.orientation", "foot_l.orientation"};
  const char* tpos[2] = {"toes_r.position", "toes_l.position"};
  const char* trot[2] = {"toes_r.orientation", "toes_l.orientation"};
  const char* mtp[2] = {"mtp_r", "mtp_l"};
  for (int k = 0; k < 2; ++k) {
    if (e.footPos[k].norm() > s.maxPositionError) fail(pos[k], e.footPos[k].norm());
    if (e.footRot[k].norm() > s.maxOrientationError) fail(rot[k], e.footRot[k].norm());
    if (e.toesPos[k].norm() > s.maxPositionError) fail(tpos[k], e.toesPos[k].norm());
    if (e.toesRot[k].norm() > s.maxOrientationError) fail(trot[k], e.toesRot[k].norm());
    if (std::abs(e.mtp[k]) > s.maxOrientationError) fail(mtp[k], std::abs(e.mtp[k]));
  }
}

// RAII for the SUNDIALS objects.
struct Cvode {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  void* mem = nullptr;
  SUNNonlinearSolver nls = nullptr;
  ~Cvode() {
    if (mem) CVodeFree(&mem);
    if (nls) SUNNonlinSolFree(nls);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

void check(int flag, const char* call, double t) {
  if (flag < 0) throw NumericalError(kStage, t, "CVODE", std::string(call) + " failed: " + CVodeGetReturnFlagName(flag));
}

}  // namespace

WholeBodyMotion solveWholeBodyMotion(const Model& model, const WholeBodyTargets& targets, double t0, double t1,
                            const WholeBodyIkSettings& settings) {
  const auto wall0 = std::chrono::steady_clock::now();
  if (!(t1 > t0)) throw InputError(SourceLoc{"", 0, "whole-body IK"}, "end time must be after start time");
  if (!(settings.sampleRate > 0)) throw InputError(SourceLoc{"", 0, "whole-body IK"}, "sample_rate must be > 0");
  const int n = model.ncoord();
  WholeBodyIkData w(model, settings);
  RhsContext ctx{&model, &w, &targets, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n),
                 Eigen::VectorXd::Zero(n), nullptr};
  Eigen::VectorXd q, u;
  wholeBodyInitialState(model, w, targets, t0, q, u);
  if (settings.trunkGroundTask) {
    // The trunk's effective inertias at the initial state (the last solve's factorization:
    // the velocity-level system has the task Jacobian and weights of the acceleration one).
    const double gRoll = momentumGain(w, 3, w.rollRow), gPitch = momentumGain(w, 4, w.pitchRow);
    if (!(gRoll > 0 && gPitch > 0))
      throw NumericalError(kStage, t0, "trunk posture",
                           "the trunk does not turn with the angular momentum (gains " + std::to_string(gRoll) + ", " +
                               std::to_string(gPitch) + " 1/(kg m^2))");
    w.trunkInertiaRoll = 1 / gRoll;
    w.trunkInertiaPitch = 1 / gPitch;
    w.trunkStartRoll = w.rollRow.dot(q);
    w.trunkStartPitch = w.pitchRow.dot(q);
    w.trunkStartTime = t0;
  }

  // Output grid.
  const double dt = 1.0 / settings.sampleRate;
  const int ns = static_cast<int>(std::floor((t1 - t0) / dt + 1e-9)) + 1;
  WholeBodyMotion mo;
  for (const CoordinateInfo& ci : model.coordinates()) mo.coordinates.push_back(ci.name);
  mo.time.resize(ns);
  mo.q.resize(ns, n);
  mo.u.resize(ns, n);
  mo.udot.resize(ns, n);
  mo.stance.resize(ns);

  // CVODE: Adams-Moulton with fixed-point iteration (the QP right-hand side is non-stiff).
  Cvode cv;
  check(SUNContext_Create(nullptr, &cv.ctx), "SUNContext_Create", t0);
  cv.y = N_VNew_Serial(2 * n, cv.ctx);
  double* Y = N_VGetArrayPointer(cv.y);
  for (int i = 0; i < n; ++i) {
    Y[i] = q[i];
    Y[n + i] = u[i];
  }
  cv.mem = CVodeCreate(CV_ADAMS, cv.ctx);
  check(CVodeInit(cv.mem, rhs, t0, cv.y), "CVodeInit", t0);
  check(CVodeSStolerances(cv.mem, settings.rtol, settings.atol), "CVodeSStolerances", t0);
  check(CVodeSetUserData(cv.mem, &ctx), "CVodeSetUserData", t0);
  cv.nls = SUNNonlinSol_FixedPoint(cv.y, 0, cv.ctx);
  check(CVodeSetNonlinearSolver(cv.mem, cv.nls), "CVodeSetNonlinearSolver", t0);
  check(CVodeSetMaxStep(cv.mem, settings.maxStep), "CVodeSetMaxStep", t0);
  check(CVodeSetMaxNumSteps(cv.mem, 200000), "CVodeSetMaxNumSteps", t0);
  check(CVodeSetStopTime(cv.mem, t1), "CVodeSetStopTime", t0);

  // Sagittal momentum constant: re-estimated every sagittalPeriod (docs/whole_body_ik.md,
  // "Periodic motion"); the integration stops at each update and restarts from it.
  // With the whole-trunk posture task the trunk pitch is held by the task: no drift to
  // estimate (the estimate would undo a commanded lean, docs/whole_body_ik.md).
  const double P = settings.trunkGroundTask ? 0.0 : settings.sagittalPeriod;
  if (P > 0 && !(settings.sagittalBlend < P))
    throw InputError(SourceLoc{"", 0, "whole-body IK"}, "sagittal_blend must be shorter than sagittal_period");
  double nextUpdate = P > 0 ? t0 + P : HUGE_VAL, pitchStart = w.pitchRow.dot(q), gainSum = 0;
  int gainCount = 0;
  double t = t0;
  // An update is pending at nextUpdate; CVODE must not step past it (stop time).
  auto pending = [&]() {
    return nextUpdate < t1 - 1e-9 && nextUpdate + settings.sagittalBlend <= settings.sagittalFreeze + 1e-9;
  };
  // Where the integration must stop next: a pending update or the end.
  auto nextStop = [&]() { return pending() ? std::min(nextUpdate, t1) : t1; };
  // CVodeReInit zeroes CVODE's counters: keep those of the part before.
  auto restart = [&]() {
    long nst = 0, nfe = 0;
    CVodeGetNumSteps(cv.mem, &nst);
    CVodeGetNumRhsEvals(cv.mem, &nfe);
    mo.steps += nst;
    mo.rhsEvals += nfe;
    check(CVodeReInit(cv.mem, t, cv.y), "CVodeReInit", t);
    check(CVodeSetStopTime(cv.mem, nextStop()), "CVodeSetStopTime", t);
  };
  check(CVodeSetStopTime(cv.mem, nextStop()), "CVodeSetStopTime", t0);
  auto update = [&]() {
    const double pitch = w.pitchRow.dot(Eigen::Map<const Eigen::VectorXd>(Y, n));
    double cNow = 0, cdot = 0;
    sagittalOffset(w, t, cNow, cdot);
    // Mean of c over the window that ends now (a blend started at its beginning, if any).
    const bool inWindow = w.sagBlendStart >= t - P - 1e-9;
    const double cMean = w.sagC1 - (inWindow ? (w.sagC1 - w.sagC0) * settings.sagittalBlend / (2 * P) : 0.0);
    const double G = gainCount > 0 ? gainSum / gainCount : 0;
    if (std::abs(G) > 1e-6) {
      // The pitch drifts by G P (c - c*) per period: estimate c*, relax towards it.
      const double cStar = cMean - (pitch - pitchStart) / (G * P);
      w.sagC0 = cNow;
      w.sagC1 = cNow + settings.sagittalGain * (cStar - cNow);
      w.sagBlendStart = t;
    }
    pitchStart = pitch;
    gainSum = 0;
    gainCount = 0;
    nextUpdate += P;
    restart();
  };
  auto advance = [&](double tout) {
    const int flag = CVode(cv.mem, tout, cv.y, &t, CV_NORMAL);
    if (ctx.error) std::rethrow_exception(ctx.error);
    check(flag, "CVode", t);
  };
  mo.sagittalOffset.resize(ns);
  mo.errors.resize(ns);
  mo.pushOff.resize(ns);
  for (int k = 0; k < ns; ++k) {
    const double tout = std::min(t0 + k * dt, t1);
    if (k > 0) {
      while (pending() && nextUpdate <= tout + 1e-12) {
        advance(nextUpdate);
        update();
      }
      if (tout > t + 1e-12) advance(tout);
    }
    for (int i = 0; i < n; ++i) {
      q[i] = Y[i];
      u[i] = Y[n + i];
    }
    // Sample: accelerations at the sampled state, ranges and task errors.
    wholeBodyAcceleration(model, w, targets, tout, q, u, ctx.udot);
    gainSum += trunkPitchGain(w);
    ++gainCount;
    if (settings.checkRanges) checkRanges(model, tout, q);
    mo.time[k] = tout;
    mo.q.row(k) = q.transpose();
    mo.u.row(k) = u.transpose();
    mo.udot.row(k) = ctx.udot.transpose();
    mo.stance[k] = {w.targets.feet[0].stance, w.targets.feet[1].stance};
    double cdot = 0;
    sagittalOffset(w, tout, mo.sagittalOffset[k], cdot);
    mo.errors[k] = wholeBodyTaskErrors(model, w);
    mo.pushOff[k] = {w.targets.feet[0].toes, w.targets.feet[1].toes};
    checkTasks(mo.errors[k], settings, tout);
  }
  long nst = 0, nfe = 0;
  CVodeGetNumSteps(cv.mem, &nst);
  CVodeGetNumRhsEvals(cv.mem, &nfe);
  mo.steps += nst;
  mo.rhsEvals += nfe;
  mo.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return mo;
}

}  // namespace gaitapp
