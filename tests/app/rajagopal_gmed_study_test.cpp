// A study on another model (issue 19, point 6): examples/rajagopal_gmed (the GMED study on
// Rajagopal2016, ../shared; skipped without it), reduced to 3 optimizer iterations and a small
// video so that it runs in seconds; the full run's numbers are in docs/results.md.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "core/gait/gait_summary.h"
#include "core/report/study_report.h"
#include "core/study/study_compile.h"
#include "core/study/study_outputs.h"
#include "core/study/study_run.h"
#include "small_report_options.h"
#include "test_support.h"

namespace gaitapp {
namespace {

namespace fs = std::filesystem;

const std::string kExample = test::sourceDir() + "/examples/rajagopal_gmed/study.xml";
const std::string kModelInExample = "../../../shared/reference/opensim-models/models/Rajagopal2016.osim";

// The example with the model at `model`, `iterations` optimizer iterations.
StudySpec reducedExample(const std::string& model, int iterations) {
  std::string text = test::replaced(test::slurp(kExample), kModelInExample, model);
  text = test::replaced(text, "<max_iterations>25</max_iterations>",
                        "<max_iterations>" + std::to_string(iterations) + "</max_iterations>");
  return parseStudy(text, kExample);
}

TEST(RajagopalGmedStudy, ExampleFindsTheModelBesideTheRepository) {
  GAITAPP_REQUIRE_SHARED(model, "reference/opensim-models/models/Rajagopal2016.osim");
  if (std::getenv("GAITAPP_SHARED_DIR")) GTEST_SKIP() << "GAITAPP_SHARED_DIR moves ../shared";
  EXPECT_EQ(fs::canonical(readStudy(kExample).modelFile), fs::canonical(model));
}

TEST(RajagopalGmedStudy, ReducedStudyRunsToItsReport) {
  GAITAPP_REQUIRE_SHARED(model, "reference/opensim-models/models/Rajagopal2016.osim");
  const std::string out = test::tempDir("rajagopal_gmed");
  StudySpec spec = reducedExample(model, 3);
  spec.outputDir = out;
  const std::unique_ptr<const Study> study = compileStudy(spec, test::builtinRegistry());
  // The roles, found from the model: Rajagopal's knee sign and muscle names.
  EXPECT_EQ(study->roles.kneeFlexionSign, 1);
  ASSERT_EQ(study->roles.panels.size(), 8u);
  EXPECT_EQ(study->roles.panels[4].muscles, (std::vector<std::string>{"glmed1_r", "glmed2_r", "glmed3_r"}));
  EXPECT_EQ(study->weakness.muscles.size(), 6u);

  StudyRunOptions run;
  run.threads = 2;
  std::ostringstream progress;
  run.progress = &progress;
  const StudyResult res = runStudy(*study, run);
  ASSERT_TRUE(res.optimization.has_value());
  // The normal gait: feasible, the knee flexing (positive on this model) in swing.
  const GaitSummary n = summarizeGait(*study->model, res.normal);
  const GaitSummary p = summarizeGait(*study->model, res.optimization->best);
  std::printf("normal: knee peak %.1f deg, reserves %.2f %%, pelvis residual %.3f N m, lean %.2f deg, frontal L "
              "p-p %.3f; 3 iterations: GMED integral %.1f -> %.1f N s, lean %.2f deg, frontal L p-p %.3f\n",
              n.kneePeakFlexion, 100 * n.maxReserveFractionOfPeakTorque, n.maxPelvisResidualMoment, n.thoraxLeanTowardStance,
              n.frontalAngularMomentumP2p, res.weakForceIntegralNormal, res.weakForceIntegralPathological,
              p.thoraxLeanTowardStance, p.frontalAngularMomentumP2p);
  EXPECT_GT(n.kneePeakFlexion, 30);
  EXPECT_LT(n.kneePeakFlexion, 80);
  EXPECT_LE(n.maxReserveFractionOfPeakTorque, 0.05);
  EXPECT_LE(n.maxPelvisResidualMoment, 2.0);
  // The optimizer lowers the gluteus medius force from the first iterations.
  EXPECT_LT(res.weakForceIntegralPathological, 0.98 * res.weakForceIntegralNormal);  // 725.8 -> 706.3 N s

  // The files and the report (320 x 180, 12 frames) with Rajagopal's muscle panels.
  writeStudyFiles(*study, res, out);
  const ReportStats stats = writeStudyReport(*study, res, out, test::smallReportOptions());
  for (const char* f : {"gait.mp4", "index.html", "fig6_support_leg_forces.png", "fig7_weakened.png"})
    EXPECT_NE(std::find(stats.files.begin(), stats.files.end(), f), stats.files.end()) << f;
  EXPECT_TRUE(fs::exists(out + "/report/fig6_support_leg_forces.svg"));
  const std::string fig6 = test::slurp(out + "/report/fig6_support_leg_forces.svg");
  EXPECT_GT(fig6.size(), 1000u);
  EXPECT_TRUE(fs::exists(out + "/summary.json"));
  fs::remove_all(out);
}

}  // namespace
}  // namespace gaitapp
