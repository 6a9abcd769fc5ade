// Settings as optimization variables (core/study/setting_variables.h): every setting the eipm
// planner and the pipeline table declare variable can be bounded in a study, its unit and
// bounds reach the optimizer's variables, unknown or fixed settings are refused at their
// line with the list of variables, an evaluation at the initial settings equals the base
// pipeline's bit for bit, and a changed setting changes the evaluated gait and the planner's
// constraints.
#include "core/study/setting_variables.h"

#include <gtest/gtest.h>

#include "core/gait/pipeline_settings_table.h"
#include "core/study/study_compile.h"
#include "test_support.h"

namespace gaitapp {
namespace {

const std::string kFile = "/tmp/gaitapp_setting_variables_test.xml";

// The GMED effort study's planner (cosine height profile) with `bounds` added to its
// <bounds>, and `pipeline` as the <pipeline> content.
std::string study(const std::string& bounds, const std::string& pipeline) {
  return "<GaitStudy name=\"t\">\n<planner type=\"eipm\">\n"
         "<height>0.94</height><vertical_amplitude>0.02</vertical_amplitude><step_length>0.52</step_length>\n"
         "<pivot_height>0.15</pivot_height><x_oto>-0.14</x_oto><x_hr>0.14</x_hr><x_oic>0.28</x_oic>\n"
         "<v_oto>1.2</v_oto><s>0.065</s><c_y>1.0</c_y>\n<bounds>\n" +
         bounds + "</bounds>\n</planner>\n<pipeline><foot><clearance>0.01</clearance><apex_time>0.15</apex_time>" +
         "<tip_roll>0.6</tip_roll><l_s>0.3</l_s></foot>\n" + pipeline + "</pipeline>\n</GaitStudy>\n";
}

std::unique_ptr<const Study> compiled(const std::string& bounds, const std::string& pipeline) {
  return compileStudy(parseStudy(study(bounds, pipeline), kFile), test::builtinRegistry());
}

TEST(SettingVariables, EveryDeclaredSettingCanBeBoundedAndKeepsItsUnit) {
  // Every variable of the planner and of the pipeline table, each bounded around its value.
  std::string planner, pipeline = "<bounds>";
  const auto probe = compiled("", "");
  for (const PlanParameter& v : probe->planner->variableSettings())
    planner += "<" + v.name + ">" + formatDouble(std::max(v.lower, v.value - 0.01)) + " " +
               formatDouble(std::min(v.upper, v.value + 0.01)) + "</" + v.name + ">\n";
  int npipe = 0;
  PipelineSettings s = probe->healthy->settings();
  for (const PipelineSettingDef& d : pipelineSettingTable()) {
    if (!d.variable) continue;
    const std::string key = d.key, group = key.substr(0, key.find('.')), name = key.substr(key.find('.') + 1);
    const double v = d.field(s);
    pipeline += "<" + group + "><" + name + ">" + formatDouble(std::max(d.lower, v - 0.01)) + " " +
                formatDouble(std::min(d.upper, v + 0.01)) + "</" + name + "></" + group + ">";
    ++npipe;
  }
  pipeline += "</bounds>\n";
  const auto st = compiled(planner, pipeline);
  const size_t nplanner = probe->planner->variableSettings().size();
  ASSERT_EQ(st->variables.size(), nplanner + npipe);
  EXPECT_GE(nplanner, 4u);  // height, step_length, pivot_height, vertical_amplitude
  EXPECT_GE(npipe, 10);
  const std::vector<PlanParameter> x = optimizationParameters(*st->planner, st->variables);
  ASSERT_EQ(x.size(), 6 + st->variables.size());
  EXPECT_EQ(x[6].name, "height");
  EXPECT_EQ(x[6].unit, "m");
  for (const SettingVariable& v : st->variables) {
    EXPECT_LT(v.param.lower, v.param.upper) << v.key;
    EXPECT_GE(v.param.value, v.param.lower) << v.key;
    EXPECT_LE(v.param.value, v.param.upper) << v.key;
    EXPECT_FALSE(v.param.unit.empty()) << v.key;
  }
  const auto trunk = std::find_if(st->variables.begin(), st->variables.end(),
                                  [](const SettingVariable& v) { return v.key == "ik.trunk_pitch"; });
  ASSERT_NE(trunk, st->variables.end());
  EXPECT_EQ(trunk->param.unit, "rad");
  EXPECT_EQ(trunk->owner, SettingVariable::Owner::kPipeline);
}

TEST(SettingVariables, UnknownAndFixedSettingsAreRefusedAtTheirLineWithTheVariables) {
  const std::string planner = test::inputErrorOf([] { compiled("<mass>70 80</mass>\n", ""); });
  EXPECT_NE(planner.find(kFile + ":7: <bounds.mass>: <bounds> of <planner type=\"eipm\"> names 'mass', which is not a "
                                 "variable; variables: x_oto, x_hr, x_oic, v_oto, s, c_y, height, step_length"),
            std::string::npos)
      << planner;
  const std::string fixed = test::inputErrorOf([] { compiled("", "<bounds><foot>\n<half_width>0.03 0.05</half_width></foot></bounds>"); });
  EXPECT_NE(fixed.find(":11: <bounds.foot.half_width>: <bounds> of <pipeline> names 'foot.half_width'"), std::string::npos)
      << fixed;
  EXPECT_NE(fixed.find("variables: foot.clearance, foot.pitch_ic"), std::string::npos) << fixed;
  const std::string range = test::inputErrorOf([] { compiled("<step_length>0.1 0.6</step_length>\n", ""); });
  EXPECT_NE(range.find(":7: <bounds.step_length>: bounds of step_length [0.1, 0.6] leave its range [0.2, 1.2] m"),
            std::string::npos)
      << range;
  const std::string excludes = test::inputErrorOf([] { compiled("", "<bounds><ik><trunk_pitch>0.1 0.2</trunk_pitch></ik></bounds>"); });
  EXPECT_NE(excludes.find("ik.trunk_pitch = 0 (its setting or default) is outside its bounds [0.1, 0.2] rad"),
            std::string::npos)
      << excludes;
  // The arc profile's settings are not variables of a cosine profile.
  const std::string arc = test::inputErrorOf([] { compiled("<vertical_radius>1 2</vertical_radius>\n", ""); });
  EXPECT_NE(arc.find("names 'vertical_radius', which is not a variable"), std::string::npos) << arc;
}

TEST(SettingVariables, AtTheInitialSettingsTheEvaluationIsTheBasePipelinesBitForBit) {
  const auto st = compiled("<step_length>0.45 0.6</step_length>\n",
                           "<bounds><ik><trunk_pitch>-0.2 0.2</trunk_pitch></ik><foot><pitch_to>-0.9 -0.3</pitch_to></foot>"
                           "</bounds>");
  ASSERT_EQ(st->variables.size(), 3u);
  const std::vector<PlanParameter> vars = optimizationParameters(*st->planner, st->variables);
  Eigen::VectorXd x(vars.size());
  for (size_t i = 0; i < vars.size(); ++i) x[i] = vars[i].value;
  PipelineWorkspace ws(*st->healthy);
  const GaitResult base = st->healthy->evaluate(x.head(6), ws);
  const GaitResult viaCopy = evaluateWithSettings(*st->healthy, st->variables, x, ws);
  ASSERT_EQ(base.nframe(), viaCopy.nframe());
  EXPECT_EQ(0, std::memcmp(base.motion.q.data(), viaCopy.motion.q.data(), sizeof(double) * base.motion.q.size()));
  EXPECT_EQ(0, std::memcmp(base.muscleForce.data(), viaCopy.muscleForce.data(), sizeof(double) * base.muscleForce.size()));
  ASSERT_EQ(viaCopy.p.size(), x.size());
  EXPECT_EQ(viaCopy.parameterNames.back(), "ik.trunk_pitch");
  EXPECT_EQ(viaCopy.parameterNames[6], "step_length");
}

TEST(SettingVariables, AChangedSettingChangesTheGaitAndTheConstraints) {
  const auto st = compiled("<step_length>0.45 0.6</step_length>\n",
                           "<bounds><ik><trunk_pitch>-0.2 0.2</trunk_pitch></ik></bounds>");
  const std::vector<PlanParameter> vars = optimizationParameters(*st->planner, st->variables);
  Eigen::VectorXd x(vars.size());
  for (size_t i = 0; i < vars.size(); ++i) x[i] = vars[i].value;
  PipelineWorkspace ws(*st->healthy);
  Eigen::VectorXd y = x;
  y[6] = 0.55;   // step_length
  y[7] = 0.12;   // ik.trunk_pitch: lean back
  const GaitResult a = evaluateWithSettings(*st->healthy, st->variables, x, ws);
  const GaitResult b = evaluateWithSettings(*st->healthy, st->variables, y, ws);
  EXPECT_DOUBLE_EQ(a.stepLength, 0.52);
  EXPECT_DOUBLE_EQ(b.stepLength, 0.55);
  const int lumbar = st->model->coordinateIndex("lumbar_extension");
  const double meanA = a.motion.q.col(lumbar).mean(), meanB = b.motion.q.col(lumbar).mean();
  EXPECT_GT(meanB - meanA, 0.03) << meanA << " -> " << meanB;  // the trunk follows its new target
  // The planner's constraints are those of the planner with x's step length.
  const OuterConstraints c = settingConstraints(*st->planner, st->variables);
  Eigen::VectorXd ga, gb, gPlanner;
  c.values(x, ga);
  c.values(y, gb);
  st->planner->constraintValues(x.head(6), gPlanner);
  ASSERT_EQ(ga.size(), gPlanner.size());
  EXPECT_EQ(ga, gPlanner);
  const int msBeforeTo = 4;
  ASSERT_EQ(c.info[msBeforeTo].name, "ms_before_to");
  EXPECT_GT(std::abs(gb[msBeforeTo] - ga[msBeforeTo]), 1e-3);
}

}  // namespace
}  // namespace gaitapp

namespace gaitapp {
namespace {

// A fixed pipeline setting of the table reaches the pipeline: the contact split's band
// (docs/gait_pipeline.md, "Continuous split"; default 1 cm).
TEST(SettingVariables, ContactHeightReachesTheSplit) {
  EXPECT_DOUBLE_EQ(compiled("", "")->healthy->settings().contact.contactHeight, 0.01);
  EXPECT_DOUBLE_EQ(compiled("", "<contact><height>0.015</height></contact>")->healthy->settings().contact.contactHeight,
                   0.015);
}

}  // namespace
}  // namespace gaitapp
