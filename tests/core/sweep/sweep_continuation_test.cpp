// Continuation along the strength axis: the chain order and predecessors, how k maps into
// the study (every k optimized), ids apart from the non-continuation ones, and the seeding of
// a study's initial p (exact values, clamped into the study's bounds).
#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include "core/study/study_spec.h"
#include "core/sweep/sweep_expand.h"
#include "test_support.h"

namespace gaitapp {
namespace {

const std::string kEffort = test::sourceDir() + "/examples/gmed_sweep/study.xml";

std::string writeSweep(const std::string& tag, const std::string& axes) {
  const std::string dir = test::tempDir(tag);
  std::ofstream(dir + "/sweep.xml") << "<GaitSweep name=\"t\">\n  <study>" << kEffort << "</study>\n  <axes>\n"
                                    << axes << "\n  </axes>\n</GaitSweep>\n";
  return dir + "/sweep.xml";
}

StudySpec readText(const std::string& xml, const std::string& tag) {
  const std::string dir = test::tempDir(tag);
  std::ofstream(dir + "/study.xml") << xml;
  return readStudy(dir + "/study.xml");
}

TEST(SweepContinuation, ChainRunsByDecreasingKWithPredecessors) {
  // Given in increasing order: continuation sorts the axis by decreasing k.
  const auto studies = expandSweep(readSweep(writeSweep(
      "sweep_cont_chain", "<setting path=\"planner/step_length\">0.5 0.6</setting>\n"
                          "<strength continuation=\"true\">0 0.5 1</strength>")));
  ASSERT_EQ(studies.size(), 6u);
  EXPECT_EQ(studies[0].labels, (std::vector<std::string>{"0.5", "1"}));
  EXPECT_EQ(studies[2].labels, (std::vector<std::string>{"0.5", "0"}));
  // Each step_length has its own chain 1 -> 0.5 -> 0.
  const std::vector<int> pred = {-1, 0, 1, -1, 3, 4};
  for (size_t i = 0; i < studies.size(); ++i) EXPECT_EQ(studies[i].predecessor, pred[i]) << i;
  EXPECT_EQ(studies[1].id.rfind("step_length0.5_k0.5c-", 0), 0u) << studies[1].id;
}

TEST(SweepContinuation, EveryKIsOptimizedWithTheCapacityCap) {
  const auto studies =
      expandSweep(readSweep(writeSweep("sweep_cont_map", "<strength from=\"1\" to=\"0\" step=\"0.5\" continuation=\"true\"/>")));
  ASSERT_EQ(studies.size(), 3u);
  const double expected[] = {1.0, 0.5, kContinuationZeroStrength};
  for (int i = 0; i < 3; ++i) {
    StudySpec s = readText(studies[i].studyXml, "sweep_cont_map" + std::to_string(i));
    ASSERT_TRUE(s.hasWeakness) << i;
    EXPECT_EQ(s.weakness.mode, WeaknessMode::kWeaken) << i;
    EXPECT_DOUBLE_EQ(s.weakness.strength, expected[i]) << i;
    EXPECT_TRUE(s.optimize) << i;
  }
}

TEST(SweepContinuation, IdsDifferFromTheNonContinuationOnes) {
  const auto plain = expandSweep(readSweep(writeSweep("sweep_cont_id0", "<strength>1 0.5 0</strength>")));
  const auto chain = expandSweep(readSweep(writeSweep("sweep_cont_id1", "<strength continuation=\"true\">1 0.5 0</strength>")));
  const auto off = expandSweep(readSweep(writeSweep("sweep_cont_id2", "<strength continuation=\"false\">1 0.5 0</strength>")));
  ASSERT_EQ(plain.size(), 3u);
  ASSERT_EQ(chain.size(), 3u);
  std::set<std::string> ids;
  for (int i = 0; i < 3; ++i) {
    ids.insert(plain[i].id);
    ids.insert(chain[i].id);
    EXPECT_EQ(off[i].id, plain[i].id);
    EXPECT_EQ(plain[i].predecessor, -1);
  }
  EXPECT_EQ(ids.size(), 6u);
}

TEST(SweepContinuation, BadFlagIsALocatedError) {
  const std::string file = writeSweep("sweep_cont_bad", "<strength continuation=\"yes\">1 0</strength>");
  try {
    readSweep(file);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("true or false"), std::string::npos) << e.what();
    EXPECT_EQ(e.loc().line, 4);
  }
}

TEST(SweepContinuation, SeedingSetsExactValuesClampedToTheBounds) {
  const auto studies =
      expandSweep(readSweep(writeSweep("sweep_cont_seed", "<strength continuation=\"true\">1 0.5</strength>")));
  // s inside its bounds [0.03, 0.12] (a value with all 17 digits), x_oto below [-0.22, -0.10],
  // c_y above [0.5, 2.5].
  const double s = 0.071234567890123456;
  const std::string xml = seededStudyXml(studies[1].studyXml, {{"s", s}, {"x_oto", -0.3}, {"c_y", 9.0}});
  StudySpec spec = readText(xml, "sweep_cont_seed");
  EXPECT_EQ(spec.planner.getDouble("s", 0), s);
  EXPECT_EQ(spec.planner.getDouble("x_oto", 0), -0.22);
  EXPECT_EQ(spec.planner.getDouble("c_y", 0), 2.5);
  EXPECT_EQ(spec.planner.getDouble("v_oto", 0), 1.2);  // not in p: the base value
  EXPECT_EQ(seededStudyXml(studies[1].studyXml, {}), studies[1].studyXml);
  // p_final of the predecessor's summary; none without an optimization or a summary.
  StudySummary done;
  done.optimization.emplace().pFinal = {{"x_oto", -0.1}, {"s", 0.05}};
  EXPECT_EQ(finalParameters(done), done.optimization->pFinal);
  done.optimization.reset();
  EXPECT_TRUE(finalParameters(done).empty());
  EXPECT_TRUE(finalParameters(std::nullopt).empty());
}

// Setting variables (docs/study.md, "Variable settings"): a planner setting goes to
// <planner>, a dotted pipeline one to <pipeline><group><name>, clamped into its
// <pipeline><bounds><group><name>.
TEST(SweepContinuation, SeedingSetsPlannerAndPipelineSettingVariables) {
  const auto studies =
      expandSweep(readSweep(writeSweep("sweep_cont_settings", "<strength continuation=\"true\">1 0.5</strength>")));
  std::string base = studies[1].studyXml;
  ASSERT_NE(base.find("</pipeline>"), std::string::npos);
  base.insert(base.find("</pipeline>"), "<bounds><ik><trunk_pitch>-0.1 0.2</trunk_pitch></ik></bounds>");
  const std::string xml =
      seededStudyXml(base, {{"step_length", 0.55}, {"ik.trunk_pitch", 0.5}, {"foot.pitch_to", -0.7}});
  StudySpec spec = readText(xml, "sweep_cont_settings");
  EXPECT_EQ(spec.planner.getDouble("step_length", 0), 0.55);
  EXPECT_EQ(spec.pipeline.getDouble("ik.trunk_pitch", 0), 0.2);  // clamped into its bounds
  EXPECT_EQ(spec.pipeline.getDouble("foot.pitch_to", 0), -0.7);
  EXPECT_EQ(spec.pipeline.getString("bounds.ik.trunk_pitch", ""), "-0.1 0.2");
}

}  // namespace
}  // namespace gaitapp
