// Pipeline-evaluation benchmark (issue 5): GaitPipeline::evaluate on the default study, wall
// and CPU time (the machine is shared: CPU time is the steadier number), and its stages.
#include "bench/pipeline_bench.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <functional>
#include <memory>

#include "core/gait/gait_pipeline.h"
#include "core/gait/plan_targets.h"
#include "core/study/study_compile.h"

namespace gaitapp {

namespace {

struct Timing {
  double wall = 1e300, cpu = 1e300;  // best per call, s
};

double cpuNow() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

double wallNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Best wall and best CPU time of `reps` runs of `iters` calls, per call.
Timing time(int reps, int iters, const std::function<void()>& fn) {
  Timing t;
  for (int r = 0; r < reps; ++r) {
    const double w0 = wallNow(), c0 = cpuNow();
    for (int i = 0; i < iters; ++i) fn();
    t.wall = std::min(t.wall, (wallNow() - w0) / iters);
    t.cpu = std::min(t.cpu, (cpuNow() - c0) / iters);
  }
  return t;
}

// Writes a matrix with full precision, one row per line.
void dumpMatrix(std::FILE* f, const char* name, const Eigen::MatrixXd& m) {
  std::fprintf(f, "%s %ld %ld\n", name, static_cast<long>(m.rows()), static_cast<long>(m.cols()));
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) std::fprintf(f, " %.17g", m(i, j));
    std::fprintf(f, "\n");
  }
}

// The evaluation's numbers (motion, loads, torques, muscle forces, quality), to compare two
// builds' outputs (tools/bench/compare_pipeline_dump.py).
void dump(const std::string& path, const GaitResult& r) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) {
    std::printf("cannot write %s\n", path.c_str());
    return;
  }
  dumpMatrix(f, "q", r.motion.q);
  dumpMatrix(f, "u", r.motion.u);
  dumpMatrix(f, "udot", r.motion.udot);
  dumpMatrix(f, "cog", r.cog);
  dumpMatrix(f, "angMom", r.angMom);
  for (int s = 0; s < 2; ++s) {
    dumpMatrix(f, s ? "force_l" : "force_r", r.feet[s].force);
    dumpMatrix(f, s ? "cop_l" : "cop_r", r.feet[s].cop);
  }
  dumpMatrix(f, "tau", r.tau);
  dumpMatrix(f, "muscleForce", r.muscleForce);
  dumpMatrix(f, "activation", r.activation);
  dumpMatrix(f, "reserve", r.reserve);
  Eigen::MatrixXd quality(1, 6);
  quality << r.comMaxError, r.angMomMaxRelError, r.sagittalMomentumOffset, r.stanceFootMaxSlip,
      r.maxPelvisResidualForce, r.maxPelvisResidualMoment;
  dumpMatrix(f, "quality", quality);
  std::fclose(f);
}

void line(const char* what, const Timing& t, double goal) {
  std::printf("%-44s %10.3f ms wall %8.3f ms cpu", what, t.wall * 1e3, t.cpu * 1e3);
  if (goal > 0) std::printf("   goal %6.1f ms  %s", goal * 1e3, std::min(t.wall, t.cpu) <= goal ? "met " : "MISSED");
  std::printf("\n");
}

}  // namespace

