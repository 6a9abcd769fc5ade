// Steady cycle (issue 17, criterion 1): with the periodic start (PipelineSettings::steadyStart,
// periodicStart, linearStart; docs/whole_body_ik.md "Steady start", "Periodic start") the normal
// gaits of examples/normal_gait and examples/gmed_weakness end where they start: every
// coordinate within 0.5 deg (0.5 mm) after the stride's advance, pelvis_tx included. So does a
// cycle the GMED study's optimizer evaluates a fifth of the way to its optimum (the run-in's
// stored state of session 6 misses it). From rest (the session-4 mode) they do not.
#include <cmath>

#include "core/gait/gait_pipeline.h"
#include "core/gait/plan_targets.h"
#include "core/study/study_compile.h"
#include "example_study.h"
#include "test_support.h"

namespace gaitapp {
namespace {

struct Mismatch {
  double worst = 0;  // deg or mm, over every coordinate (pelvis_tx less the planned advance)
  std::string coordinate;
  double advance = 0;  // pelvis_tx's advance less the planned COG advance, mm
};

// The IK of one evaluated cycle [0, T] at p as the pipeline runs it (its start settings),
// sampled at 0 and T exactly; the largest start-to-end difference (pelvis_tx less the planned
// COG advance).
Mismatch cycleMismatch(const test::ExampleStudy& e, const PipelineSettings& ps, const Eigen::VectorXd& p) {
  GaitPipeline pipeline(*e.model, *e.planner, ps);
  auto plan = e.planner->plan(p);
  const double T = plan->cycleTime();
  PlanTargets targets(*e.model, *plan, pipeline.settings().foot, 0.0, T);
  WholeBodyIkSettings ik = pipeline.startSettings(p);
  ik.sampleRate = 1.0 / T;
  const WholeBodyMotion wm = solveWholeBodyMotion(*e.model, targets, 0.0, T, ik);
  PlanSample a, b;
  plan->sample(0.0, a);
  plan->sample(T, b);
  Mismatch m;
  for (int c = 0; c < e.model->ncoord(); ++c) {
    const CoordinateInfo& ci = e.model->coordinates()[c];
    double d = wm.q(1, c) - wm.q(0, c);
    if (ci.name == "pelvis_tx") d -= b.cog.x() - a.cog.x();
    d *= ci.motionType == MotionType::Rotational ? 180 / M_PI : 1000;
    if (ci.name == "pelvis_tx") m.advance = d;
    if (std::abs(d) > m.worst) m.worst = std::abs(d), m.coordinate = ci.name;
  }
  return m;
}

PipelineSettings oneCycle(const test::ExampleStudy& e, bool steady, bool periodic = true) {
  PipelineSettings ps = makePipelineSettings(e.study, {});
  ps.steadyStart = steady;
  ps.periodicStart = periodic;
  ps.cycles = 1;
  return ps;
}

void expectSteady(const std::string& example) {
  const test::ExampleStudy& e = test::exampleStudy(example);
  const Mismatch steady = cycleMismatch(e, oneCycle(e, true), e.p0), rest = cycleMismatch(e, oneCycle(e, false), e.p0);
  std::printf("%s: cycle end - start, worst coordinate: from the periodic start %.3f (%s), pelvis_tx advance %+.3f mm; "
              "from rest %.3f (%s), %+.3f mm (deg or mm)\n",
              example.c_str(), steady.worst, steady.coordinate.c_str(), steady.advance, rest.worst,
              rest.coordinate.c_str(), rest.advance);
  EXPECT_LE(steady.worst, 0.5) << steady.coordinate;
  EXPECT_GT(rest.worst, 0.5) << "from rest is no longer unsteady: the test no longer tells the modes apart";
}

// compileStudy computes the steady start once: the weakened pipeline takes the healthy one's
// (the run-in is kinematics only). What it takes is what it would have computed, bit for bit,
// and so are its evaluations.
TEST(SteadyStart, AWeakenedPipelineGivenTheHealthyOnesIsTheOneThatComputesItsOwn) {
  const test::ExampleStudy& e = test::exampleStudy("gmed_weakness");
  std::vector<double> scale(e.model->nmuscle(), 1.0);
  for (int m = 0; m < e.model->nmuscle(); ++m)
    if (e.model->muscles()[m].name.rfind("glut_med", 0) == 0) scale[m] = 0.4;
  PipelineSettings weakened = makePipelineSettings(e.study, scale);
  const GaitPipeline healthy(*e.model, *e.planner, makePipelineSettings(e.study, {}));
  const GaitPipeline own(*e.model, *e.planner, weakened);
  weakened.storedSteadyStart = healthy.steadyStart();
  const GaitPipeline shared(*e.model, *e.planner, weakened);
  ASSERT_TRUE(own.steadyStart()->warning.empty()) << own.steadyStart()->warning;
  ASSERT_GT(own.steadyStart()->q.size(), 0);
  EXPECT_EQ(shared.steadyStart()->q, own.steadyStart()->q);
  EXPECT_EQ(shared.steadyStart()->u, own.steadyStart()->u);
  EXPECT_EQ(shared.steadyStart()->sagittalOffset, own.steadyStart()->sagittalOffset);
  PipelineWorkspace w1(own), w2(shared);
  const GaitResult a = own.evaluate(e.p0, w1), b = shared.evaluate(e.p0, w2);
  EXPECT_EQ(a.motion.q, b.motion.q);
  EXPECT_EQ(a.muscleForce, b.muscleForce);
  EXPECT_EQ(a.reserve, b.reserve);
}

TEST(SteadyCycle, NormalGaitExampleEndsWhereItStarts) { expectSteady("normal_gait"); }
TEST(SteadyCycle, GmedStudyNormalGaitEndsWhereItStarts) { expectSteady("gmed_weakness"); }

// A cycle the optimizer evaluates away from p0: a fifth of the way from the GMED study's p0 to
// the optimum it reached in session 6 (x_oto, x_hr, x_oic, v_oto, s, c_y). From the periodic
// start moved to first order in p it closes within 0.5 deg / mm; from the run-in's state of
// session 6 (periodicStart false) it does not. Not yet farther: a quarter of the way 0.59, the
// optimum itself 6.6 (the change of the periodic state with p is far from linear there).
TEST(SteadyCycle, GmedStudyCycleAwayFromP0EndsWhereItStarts) {
  const test::ExampleStudy& e = test::exampleStudy("gmed_weakness");
  const std::pair<const char*, double> optimum[] = {{"x_oto", -0.13824}, {"x_hr", 0.15922}, {"x_oic", 0.25364},
                                                    {"v_oto", 1.11313}, {"s", 0.11990},    {"c_y", 0.50008}};
  Eigen::VectorXd p = e.p0;
  for (size_t i = 0; i < e.planner->parameters().size(); ++i)
    for (const auto& [name, v] : optimum)
      if (e.planner->parameters()[i].name == name) p[i] += 0.2 * (v - e.p0[i]);
  ASSERT_NE(p, e.p0);
  const Mismatch periodic = cycleMismatch(e, oneCycle(e, true), p), runIn = cycleMismatch(e, oneCycle(e, true, false), p);
  std::printf("GMED study, a fifth of the way to its optimum: from the periodic start %.3f (%s), from the run-in's "
              "state %.3f (%s) (deg or mm)\n",
              periodic.worst, periodic.coordinate.c_str(), runIn.worst, runIn.coordinate.c_str());
  EXPECT_LE(periodic.worst, 0.5) << periodic.coordinate;
  EXPECT_GT(runIn.worst, 0.5) << "the run-in's state closes too: the test no longer tells the starts apart";
}

}  // namespace
}  // namespace gaitapp
