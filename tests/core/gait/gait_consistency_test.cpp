// Dynamic consistency of what gaitapp writes (issue 17, criterion 5): the written motion.mot
// with the written ground reaction (external_loads.xml + grf.mot) is the pair whose inverse
// dynamics is joint_torques.sto, with pelvis residuals within 2 N m and 7.4 N.
//
// 1. Golden (tests/data/gait_id/, written by tools/opensim_id_golden.py): OpenSim 4.6's own
//    InverseDynamicsTool on gaitapp's written files meets the bounds against gaitapp's
//    joint_torques.sto, and `gaitapp id` on the same files gives OpenSim's numbers.
// 2. Replay (this build): the examples' normal gaits are evaluated and written, then
//    `gaitapp id` on motion.mot + external_loads.xml must reproduce joint_torques.sto and the
//    summary's residuals, and static optimization on them (the engine of `gaitapp so`, with the
//    pipeline's driven coordinates and reserves) must reproduce muscle_forces.sto.
#include <filesystem>

#include "core/dynamics/kinematics_input.h"
#include "core/gait/gait_outputs.h"
#include "core/gait/gait_pipeline.h"
#include "core/io/external_loads.h"
#include "core/io/table.h"
#include "core/so/static_optimization.h"
#include "core/study/study_compile.h"
#include "example_study.h"
#include "test_support.h"

namespace fs = std::filesystem;

