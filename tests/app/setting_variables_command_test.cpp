// `gaitapp STUDY.xml` with settings as optimization variables (issue 18, point 1) and
// feasibility as a result (point 2), on reduced studies (1-2 optimizer iterations).
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_support.h"

namespace gaitapp {
namespace {

namespace fs = std::filesystem;

// examples/weakness_sweep/study.xml (p, step_length and ik.trunk_pitch vary) with `iterations`
// optimizer iterations and `weakness` as its <weakness> content, in a fresh folder.
std::string reducedStudy(const std::string& tag, int iterations, const std::string& weakness) {
  const std::string dir = test::tempDir(tag);
  std::string s = test::slurp(test::sourceDir() + "/examples/weakness_sweep/study.xml");
  s = test::replaced(s, "<max_iterations>25</max_iterations>", "<max_iterations>" + std::to_string(iterations) + "</max_iterations>");
  s = test::replaced(s, "<output>../../out/weakness_effort</output>", "");
  const size_t a = s.find("<weakness>"), b = s.find("</weakness>");
  s = s.substr(0, a) + "<weakness>" + weakness + s.substr(b);
  std::ofstream(dir + "/study.xml") << s;
  return dir;
}

nlohmann::json summaryOf(const std::string& dir) { return nlohmann::json::parse(test::slurp(dir + "/summary.json")); }

// optimization.sto without its elapsed_s column (the last).
std::string withoutElapsed(const std::string& sto) {
  std::string out, line;
  std::istringstream in(sto);
  while (std::getline(in, line)) out += line.substr(0, line.rfind('\t')) + "\n";
  return out;
}

TEST(SettingVariablesCommand, TheOptimizerVariesDeclaredSettingsTheSameForOneAndTwoThreads) {
  const std::string dir = reducedStudy("setvar_threads", 2, "<muscles>glut_med*_r glut_med*_l</muscles><mode>weaken</mode><strength>0.6</strength>");
  const auto one = test::runGaitapp({dir + "/study.xml", "--out", dir + "/t1", "--threads", "1", "--no-report"});
  ASSERT_EQ(one.exitCode, 0) << one.err;
  const auto two = test::runGaitapp({dir + "/study.xml", "--out", dir + "/t2", "--threads", "2", "--no-report"});
  ASSERT_EQ(two.exitCode, 0) << two.err;
  const nlohmann::json s1 = summaryOf(dir + "/t1"), s2 = summaryOf(dir + "/t2");
  const nlohmann::json& opt = s1["optimization"];
  // The variables: p, then the planner's and the pipeline's settings, each in p_initial and p_final.
  for (const char* name : {"x_oto", "c_y", "step_length", "ik.trunk_pitch"}) {
    EXPECT_TRUE(opt["p_initial"].contains(name)) << name;
    EXPECT_TRUE(opt["p_final"].contains(name)) << name;
  }
  EXPECT_EQ(opt["p_initial"]["step_length"].get<double>(), 0.52);
  EXPECT_EQ(opt["p_initial"]["ik.trunk_pitch"].get<double>(), 0.0);
  EXPECT_GE(opt["p_final"]["step_length"].get<double>(), 0.45);
  EXPECT_LE(opt["p_final"]["step_length"].get<double>(), 0.62);
  // The optimizer moved the settings (finite-difference gradients see them).
  EXPECT_NE(opt["p_final"]["ik.trunk_pitch"].get<double>(), 0.0);
  // The reported gait is the one at p_final: its step length is the variable's value.
  EXPECT_EQ(s1["pathological"]["step_length_m"].get<double>(), opt["p_final"]["step_length"].get<double>());
  EXPECT_TRUE(opt.contains("failed_evaluations"));
  EXPECT_TRUE(opt.contains("failure_causes"));
  // Deterministic for any thread count.
  EXPECT_EQ(s1["optimization"]["p_final"], s2["optimization"]["p_final"]);
  EXPECT_EQ(s1["pathological"]["muscle_force_integral_ns"], s2["pathological"]["muscle_force_integral_ns"]);
  const std::string sto = test::slurp(dir + "/t1/optimization.sto");
  EXPECT_NE(sto.find("\tstep_length\tik.trunk_pitch\tobjective"), std::string::npos);
  EXPECT_EQ(withoutElapsed(sto), withoutElapsed(test::slurp(dir + "/t2/optimization.sto")));
  EXPECT_EQ(test::slurp(dir + "/t1/pathological/motion.mot"), test::slurp(dir + "/t2/pathological/motion.mot"));
  fs::remove_all(dir);
}

TEST(SettingVariablesCommand, AnInfeasibleGaitIsAResultWithItsJointsAndExitStatus0) {
  // Vasti at 0.1 % of their force after one iteration: the knees' torque comes from reserves.
  const std::string dir = reducedStudy("setvar_infeasible", 1, "<muscles>vas_*_r vas_*_l</muscles><mode>weaken</mode><strength>0.001</strength>");
  const auto r = test::runGaitapp({dir + "/study.xml", "--out", dir + "/out", "--threads", "2", "--no-report"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("status: infeasible (pathological gait)"), std::string::npos) << r.out;
  const nlohmann::json s = summaryOf(dir + "/out");
  EXPECT_EQ(s["status"], "infeasible");
  EXPECT_EQ(s["feasibility"]["gait"], "pathological");
  bool knee = false;
  // Keyed by the joint (reserves) or the quantity (pelvis residuals).
  for (const auto& [key, v] : s["feasibility"]["violations"].items()) {
    EXPECT_GT(v["amount"].get<double>(), v["limit"].get<double>());
    if (v["quantity"] == "reserve_fraction" && v["joint"].get<std::string>().rfind("knee_angle", 0) == 0) {
      knee = true;
      EXPECT_EQ(key, v["joint"]);
      EXPECT_GT(v["peak_torque_nm"].get<double>(), 0);
      EXPECT_NE(r.out.find(key + ": reserves"), std::string::npos) << r.out;
    }
  }
  EXPECT_TRUE(knee) << s["feasibility"].dump();
  // The files are still written, and the signature names the group.
  EXPECT_TRUE(fs::exists(dir + "/out/pathological/motion.mot"));
  EXPECT_TRUE(fs::exists(dir + "/out/optimization.sto"));
  EXPECT_EQ(s["signature"]["group"], "vasti");
  EXPECT_TRUE(s["signature"]["pathological"].contains("loading_response_peak_knee_extension_moment_nm"));
  // The healthy normal gait of the same study is feasible.
  const auto n = test::runGaitapp({test::sourceDir() + "/examples/normal_gait/study.xml", "--out", dir + "/normal", "--no-report"});
  ASSERT_EQ(n.exitCode, 0) << n.err;
  EXPECT_EQ(summaryOf(dir + "/normal")["status"], "feasible");
  EXPECT_EQ(n.out.find("status: infeasible"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gaitapp
