// Mechanisms of the clinical studies (issue 18, examples/clinical/): the hard vertical angular
// momentum task and the whole-trunk posture targets, measured on the written files of short
// runs (normal gaits only, no optimizer). The checks are signs and ratios against the same
// study without the mechanism, not the numbers of today's normal gait (issue 17 moves them).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/io/table.h"
#include "test_support.h"

namespace gaitapp {
namespace {

namespace fs = std::filesystem;

// Runs `study` (XML text) into dir/name and returns that output folder.
std::string run(const std::string& dir, const std::string& name, const std::string& study) {
  const std::string file = dir + "/" + name + ".xml";
  std::ofstream(file) << study;
  const auto r = test::runGaitapp({file, "--out", dir + "/" + name, "--no-report"});
  EXPECT_EQ(r.exitCode, 0) << name << ": " << r.err;
  return dir + "/" + name;
}

double peakAbs(const Eigen::VectorXd& v) { return v.cwiseAbs().maxCoeff(); }

// examples/normal_gait with `ik` settings in its <pipeline>.
std::string normalGaitWith(const std::string& ik) {
  std::string s = test::slurp(test::sourceDir() + "/examples/normal_gait/study.xml");
  return test::replaced(s, "<pipeline><foot>", "<pipeline><ik>" + ik + "</ik><foot>");
}

// The yaw spikes (docs/whole_body_ik.md, "Vertical angular momentum"): with the soft task the
// legs' vertical momentum is left to the ground's free moment, which the stance hip's rotators
// must pass on; the hard task turns the trunk and arms against the legs.
TEST(VerticalMomentumTask, TheHardTaskLowersTheFreeMomentAndTheHipRotationMoments) {
  const std::string dir = test::tempDir("vertical_momentum");
  const std::string soft = run(dir, "soft", normalGaitWith(""));
  const std::string hard = run(dir, "hard", normalGaitWith("<vertical_momentum_hard>true</vertical_momentum_hard>"));
  struct Peaks {
    double ly, hipRotation, freeMoment;
  };
  auto peaks = [](const std::string& out) {
    const Table l = readStorage(out + "/normal/angular_momentum.sto");
    const Table tau = readStorage(out + "/normal/joint_torques.sto");
    const Table com = readStorage(out + "/normal/com.sto");
    const Eigen::VectorXd ly = l.column("L_y");
    return Peaks{ly.maxCoeff() - ly.minCoeff(),
                 std::max(peakAbs(tau.column("hip_rotation_r_moment")), peakAbs(tau.column("hip_rotation_l_moment"))),
                 peakAbs(com.column("grf_r_free_moment") + com.column("grf_l_free_moment"))};
  };
  const Peaks s = peaks(soft), h = peaks(hard);
  std::printf("L_y p-p %.3f -> %.3f kg m^2/s, hip rotation peak %.1f -> %.1f N m, free moment peak %.1f -> %.1f N m\n",
              s.ly, h.ly, s.hipRotation, h.hipRotation, s.freeMoment, h.freeMoment);
  EXPECT_LT(h.ly, 0.05);  // the task holds L_y = 0 (its plan)
  EXPECT_LT(h.ly, 0.1 * s.ly);
  EXPECT_LT(h.hipRotation, 0.7 * s.hipRotation);
  EXPECT_LT(h.freeMoment, 0.5 * s.freeMoment);
  for (const std::string& out : {soft, hard})
    EXPECT_EQ(nlohmann::json::parse(test::slurp(out + "/summary.json"))["status"], "feasible") << out;
  fs::remove_all(dir);
}

// examples/clinical/gmax.xml's normal gait (its optimizer removed) with the whole-trunk targets.
std::string gmaxNormalWith(double pitch, double roll) {
  std::string s = test::slurp(test::sourceDir() + "/examples/clinical/gmax.xml");
  s = std::regex_replace(s, std::regex("<optimizer>[\\s\\S]*</optimizer>"), "");
  s = std::regex_replace(s, std::regex("<output>[^<]*</output>"), "");
  const std::string gain = "<trunk_ground>";
  EXPECT_NE(s.find(gain), std::string::npos) << "examples/clinical/gmax.xml sets no trunk_ground";
  return test::replaced(s, gain, "<trunk_ground_pitch>" + std::to_string(pitch) + "</trunk_ground_pitch><trunk_ground_roll>" +
                                     std::to_string(roll) + "</trunk_ground_roll>" + gain);
}

// The whole trunk's pitch in ground (pelvis_tilt + lumbar_extension) follows its target, and a
// roll target leans it over the stance leg (docs/whole_body_ik.md, "Whole-trunk posture").
TEST(TrunkGroundPosture, ThePitchTargetLeansTheWholeTrunkAndTheRollTargetLeansOverTheStanceLeg) {
  const std::string dir = test::tempDir("trunk_ground");
  auto meanPitchDeg = [](const std::string& out) {
    const Table m = readStorage(out + "/normal/motion.mot");
    EXPECT_TRUE(m.inDegrees());
    return (m.column("pelvis_tilt") + m.column("lumbar_extension")).mean();
  };
  auto lean = [](const std::string& out) {
    return nlohmann::json::parse(test::slurp(out + "/summary.json"))["normal"]["thorax_lean_toward_stance_deg"].get<double>();
  };
  const double lo = -0.05, hi = 0.08;  // rad
  const std::string back = run(dir, "back", gmaxNormalWith(hi, 0)), fwd = run(dir, "forward", gmaxNormalWith(lo, 0));
  const std::string roll = run(dir, "roll", gmaxNormalWith(0, 0.06)), none = run(dir, "none", gmaxNormalWith(0, 0));
  const double dPitch = meanPitchDeg(back) - meanPitchDeg(fwd), target = (hi - lo) * 180 / M_PI;
  std::printf("whole-trunk pitch: %.2f deg for a %.2f deg change of the target; lean toward stance %.2f -> %.2f deg\n",
              dPitch, target, lean(none), lean(roll));
  EXPECT_GT(dPitch, 0.6 * target);
  EXPECT_LT(dPitch, 1.4 * target);
  EXPECT_GT(meanPitchDeg(back), meanPitchDeg(none));
  EXPECT_GT(lean(roll), lean(none) + 1.0);
  fs::remove_all(dir);
}


// The clinical studies whose criteria are met today (docs/results.md, "Pathological gaits with
// their clinical signatures"), run in full (each stalls within 20 iterations, 5-10 s with 2
// threads): what they show, with margins; the rest of point 3 waits for issue 17's normal gait.
nlohmann::json clinical(const std::string& dir, const std::string& name) {
  std::string s = test::slurp(test::sourceDir() + "/examples/clinical/" + name + ".xml");
  s = std::regex_replace(s, std::regex("<output>[^<]*</output>"), "");
  const std::string file = dir + "/" + name + ".xml";
  std::ofstream(file) << s;
  const auto r = test::runGaitapp({file, "--out", dir + "/" + name, "--threads", "2", "--no-report"});
  EXPECT_EQ(r.exitCode, 0) << name << ": " << r.err;
  return nlohmann::json::parse(test::slurp(dir + "/" + name + "/summary.json"));
}

double percentLower(const nlohmann::json& sig, const char* key) {
  const double n = sig["normal"][key].get<double>(), p = sig["pathological"][key].get<double>();
  return 100 * (n - p) / n;
}

TEST(ClinicalStudies, HipAbductorsLeanOverTheStanceLegWithALowerAbductionMoment) {
  const std::string dir = test::tempDir("clinical_hip_abductors");
  const nlohmann::json s = clinical(dir, "hip_abductors");
  const nlohmann::json& sig = s["signature"];
  ASSERT_EQ(sig["group"], "hip abductors");
  const double lean = sig["pathological"]["thorax_lean_toward_stance_deg"].get<double>();
  const double lower = percentLower(sig, "peak_hip_abduction_moment_nm");
  std::printf("hip abductors: lean %.2f deg (normal %.2f), peak abduction moment %.1f %% lower, status %s\n", lean,
              sig["normal"]["thorax_lean_toward_stance_deg"].get<double>(), lower, s["status"].get<std::string>().c_str());
  EXPECT_GE(lean, 3.0);    // issue 18: >= 3 deg toward the stance leg
  EXPECT_GE(lower, 30.0);  // issue 18: >= 30 % lower
  // Dynamically consistent (the infeasibility is the hip rotators' reserves, docs/results.md).
  EXPECT_LE(s["pathological"]["max_pelvis_residual_moment_nm"].get<double>(), 2.0);
  EXPECT_LE(s["pathological"]["max_pelvis_residual_force_n"].get<double>(), 7.4);
  fs::remove_all(dir);
}

TEST(ClinicalStudies, GluteusMaximusAndHipFlexorStudiesAreFeasible) {
  const std::string dir = test::tempDir("clinical_gmax_hip_flexors");
  const nlohmann::json g = clinical(dir, "gmax"), f = clinical(dir, "hip_flexors");
  const double lower = percentLower(g["signature"], "loading_response_peak_hip_extension_moment_nm");
  std::printf("gmax: status %s, loading-response hip extension moment %.1f %% lower; hip flexors: status %s\n",
              g["status"].get<std::string>().c_str(), lower, f["status"].get<std::string>().c_str());
  EXPECT_EQ(g["status"], "feasible") << g["feasibility"].dump();
  EXPECT_EQ(f["status"], "feasible") << f["feasibility"].dump();
  EXPECT_GT(lower, 0.0);  // 31 % today (goal 30 %: docs/results.md)
  EXPECT_EQ(f["signature"]["group"], "hip flexors");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gaitapp
