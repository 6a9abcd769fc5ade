// The paper's experiment end to end (examples/gmed_weakness): weakening gluteus medius makes
// a waddling gait emerge (issue "Pathological gait"), checked on summary.json; and the study
// is deterministic whatever the thread count.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_support.h"

namespace gaitapp {
namespace {

namespace fs = std::filesystem;

nlohmann::json runGmed(const std::string& out, const std::string& threads) {
  auto r = test::runGaitapp({test::sourceDir() + "/examples/gmed_weakness/study.xml", "--out", out, "--threads",
                             threads, "--no-report"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  std::ifstream in(out + "/summary.json");
  std::stringstream ss;
  ss << in.rdbuf();
  return nlohmann::json::parse(ss.str());
}

TEST(GmedStudy, WaddlingEmerges) {
  std::string out = test::tempDir("gmed");
  auto j = runGmed(out, "2");
  const auto& n = j["normal"];
  const auto& p = j["pathological"];
  const auto& o = j["optimization"];
  // Much less gluteus medius force.
  double f0 = o["weakened_force_integral_initial_ns"], f1 = o["weakened_force_integral_final_ns"];
  std::printf("GMED force integral %.1f -> %.1f N s; thorax range %.2f -> %.2f deg; lean %.2f -> %.2f deg; "
              "frontal L p-p %.3f -> %.3f; hip abduction %.3f -> %.3f N m/kg\n",
              f0, f1, n["thorax_frontal_range_deg"].get<double>(), p["thorax_frontal_range_deg"].get<double>(),
              n["thorax_lean_toward_stance_deg"].get<double>(), p["thorax_lean_toward_stance_deg"].get<double>(),
              n["frontal_angular_momentum_p2p"].get<double>(), p["frontal_angular_momentum_p2p"].get<double>(),
              n["peak_hip_abduction_moment_nm_per_kg"].get<double>(), p["peak_hip_abduction_moment_nm_per_kg"].get<double>());
  EXPECT_LE(f1, 0.4 * f0);
  // Trunk lateral tilt: small in the normal gait, large and toward the stance leg after.
  EXPECT_LE(n["thorax_frontal_range_deg"].get<double>(), 6.0);
  EXPECT_GE(p["thorax_frontal_range_deg"].get<double>(), 9.0);
  EXPECT_GT(p["thorax_lean_toward_stance_deg"].get<double>(), 0.0);
  // Larger frontal angular momentum; smaller hip abduction moment.
  EXPECT_GE(p["frontal_angular_momentum_p2p"].get<double>(), 1.5 * n["frontal_angular_momentum_p2p"].get<double>());
  EXPECT_LE(p["peak_hip_abduction_moment_nm_per_kg"].get<double>(),
            0.7 * n["peak_hip_abduction_moment_nm_per_kg"].get<double>());
  // Both gaits still follow their plans.
  // Reserves within 5 % of each joint's peak torque, and the ground force split leaves a
  // pelvis residual force under 1 % of body weight and a residual moment under 2 N m (the
  // planned ZMP stays inside the double-support polygon: the zmp_support constraint).
  EXPECT_LE(p["max_reserve_fraction_of_peak_torque"].get<double>(), 0.05);
  EXPECT_LE(p["max_pelvis_residual_force_n"].get<double>(), 0.01 * 75.1646 * 9.80665);
  EXPECT_LE(p["max_pelvis_residual_moment_nm"].get<double>(), 2.0);
  EXPECT_LE(n["max_pelvis_residual_moment_nm"].get<double>(), 2.0);
  // The optimizer stays where the planner has a plan: no "input" failures.
  EXPECT_FALSE(o["failure_causes"].contains("input")) << o["failure_causes"].dump();
  EXPECT_GE(o["constraints"]["zmp_support"]["final"].get<double>(), -1e-4);
  EXPECT_LE(p["com_max_error_m"].get<double>(), 1e-3);
  EXPECT_LE(p["stance_foot_max_slip_m"].get<double>(), 1e-3);
  // Every frame's ground-force split converged (before the contact split's guard against a
  // rounding-level release, its active set cycled to the iteration limit at t = 0.24 s of this
  // optimum: warnings 1).
  EXPECT_EQ(n["warnings"].get<int>(), 0);
  EXPECT_EQ(p["warnings"].get<int>(), 0);
  for (const char* f : {"pathological/motion.mot", "pathological/muscle_forces.sto", "optimization.sto"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  fs::remove_all(out);
}

TEST(GmedStudy, SameResultWithOneAndTwoThreads) {
  std::string a = test::tempDir("gmed1"), b = test::tempDir("gmed2");
  auto ja = runGmed(a, "1");
  auto jb = runGmed(b, "2");
  EXPECT_EQ(ja["optimization"]["p_final"].dump(), jb["optimization"]["p_final"].dump());
  EXPECT_EQ(ja["optimization"]["objective_final"].dump(), jb["optimization"]["objective_final"].dump());
  EXPECT_EQ(ja["pathological"]["muscle_force_integral_ns"].dump(), jb["pathological"]["muscle_force_integral_ns"].dump());
  fs::remove_all(a);
  fs::remove_all(b);
}

}  // namespace
}  // namespace gaitapp

namespace gaitapp {
namespace {

// Ctrl-C during the optimization: the run stops after the current iteration, writes complete
// files (no temporary left behind), and exits with 130.
TEST(GmedStudy, InterruptStopsCleanlyWithCompleteFiles) {
  std::string out = test::tempDir("gmed_int");
  const char* exe = std::getenv("GAITAPP_EXE");
  std::string bin = exe ? exe : std::string(GAITAPP_BINARY_DIR) + "/app/gaitapp";
  std::string cmd = "'" + bin + "' '" + test::sourceDir() + "/examples/gmed_weakness/study.xml' --out '" + out +
                    "' --no-report --threads 1 >'" + out + ".log' 2>&1 & pid=$!; "
                    "for i in $(seq 1 200); do grep -q 'iter   1' '" + out + ".log' && break; sleep 0.05; done; "
                    "kill -INT $pid; wait $pid; echo $? >'" + out + ".rc'";
  std::ofstream(out + ".sh") << cmd << "\n";
  ASSERT_NE(std::system(("bash '" + out + ".sh'").c_str()), -1);
  std::ifstream rc(out + ".rc");
  int code = -1;
  rc >> code;
  std::ifstream logf(out + ".log");
  std::stringstream log;
  log << logf.rdbuf();
  EXPECT_EQ(code, 130) << log.str();
  EXPECT_NE(log.str().find("interrupted"), std::string::npos) << log.str();
  // Complete outputs, and nothing temporary left in the folder.
  auto j = nlohmann::json::parse([&] {
    std::ifstream in(out + "/summary.json");
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }());
  EXPECT_NE(j["optimization"]["status"].get<std::string>().find("interrupted"), std::string::npos);
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    std::string name = e.path().filename().string();
    EXPECT_EQ(name.find(".tmp"), std::string::npos) << name;
  }
  fs::remove_all(out);
  fs::remove(out + ".log");
  fs::remove(out + ".rc");
  fs::remove(out + ".sh");
}

}  // namespace
}  // namespace gaitapp