void benchPipeline(const Registry& registry, int reps, bool stages, const std::string& dumpPath) {
  StudySpec study = readStudy(std::string(GAITAPP_SOURCE_DIR) + "/examples/normal_gait/study.xml");
  auto model = loadModel(study.modelFile, registry);
  auto planner = makeStudyPlanner(study, *model, registry);
  const PipelineSettings settings = makePipelineSettings(study, {});
  GaitPipeline pipeline(*model, *planner, settings);
  PipelineWorkspace ws(pipeline);
  Eigen::VectorXd p0(planner->parameters().size());
  for (size_t i = 0; i < planner->parameters().size(); ++i) p0[i] = planner->parameters()[i].value;
  int frames = 0;
  const Timing tEval = time(reps, 1, [&] { frames = pipeline.evaluate(p0, ws).nframe(); });
  char label[128];
  std::snprintf(label, sizeof label, "pipeline p -> muscle forces, one cycle (%d frames)", frames);
  line(label, tEval, 50e-3);
  if (!dumpPath.empty()) dump(dumpPath, pipeline.evaluate(p0, ws));

  // Issue 17: one cycle from rest (the session-4 mode, baseline) against one cycle from the
  // stored run-in state (session 6: PipelineSettings::periodicStart false) and from the
  // periodic start (the default: solved once per pipeline, moved to first order in p), measured
  // in the same run; each evaluated at p0 and at p0 + 2 % of each parameter.
  {
    PipelineSettings s1 = settings;
    s1.cycles = 1;
    s1.steadyStart = false;
    GaitPipeline rest(*model, *planner, s1);
    PipelineWorkspace wr(rest);
    s1.steadyStart = true;
    s1.periodicStart = false;
    std::unique_ptr<GaitPipeline> runIn, periodic;
    const Timing tRunIn = time(reps, 1, [&] { runIn = std::make_unique<GaitPipeline>(*model, *planner, s1); });
    s1.periodicStart = true;
    const Timing tPeriodic = time(reps, 1, [&] { periodic = std::make_unique<GaitPipeline>(*model, *planner, s1); });
    PipelineWorkspace wi(*runIn), wp(*periodic);
    Eigen::VectorXd p1 = p0;
    for (Eigen::Index i = 0; i < p1.size(); ++i) p1[i] += p1[i] != 0 ? 0.02 * p1[i] : 0.002;
    for (const Eigen::VectorXd* p : {&p0, &p1}) {
      const Timing tRest = time(reps, 1, [&] { rest.evaluate(*p, wr); });
      const Timing tRunInEval = time(reps, 1, [&] { runIn->evaluate(*p, wi); });
      const Timing tSteady = time(reps, 1, [&] { periodic->evaluate(*p, wp); });
      std::printf("  at %s:\n", p == &p0 ? "p0" : "p0 + 2 % of each parameter");
      line("  one cycle from rest (baseline)", tRest, 0);
      line("  one cycle from the run-in's state", tRunInEval, 0);
      line("  one cycle from the periodic start", tSteady, 0);
      std::printf("  periodic / rest = %.3f cpu, %.3f wall (goal <= 1.2); run-in / rest = %.3f cpu\n",
                  tSteady.cpu / tRest.cpu, tSteady.wall / tRest.wall, tRunInEval.cpu / tRest.cpu);
    }
    line("  (once per pipeline: the run-in's state)", tRunIn, 0);
    std::snprintf(label, sizeof label, "  (once per pipeline: the periodic start, %d cycles)", periodic->steadyStart()->cycles);
    line(label, tPeriodic, 0);
    std::printf("  periodic start: closure %.3f (from the run-in's state %.3f) deg or mm at p0\n",
                periodic->steadyStart()->closure, periodic->steadyStart()->closureRunIn);
  }
  if (!stages) return;

  // The stages as evaluate runs them: plan + foot trajectories, then the whole-body IK.
  const double T = planner->plan(p0)->cycleTime(), t1 = settings.cycles * T;
  WholeBodyIkSettings ik = pipeline.settings().ik;
  if (settings.adaptSagittalMomentum) {
    ik.sagittalPeriod = 0.5 * T;
    ik.sagittalFreeze = (settings.cycles - 1) * T;
  }
  const Timing tPlan = time(reps, 1, [&] {
    auto plan = planner->plan(p0);
    PlanTargets targets(*model, *plan, settings.foot, 0.0, t1);
  });
  line("  plan + foot trajectories", tPlan, 0);
  auto plan = planner->plan(p0);
  PlanTargets targets(*model, *plan, settings.foot, 0.0, t1);
  WholeBodyMotion wm;
  const Timing tIk = time(reps, 1, [&] { wm = solveWholeBodyMotion(*model, targets, 0.0, t1, ik); });
  std::snprintf(label, sizeof label, "  whole-body IK (%ld rhs, %ld steps)", wm.rhsEvals, wm.steps);
  line(label, tIk, 0);
  std::printf("  rest (contact split, ID, SO)             %10.3f ms wall %8.3f ms cpu\n",
              (tEval.wall - tPlan.wall - tIk.wall) * 1e3, (tEval.cpu - tPlan.cpu - tIk.cpu) * 1e3);

  // One right-hand side against one realize to Velocity, alternating between two mid-cycle
  // states of the motion (as the integrator does: no cache entry keyed by q hits).
  WholeBodyIkData w(*model, ik);
  const int k = wm.nframe() / 2;
  const Eigen::VectorXd qa = wm.q.row(k).transpose(), ua = wm.u.row(k).transpose();
  const Eigen::VectorXd qb = wm.q.row(k + 1).transpose(), ub = wm.u.row(k + 1).transpose();
  Eigen::VectorXd udot(model->ncoord());
  int flip = 0;
  const Timing tRealize = time(reps, 1000, [&] {
    ++flip;
    setCoordinatesAndSpeeds(*model, w.md, flip & 1 ? qa : qb, flip & 1 ? ua : ub);
  });
  const Timing tCentroidal = time(reps, 1000, [&] {
    ++flip;
    setCoordinatesAndSpeeds(*model, w.md, flip & 1 ? qa : qb, flip & 1 ? ua : ub);
    computeCentroidal(*model, w.md, w.cd);
  });
  const Timing tRhs = time(reps, 1000, [&] {
    ++flip;
    wholeBodyAcceleration(*model, w, targets, wm.time[k], flip & 1 ? qa : qb, flip & 1 ? ua : ub, udot);
  });
  std::printf("  one rhs %.1f us cpu = realize to Velocity %.1f us + centroidal %.1f us + rest %.1f us\n",
              tRhs.cpu * 1e6, tRealize.cpu * 1e6, (tCentroidal.cpu - tRealize.cpu) * 1e6,
              (tRhs.cpu - tCentroidal.cpu) * 1e6);
  std::printf("  (rhs / realize = %.2f; rhs x rhs count = %.1f ms of the IK's %.1f ms cpu)\n", tRhs.cpu / tRealize.cpu,
              tRhs.cpu * wm.rhsEvals * 1e3, tIk.cpu * 1e3);
}

}  // namespace gaitapp
