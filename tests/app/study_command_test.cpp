// `gaitapp STUDY.xml` end to end on the bundled default study, and its bad inputs.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/io/table.h"
#include "test_support.h"

namespace gaitapp {
namespace {

// lo <= summary[key] <= hi.
void expectWithin(const nlohmann::json& summary, const char* key, double lo, double hi) {
  const double v = summary[key].get<double>();
  EXPECT_GE(v, lo) << key;
  EXPECT_LE(v, hi) << key;
}

namespace fs = std::filesystem;

const std::string kStudy = test::sourceDir() + "/examples/normal_gait/study.xml";

TEST(StudyCommand, DefaultStudyWritesEveryOutput) {
  std::string out = test::tempDir("study");
  auto r = test::runGaitapp({kStudy, "--out", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* f : {"motion.mot", "com.sto", "angular_momentum.sto", "joint_torques.sto", "muscle_forces.sto",
                        "activations.sto", "grf.mot", "external_loads.xml"})
    EXPECT_TRUE(fs::exists(out + "/normal/" + f)) << f;
  // motion.mot has every model coordinate, in degrees, and one cycle of frames.
  Table mot = readStorage(out + "/normal/motion.mot");
  EXPECT_TRUE(mot.inDegrees());
  EXPECT_EQ(mot.ncol(), 29);
  Table forces = readStorage(out + "/normal/muscle_forces.sto");
  EXPECT_EQ(forces.ncol(), 86);
  EXPECT_EQ(forces.nrow(), mot.nrow());

  auto j = nlohmann::json::parse(test::slurp(out + "/summary.json"));
  const auto& n = j["normal"];
  for (const char* k : {"speed_m_s", "cycle_time_s", "step_length_m", "step_width_m", "stance_fraction",
                        "hip_flexion_range_deg", "knee_peak_flexion_deg", "ankle_range_deg", "pelvis_list_range_deg",
                        "thorax_frontal_range_deg", "frontal_angular_momentum_p2p",
                        "peak_hip_abduction_moment_nm_per_kg", "max_pelvis_residual_force_n",
                        "max_pelvis_residual_moment_nm", "com_max_error_m", "angular_momentum_max_rel_error",
                        "stance_foot_max_slip_m", "max_reserve_torque_nm", "muscle_force_integral_ns", "wall_s"})
    EXPECT_TRUE(n.contains(k)) << k;
  // The motion follows its plan: COG within 1 mm, stance feet within 1 mm, planned angular
  // momentum within 1 %; the gait's timing is a walk.
  EXPECT_LE(n["com_max_error_m"].get<double>(), 1e-3);
  EXPECT_LE(n["stance_foot_max_slip_m"].get<double>(), 1e-3);
  EXPECT_LE(n["angular_momentum_max_rel_error"].get<double>(), 0.01);
  expectWithin(n, "speed_m_s", 1.1, 1.5);
  expectWithin(n, "stance_fraction", 0.58, 0.65);
  // Issue 5's "looks like normal walking" and dynamic-consistency criteria.
  expectWithin(n, "knee_peak_flexion_deg", 50, 70);
  expectWithin(n, "ankle_range_deg", 20, 35);
  expectWithin(n, "hip_flexion_range_deg", 35, 50);
  EXPECT_LE(n["thorax_frontal_range_deg"].get<double>(), 6);
  EXPECT_LE(n["max_pelvis_residual_force_n"].get<double>(), 0.01 * 75.1646 * 9.80665);
  EXPECT_LE(n["max_pelvis_residual_moment_nm"].get<double>(), 2);
  EXPECT_LE(n["max_reserve_fraction_of_peak_torque"].get<double>(), 0.05);
  EXPECT_EQ(n["muscle_force_integral_ns"].size(), 86u);
  fs::remove_all(out);
}

// A copy of the default study with one substitution, in its own folder.
std::string badStudy(const std::string& tag, const std::string& from, const std::string& to) {
  std::string dir = test::tempDir(tag);
  std::string s = test::slurp(kStudy);
  auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  if (p != std::string::npos) s.replace(p, from.size(), to);
  std::ofstream(dir + "/study.xml") << s;
  return dir;
}

void expectStudyError(const std::string& dir, const std::string& fragment, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {dir + "/study.xml", "--out", dir + "/out"};
  args.insert(args.end(), extra.begin(), extra.end());
  auto r = test::runGaitapp(args);
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("study.xml:"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/out/summary.json"));
  fs::remove_all(dir);
}

TEST(StudyBadInput, UnknownPlanner) {
  expectStudyError(badStudy("s_planner", "type=\"eipm\"", "type=\"lipm\""), "unknown planner 'lipm'");
}

TEST(StudyBadInput, ParameterOutsideBounds) {
  expectStudyError(badStudy("s_bounds", "<v_oto>1.19</v_oto>", "<v_oto>9.0</v_oto>"), "outside its bounds");
}

TEST(StudyBadInput, NegativeStepLength) {
  expectStudyError(badStudy("s_step", "<step_length>0.56</step_length>", "<step_length>-0.56</step_length>"),
                   "step_length");
}

TEST(StudyBadInput, MissingModel) {
  expectStudyError(badStudy("s_model", "<output>", "<model>no_such_model.osim</model>\n  <output>"),
                   "no_such_model.osim");
}

TEST(StudyBadInput, UnknownElement) {
  expectStudyError(badStudy("s_elem", "<sample_rate>", "<sample_rat>100</sample_rat>\n  <sample_rate>"),
                   "unknown element");
}

// Misspelt settings are errors, not silently ignored defaults: in the planner (checked
// against the settings the planner declares), in <pipeline>, and in an objective.
TEST(StudyBadInput, UnknownPlannerSetting) {
  expectStudyError(badStudy("s_psetting", "<height>", "<hieght>0.93</hieght>\n    <height>"),
                   "unknown element <hieght> in <planner type=\"eipm\">");
}

TEST(StudyBadInput, BoundsOfAPlannerSettingThatIsNoParameter) {
  expectStudyError(badStudy("s_pbounds", "<height>", "<bounds><mass>70 80</mass></bounds>\n    <height>"),
                   "names 'mass', which is not a variable; variables: x_oto, x_hr, x_oic, v_oto, s, c_y, height");
}

TEST(StudyBadInput, UnknownPipelineSetting) {
  expectStudyError(badStudy("s_pipe", "<clearance>", "<clearence>0.01</clearence><clearance>"),
                   "unknown element <foot.clearence> in <pipeline>");
}

TEST(StudyCommand, EmptyGroupOfKnownSettingsIsAccepted) {
  std::string dir = badStudy("s_emptygroup", "<pipeline>", "<pipeline><ik/>");
  auto r = test::runGaitapp({dir + "/study.xml", "--out", dir + "/out", "--no-report"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  fs::remove_all(dir);
}

TEST(StudyBadInput, UnknownObjectiveSetting) {
  std::string dir = test::tempDir("s_objsetting");
  std::string s = test::slurp(test::sourceDir() + "/examples/gmed_weakness/study.xml");
  const std::string from = "<objective type=\"muscle_force_integral\" weight=\"1\"/>";
  ASSERT_NE(s.find(from), std::string::npos);
  s.replace(s.find(from), from.size(),
            "<objective type=\"muscle_force_integral\" weight=\"1\"><musles>glut_med*</musles></objective>");
  std::ofstream(dir + "/study.xml") << s;
  expectStudyError(dir, "unknown element <musles> in <objective type=\"muscle_force_integral\">");
}

TEST(StudyBadInput, UnwritableOutputFolder) {
  std::string dir = badStudy("s_out", "<sample_rate>", "<sample_rate>");
  std::ofstream(dir + "/blocker") << "a file where the output folder should be";
  auto r = test::runGaitapp({dir + "/study.xml", "--out", dir + "/blocker/out"});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("blocker"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gaitapp

namespace gaitapp {
namespace {

// Two runs of the same study give byte-identical data files (summary.json differs only in
// its timing fields, which are documented as the exception).
TEST(StudyCommand, TwoRunsGiveByteIdenticalDataFiles) {
  std::string a = test::tempDir("twice_a"), b = test::tempDir("twice_b");
  ASSERT_EQ(test::runGaitapp({kStudy, "--out", a, "--no-report"}).exitCode, 0);
  ASSERT_EQ(test::runGaitapp({kStudy, "--out", b, "--no-report"}).exitCode, 0);
  int files = 0;
  for (const auto& e : fs::directory_iterator(a + "/normal")) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(test::slurp(e.path().string()), test::slurp(b + "/normal/" + name)) << name;
    ++files;
  }
  EXPECT_EQ(files, 8);  // the six tables, grf.mot and external_loads.xml
  auto ja = nlohmann::json::parse(test::slurp(a + "/summary.json")), jb = nlohmann::json::parse(test::slurp(b + "/summary.json"));
  for (auto* j : {&ja, &jb}) {
    j->erase("wall_s");
    (*j)["normal"].erase("wall_s");
  }
  EXPECT_EQ(ja.dump(), jb.dump());
  fs::remove_all(a);
  fs::remove_all(b);
}

}  // namespace
}  // namespace gaitapp