namespace gaitapp {
namespace {

constexpr double kMaxResidualMoment = 2.0;                 // N m
constexpr double kMaxResidualForce = 0.01 * 75.1646 * 9.80665;  // N: 1 % of body weight
constexpr double kMaxRmsOverPeak = 0.03;

struct Residuals {
  double moment = 0, force = 0;  // max |pelvis generalized force|, N m and N
  double worstRms = 0;           // max over driven coordinates of RMS(a - b) / peak |b|
  std::string worstCoordinate;
};

// `a` (an ID result) against `b` (gaitapp's joint_torques.sto), matched by column name.
Residuals compare(const Table& a, const Table& b, const std::vector<std::string>& driven) {
  EXPECT_EQ(a.nrow(), b.nrow());
  Residuals r;
  for (int c = 0; c < a.ncol(); ++c) {
    const std::string& l = a.labels[c];
    if (l.rfind("pelvis", 0) != 0) continue;
    const double v = a.data.col(c).cwiseAbs().maxCoeff();
    if (l.size() > 7 && l.compare(l.size() - 7, 7, "_moment") == 0) r.moment = std::max(r.moment, v);
    else r.force = std::max(r.force, v);
  }
  for (const std::string& d : driven) {
    const Eigen::VectorXd x = a.data.col(a.columnIndex(d + "_moment")), y = b.data.col(b.columnIndex(d + "_moment"));
    const double rms = std::sqrt((x - y).squaredNorm() / x.size()) / y.cwiseAbs().maxCoeff();
    if (rms >= r.worstRms) r.worstRms = rms, r.worstCoordinate = d;
  }
  return r;
}

std::vector<std::string> drivenOf(const Table& jointTorques) {
  std::vector<std::string> out;
  for (const std::string& l : jointTorques.labels)
    if (l.rfind("reserve_", 0) == 0) out.push_back(l.substr(8));
  return out;
}

const char* const kGoldenGaits[] = {"normal_gait", "gmed_weakness_normal", "gmed_weakness_pathological"};

// Every golden gait must be there: a missing input fails, it does not skip.
TEST(GaitConsistencyGolden, OpenSimInverseDynamicsOfTheWrittenFilesMeetsTheBounds) {
  for (const char* name : kGoldenGaits) {
    SCOPED_TRACE(name);
    const std::string dir = test::dataPath(std::string("gait_id/") + name);
    for (const char* f : {"motion.mot", "grf.mot", "external_loads.xml", "joint_torques.sto", "opensim_id.sto"})
      ASSERT_TRUE(fs::is_regular_file(dir + "/" + f)) << dir << "/" << f << " is missing (tools/opensim_id_golden.py)";
    const Table osim = readStorage(dir + "/opensim_id.sto"), jt = readStorage(dir + "/joint_torques.sto");
    const std::vector<std::string> driven = drivenOf(jt);
    ASSERT_EQ(driven.size(), 10u);
    const Residuals r = compare(osim, jt, driven);
    EXPECT_LE(r.moment, kMaxResidualMoment);
    EXPECT_LE(r.force, kMaxResidualForce);
    EXPECT_LE(r.worstRms, kMaxRmsOverPeak) << r.worstCoordinate;
    std::printf("%s: OpenSim ID pelvis residual %.3g N m, %.3g N; driven RMS/peak %.2g (%s)\n", name, r.moment,
                r.force, r.worstRms, r.worstCoordinate.c_str());

    // `gaitapp id` on the same files gives OpenSim's numbers (printed to 8 decimals).
    const std::string out = test::tempDir(std::string("gait_id_") + name) + "/id.sto";
    const auto run = test::runGaitapp({"id", "--model", test::sourceDir() + "/models/osim/komura2004_29dof86.osim",
                                       "--coordinates", dir + "/motion.mot", "--external-loads",
                                       dir + "/external_loads.xml", "--out", out});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const Table ours = readStorage(out);
    ASSERT_EQ(ours.nrow(), osim.nrow());
    double worst = 0;
    for (int c = 0; c < osim.ncol(); ++c)
      worst = std::max(worst, (ours.data.col(ours.columnIndex(osim.labels[c])) - osim.data.col(c)).cwiseAbs().maxCoeff());
    EXPECT_LE(worst, 1e-6) << "gaitapp id vs OpenSim, N m";
  }
}

// The golden gait of tests/data/gait_id/<golden> is the gait this build writes: a change that
// moves the gait must rerun tools/opensim_id_golden.py, or OpenSim's check above would hold
// for a motion gaitapp no longer writes.
void expectGoldenIsCurrent(const std::string& written, const std::string& golden) {
  const std::string stored = test::dataPath("gait_id/" + golden + "/motion.mot");
  const Table a = readStorage(written), b = readStorage(stored);
  ASSERT_EQ(a.nrow(), b.nrow()) << stored << " is stale: rerun tools/opensim_id_golden.py";
  ASSERT_EQ(a.labels, b.labels) << stored;
  const double worst = (a.data - b.data).cwiseAbs().maxCoeff();
  EXPECT_LE(worst, 1e-6) << stored << " is stale (largest difference " << worst
                         << "): rerun tools/opensim_id_golden.py";
}

// The current build: evaluate, write, replay.
void replay(const std::string& example, const std::string& tag, const std::string& golden) {
  const test::ExampleStudy& e = test::exampleStudy(example);
  const PipelineSettings settings = makePipelineSettings(e.study, {});
  GaitPipeline pipeline(*e.model, *e.planner, settings);
  PipelineWorkspace ws(pipeline);
  const GaitResult g = pipeline.evaluate(e.p0, ws);
  const std::string dir = test::tempDir("gait_replay_" + tag);
  writeGaitFiles(*e.model, g, dir);
  expectGoldenIsCurrent(dir + "/motion.mot", golden);

  KinematicsOptions k;
  k.coordinatesFile = dir + "/motion.mot";
  const std::string idOut = dir + "/id.sto";
  const auto run = test::runGaitapp({"id", "--model", e.study.modelFile, "--coordinates", k.coordinatesFile,
                                     "--external-loads", dir + "/external_loads.xml", "--out", idOut});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const Table jt = readStorage(dir + "/joint_torques.sto");
  const Residuals r = compare(readStorage(idOut), jt, g.drivenCoordinates);
  EXPECT_LE(r.moment, kMaxResidualMoment);
  EXPECT_LE(r.force, kMaxResidualForce);
  EXPECT_LE(r.worstRms, kMaxRmsOverPeak) << r.worstCoordinate;
  // The summary's residuals are those of the written pair.
  EXPECT_NEAR(r.moment, g.maxPelvisResidualMoment, 1e-6 + 0.01 * g.maxPelvisResidualMoment);
  EXPECT_NEAR(r.force, g.maxPelvisResidualForce, 1e-6 + 0.01 * g.maxPelvisResidualForce);

  // Static optimization of the written motion and loads (gaitapp so's engine) with the
  // pipeline's driven coordinates and reserves reproduces muscle_forces.sto.
  const Motion m = readKinematics(*e.model, k);
  const ExternalLoadsSpec spec = readExternalLoads(dir + "/external_loads.xml");
  const BoundExternalLoads loads = bindExternalLoads(*e.model, spec);
  SoOptions so;
  so.drivenCoordinates = pipeline.drivenCoordinates();
  so.includePassive = settings.includePassive;
  so.muscleForceScale = settings.muscleForceScale;
  const SoResult s = runStaticOptimization(*e.model, m, &loads, pipeline.reserves(), so);
  const Table mf = readStorage(dir + "/muscle_forces.sto");
  ASSERT_EQ(s.force.rows(), mf.nrow());
  double worst = 0;
  std::string worstMuscle;
  for (int c = 0; c < mf.ncol(); ++c) {
    const double peak = mf.data.col(c).cwiseAbs().maxCoeff();
    if (peak < 1.0) continue;  // a muscle that never pulls
    const double rms = std::sqrt((s.force.col(c) - mf.data.col(c)).squaredNorm() / mf.nrow()) / peak;
    if (rms > worst) worst = rms, worstMuscle = mf.labels[c];
  }
  EXPECT_LE(worst, kMaxRmsOverPeak) << worstMuscle;
  std::printf("%s: replayed ID pelvis residual %.3g N m, %.3g N (summary %.3g, %.3g); driven RMS/peak %.2g; SO "
              "muscle forces RMS/peak %.2g (%s)\n",
              tag.c_str(), r.moment, r.force, g.maxPelvisResidualMoment, g.maxPelvisResidualForce, r.worstRms, worst,
              worstMuscle.c_str());
}

TEST(GaitConsistencyReplay, NormalGaitExample) { replay("normal_gait", "normal_gait", "normal_gait"); }
TEST(GaitConsistencyReplay, GmedStudyNormalGait) { replay("gmed_weakness", "gmed_normal", "gmed_weakness_normal"); }

}  // namespace
}  // namespace gaitapp
