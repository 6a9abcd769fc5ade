// parseStudy / compileStudy: repeated elements are refused at their line, and pipeline
// settings out of range are named at their line in the study file (not at the pipeline
// stage that uses them).
#include "core/study/study_spec.h"

#include <gtest/gtest.h>

#include "core/study/study_compile.h"
#include "test_support.h"

namespace gaitapp {
namespace {

// A minimal study on the bundled model; `planner` and `rest` are spliced in. Line 1 is the
// <GaitStudy> element.
std::string study(const std::string& planner, const std::string& rest) {
  return "<GaitStudy name=\"t\">\n"
         "<planner type=\"eipm\">\n" +
         planner +
         "</planner>\n" + rest + "</GaitStudy>\n";
}

const char* const kPlanner =
    "<height>0.94</height><step_length>0.52</step_length><pivot_height>0.15</pivot_height>\n"
    "<x_oto>-0.14</x_oto><x_hr>0.14</x_hr><x_oic>0.28</x_oic><v_oto>1.2</v_oto><s>0.065</s><c_y>1.0</c_y>\n";

const std::string kFile = "/tmp/gaitapp_study_spec_test.xml";

TEST(StudySpec, ValuesKeepTheirLines) {
  const StudySpec s = parseStudy(study(kPlanner, "<sample_rate>50</sample_rate>\n<cycles>2</cycles>\n"
                                                 "<pipeline><foot><apex_time>0.2</apex_time></foot></pipeline>\n"),
                                 kFile);
  EXPECT_EQ(s.sampleRate, 50);
  EXPECT_EQ(s.sampleRateLoc.line, 6);
  EXPECT_EQ(s.cyclesLoc.line, 7);
  EXPECT_EQ(s.pipeline.locOf("foot.apex_time").line, 8);
  EXPECT_EQ(s.planner.locOf("x_oto").line, 4);
}

// <pipeline><compliant_tendons> reaches the pipeline's static optimization (default rigid).
TEST(StudySpec, CompliantTendonsFlagReachesThePipelineSettings) {
  EXPECT_FALSE(makePipelineSettings(parseStudy(study(kPlanner, ""), kFile), {}).compliantTendons);
  const StudySpec s = parseStudy(study(kPlanner, "<pipeline><compliant_tendons>true</compliant_tendons></pipeline>\n"), kFile);
  EXPECT_TRUE(makePipelineSettings(s, {}).compliantTendons);
}

TEST(StudySpec, RefusesASecondSingletonElementAtItsLine) {
  const std::string planner = test::inputErrorOf([&] { parseStudy(study(kPlanner, "<planner type=\"eipm\"/>\n"), kFile); });
  EXPECT_NE(planner.find(kFile + ":6: <planner>: duplicate <planner> (the first is at line 2)"), std::string::npos)
      << planner;
  const std::string model = test::inputErrorOf([&] {
    parseStudy("<GaitStudy>\n<model>a.osim</model>\n<model>b.osim</model>\n</GaitStudy>\n", kFile);
  });
  EXPECT_NE(model.find(kFile + ":3: <model>: duplicate <model>"), std::string::npos) << model;
  const std::string mode = test::inputErrorOf([&] {
    parseStudy(study(kPlanner, "<weakness><muscles>glut_med1_r</muscles>\n<mode>weaken</mode>\n<mode>deactivate</mode>"
                               "</weakness>\n"),
               kFile);
  });
  EXPECT_NE(mode.find(kFile + ":8: <mode>: duplicate <mode> (the first is at line 7)"), std::string::npos) << mode;
}

TEST(StudySpec, RefusesDuplicatedBoundsAndSettings) {
  const std::string bounds = test::inputErrorOf([&] {
    parseStudy(study(std::string(kPlanner) + "<bounds><x_oto>-0.3 0</x_oto>\n<x_oto>-0.2 0</x_oto></bounds>\n", ""), kFile);
  });
  EXPECT_NE(bounds.find(kFile + ":6: <x_oto>: duplicate <bounds.x_oto> (the first is at line 5)"), std::string::npos)
      << bounds;
  const std::string foot = test::inputErrorOf([&] {
    parseStudy(study(kPlanner, "<pipeline><foot><l_s>0.3</l_s>\n<l_s>0.2</l_s></foot></pipeline>\n"), kFile);
  });
  EXPECT_NE(foot.find(kFile + ":7: <l_s>: duplicate <foot.l_s>"), std::string::npos) << foot;
}

TEST(StudySpec, ObjectivesAndPluginLibrariesMayRepeat) {
  const StudySpec s = parseStudy(
      study(kPlanner, "<objectives><objective type=\"muscle_force_integral\"/>\n<objective type=\"reserve_penalty\"/>"
                      "</objectives>\n"),
      kFile);
  EXPECT_EQ(s.objectives.size(), 2u);
}

TEST(StudyCompile, FootSettingOutOfRangeNamesItsStudyLine) {
  const std::string apex = test::inputErrorOf([&] {
    compileStudy(parseStudy(study(kPlanner, "<pipeline><foot>\n<apex_time>1.5</apex_time></foot></pipeline>\n"), kFile),
                 test::builtinRegistry());
  });
  EXPECT_NE(apex.find(kFile + ":7: <foot.apex_time>: apex_time must lie in (0, 1), got 1.5"), std::string::npos) << apex;
  const std::string ls = test::inputErrorOf([&] {
    compileStudy(parseStudy(study(kPlanner, "<pipeline><foot>\n\n<l_s>-0.1</l_s></foot></pipeline>\n"), kFile),
                 test::builtinRegistry());
  });
  EXPECT_NE(ls.find(kFile + ":8: <foot.l_s>: l_s must be > 0 m"), std::string::npos) << ls;
}

TEST(StudyCompile, StepLengthOutOfRangeNamesItsStudyLine) {
  std::string planner = kPlanner;
  planner.replace(planner.find("0.52"), 4, "-0.5");
  const std::string e = test::inputErrorOf([&] { compileStudy(parseStudy(study(planner, ""), kFile), test::builtinRegistry()); });
  EXPECT_NE(e.find(kFile + ":3: <step_length>:"), std::string::npos) << e;
  EXPECT_NE(e.find("step_length"), std::string::npos) << e;
}

TEST(StudyCompile, TheFootIsMeasuredOnceForThePlannerAndBothPipelines) {
  const auto s = compileStudy(parseStudy(study(kPlanner, ""), kFile), test::builtinRegistry());
  ASSERT_TRUE(s->healthy->settings().footMeasures.has_value());
  ASSERT_TRUE(s->weakened->settings().footMeasures.has_value());
  const FootMeasures& fm = *s->healthy->settings().footMeasures;
  const FootMeasures measured = measureFoot(*s->model);
  EXPECT_EQ(fm.heel, measured.heel);
  EXPECT_EQ(fm.ball, measured.ball);
  EXPECT_EQ(s->weakened->settings().footMeasures->tip, measured.tip);
  EXPECT_FALSE(s->optimizes());
  EXPECT_FALSE(s->weakness.present);
}

}  // namespace
}  // namespace gaitapp
