// `gaitapp id` and `gaitapp so` end to end: OpenSim's files in, OpenSim's files out, and
// one clear line with a non-zero status (and no output) for each kind of bad input.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <algorithm>

#include <gtest/gtest.h>

#include "core/io/table.h"
#include "core/model/model.h"
#include "core/model/model_data.h"
#include "max_error.h"
#include "test_support.h"

namespace gaitapp {
namespace {

namespace fs = std::filesystem;

const std::string kBundled = test::sourceDir() + "/models/osim/komura2004_29dof86.osim";

// A small self-made trial on the bundled model: 21 frames of a knee swing, radians,
// one ground force on calcn_r, and a reserve actuator set.
struct Trial {
  std::string dir, motion, grf, loads, actuators;
};

Trial makeTrial(const std::string& tag) {
  Trial t;
  t.dir = test::tempDir(tag);
  t.motion = t.dir + "/motion.mot";
  t.grf = t.dir + "/grf.mot";
  t.loads = t.dir + "/loads.xml";
  t.actuators = t.dir + "/actuators.xml";
  auto r = test::runGaitapp({"inspect", kBundled});
  std::vector<std::string> coords;
  std::istringstream is(r.out.substr(r.out.find("coordinates (")));
  std::string line;
  std::getline(is, line);
  while (std::getline(is, line) && !line.empty()) coords.push_back(line.substr(2, line.find(' ', 2) - 2));
  std::ofstream m(t.motion);
  m << "Coordinates\nversion=1\nnRows=21\nnColumns=" << coords.size() + 1 << "\ninDegrees=no\nendheader\ntime";
  for (const auto& c : coords) m << '\t' << c;
  m << '\n';
  for (int f = 0; f <= 20; ++f) {
    double tt = 0.01 * f;
    m << tt;
    for (const auto& c : coords)
      m << '\t' << (c == "pelvis_ty" ? 0.95 : c == "knee_angle_r" ? -0.5 + 0.3 * std::sin(6 * tt) : 0.0);
    m << '\n';
  }
  std::ofstream g(t.grf);
  g << "grf\nversion=1\nnRows=3\nnColumns=7\ninDegrees=no\nendheader\ntime\tF_vx\tF_vy\tF_vz\tF_px\tF_py\tF_pz\n";
  for (double tt : {-0.1, 0.1, 0.3}) g << tt << "\t0\t300\t0\t0.1\t0\t0.08\n";
  std::ofstream l(t.loads);
  l << "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"40000\">\n<ExternalLoads name=\"loads\">\n<objects>\n"
       "<ExternalForce name=\"right\">\n<applied_to_body>calcn_r</applied_to_body>\n"
       "<force_expressed_in_body>ground</force_expressed_in_body>\n<point_expressed_in_body>ground</point_expressed_in_body>\n"
       "<force_identifier>F_v</force_identifier>\n<point_identifier>F_p</point_identifier>\n"
       "<data_source_name>grf</data_source_name>\n</ExternalForce>\n</objects>\n<groups/>\n"
       "<datafile>grf.mot</datafile>\n</ExternalLoads>\n</OpenSimDocument>\n";
  std::ofstream a(t.actuators);
  a << "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"40000\">\n<ForceSet name=\"reserves\">\n<objects>\n";
  for (const auto& c : coords)
    a << "<CoordinateActuator name=\"res_" << c << "\">\n<coordinate>" << c
      << "</coordinate>\n<optimal_force>100</optimal_force>\n<min_control>-1000</min_control>\n"
         "<max_control>1000</max_control>\n</CoordinateActuator>\n";
  a << "</objects>\n<groups/>\n</ForceSet>\n</OpenSimDocument>\n";
  return t;
}

// Replaces the first occurrence of `from` in a file.
void edit(const std::string& path, const std::string& from, const std::string& to) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  auto p = s.find(from);
  ASSERT_NE(p, std::string::npos) << from;
  s.replace(p, from.size(), to);
  std::ofstream(path) << s;
}

void expectOneLineError(const test::RunResult& r, const std::string& fragment) {
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(IdCommand, SelfMadeTrialWritesOpenSimColumns) {
  Trial t = makeTrial("id_ok");
  auto r = test::runGaitapp({"id", "--model", kBundled, "--coordinates", t.motion, "--external-loads", t.loads,
                             "--out", t.dir + "/id.sto"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  Table id = readStorage(t.dir + "/id.sto");
  EXPECT_EQ(id.nrow(), 21);
  EXPECT_GE(id.findColumn("knee_angle_r_moment"), 0);
  EXPECT_GE(id.findColumn("pelvis_ty_force"), 0);
  // Newton for the whole body: the pelvis' vertical generalized force (a ground-frame
  // translation) is M (g + a_cog,y) - 300 N, the 300 N of the ground force (+y). The COG's
  // acceleration from the swinging knee, by a central difference of the analytic motion.
  auto model = loadModel(kBundled, test::builtinRegistry());
  ModelData d(*model);
  const int knee = model->coordinateIndex("knee_angle_r"), ty = model->coordinateIndex("pelvis_ty");
  auto cogY = [&](double tt) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(model->ncoord());
    q[ty] = 0.95;
    q[knee] = -0.5 + 0.3 * std::sin(6 * tt);
    setCoordinates(*model, d, q);
    return model->matter().calcSystemMassCenterLocationInGround(d.state)[1];
  };
  const double t10 = 0.1, h = 1e-3, g = 9.80665;
  const double ay = (cogY(t10 + h) - 2 * cogY(t10) + cogY(t10 - h)) / (h * h);
  const double mass = model->matter().calcSystemMass(d.state);
  ASSERT_NEAR(mass, 75.1646, 1e-4);
  EXPECT_GT(std::abs(mass * ay), 1.0);  // the swing matters: more than the tolerance below
  // Measured 1.5e-3 N (of 442 N; the swing adds 4.8 N): the spline against the analytic motion.
  EXPECT_NEAR(id.data(10, id.columnIndex("pelvis_ty_force")), mass * (g + ay) - 300, 0.02);
  fs::remove_all(t.dir);
}

TEST(IdCommand, Subject01FromIkMatchesOpenSim) {
  GAITAPP_REQUIRE_REFERENCE(dir, "subject01_walk1");
  std::string out = test::tempDir("id_s01");
  auto r = test::runGaitapp({"id", "--model", test::referencePath("models/subject01_simbody_adjusted.osim"),
                             "--coordinates", dir + "/subject01_walk1_ik.mot", "--external-loads",
                             dir + "/subject01_walk1_grf.xml", "--lowpass", "6", "--start", "0.595", "--end", "1.2",
                             "--out", out + "/id.sto"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  Table mine = readStorage(out + "/id.sto"), ref = readStorage(dir + "/subject01_walk1_InverseDynamics.sto");
  ASSERT_EQ(mine.nrow(), ref.nrow());
  test::MaxError worst;
  for (int c = 0; c < ref.ncol(); ++c)
    for (int f = 0; f < ref.nrow(); ++f)
      worst.add(std::abs(mine.data(f, mine.columnIndex(ref.labels[c])) - ref.data(f, c)));
  EXPECT_TRUE(worst.within(1e-4));
  fs::remove_all(out);
}

TEST(SoCommand, Subject01WritesOpenSimFiles) {
  GAITAPP_REQUIRE_REFERENCE(dir, "subject01_walk1");
  std::string out = test::tempDir("so_s01");
  auto r = test::runGaitapp({"so", "--model", test::referencePath("models/subject01_simbody_adjusted.osim"),
                             "--coordinates", dir + "/subject01_walk1_Kinematics_q.sto", "--speeds",
                             dir + "/subject01_walk1_Kinematics_u.sto", "--accelerations",
                             dir + "/subject01_walk1_SO_target_udot.sto", "--external-loads",
                             dir + "/subject01_walk1_grf.xml", "--actuators",
                             dir + "/gait2392_SO_Residual_Actuators.xml", "--out", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  Table act = readStorage(out + "/subject01_StaticOptimization_activation.sto");
  Table ref = readStorage(dir + "/subject01_walk1_StaticOptimization_activation.sto");
  ASSERT_EQ(act.labels, ref.labels);  // muscles, then FX..MZ, as OpenSim writes them
  EXPECT_LE(test::maxAbs(act.data - ref.data), 0.01);
  fs::remove_all(out);
}

TEST(SoCommand, SelfMadeTrialWithReservesIsFeasible) {
  Trial t = makeTrial("so_ok");
  auto r = test::runGaitapp({"so", "--model", kBundled, "--coordinates", t.motion, "--external-loads", t.loads,
                             "--actuators", t.actuators, "--out", t.dir + "/so"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  Table f = readStorage(t.dir + "/so/komura2004_29dof86_StaticOptimization_force.sto");
  EXPECT_EQ(f.ncol(), 86 + 29);
  EXPECT_TRUE(f.data.allFinite());
  fs::remove_all(t.dir);
}

TEST(DynamicsBadInput, GrfMissingNamedColumn) {
  Trial t = makeTrial("bad_grf");
  edit(t.loads, "<force_identifier>F_v</force_identifier>", "<force_identifier>F_w</force_identifier>");
  expectOneLineError(test::runGaitapp({"id", "--model", kBundled, "--coordinates", t.motion, "--external-loads",
                                       t.loads, "--out", t.dir + "/id.sto"}),
                     "F_w");
  EXPECT_FALSE(fs::exists(t.dir + "/id.sto"));
  fs::remove_all(t.dir);
}

TEST(DynamicsBadInput, MotionOutsideLoadTimes) {
  Trial t = makeTrial("bad_range");
  edit(t.grf, "0.3\t0", "0.15\t0");
  expectOneLineError(test::runGaitapp({"id", "--model", kBundled, "--coordinates", t.motion, "--external-loads",
                                       t.loads, "--out", t.dir + "/id.sto"}),
                     "not covered");
  EXPECT_FALSE(fs::exists(t.dir + "/id.sto"));
  fs::remove_all(t.dir);
}

TEST(DynamicsBadInput, UnknownCoordinateColumn) {
  Trial t = makeTrial("bad_col");
  edit(t.motion, "\tknee_angle_r", "\tknee_angle_x");
  expectOneLineError(test::runGaitapp({"id", "--model", kBundled, "--coordinates", t.motion, "--out", t.dir + "/id.sto"}),
                     "knee_angle_x");
  fs::remove_all(t.dir);
}

TEST(DynamicsBadInput, DegreesInARadiansFile) {
  Trial t = makeTrial("bad_deg");
  // Frame 5's right hip flexion (after pelvis tilt, list, rotation, tx, ty, tz) at 40, a
  // degree value, in a file that says radians: 40 rad is outside the coordinate's range.
  edit(t.motion, "\n0.05\t0\t0\t0\t0\t0.95\t0\t0\t", "\n0.05\t0\t0\t0\t0\t0.95\t0\t40\t");
  auto r = test::runGaitapp({"id", "--model", kBundled, "--coordinates", t.motion, "--out", t.dir + "/id.sto"});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  // The message names the file and line, the coordinate and the likely cause.
  EXPECT_NE(r.err.find("motion.mot:13:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'hip_flexion_r' reaches 40"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("inDegrees=no (is the file in degrees?)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(t.dir + "/id.sto"));
  fs::remove_all(t.dir);
}

TEST(DynamicsBadInput, NaNInMotion) {
  Trial t = makeTrial("bad_nan");
  edit(t.motion, "\n0.1\t", "\n0.1\tNaN\t");
  auto r = test::runGaitapp({"id", "--model", kBundled, "--coordinates", t.motion, "--out", t.dir + "/id.sto"});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("motion.mot:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(t.dir + "/id.sto"));
  fs::remove_all(t.dir);
}

TEST(DynamicsBadInput, ReserveOnMissingCoordinate) {
  Trial t = makeTrial("bad_res");
  edit(t.actuators, "<coordinate>knee_angle_r</coordinate>", "<coordinate>knee_angle_q</coordinate>");
  auto r = test::runGaitapp({"so", "--model", kBundled, "--coordinates", t.motion, "--actuators", t.actuators,
                             "--out", t.dir + "/so"});
  expectOneLineError(r, "knee_angle_q");
  EXPECT_NE(r.err.find("actuators.xml:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(t.dir + "/so"));
  fs::remove_all(t.dir);
}

}  // namespace
}  // namespace gaitapp

namespace gaitapp {
namespace {

// A body held still has no angular momentum and its COG where the model's is; a knee swing
// (sagittal) gives sagittal angular momentum.
TEST(CentroidalCommand, StillAndSwingingBody) {
  Trial t = makeTrial("centroidal");
  Table swing = readStorage(t.motion);
  Table still = swing;
  still.data.col(still.columnIndex("knee_angle_r")).setConstant(-0.5);
  writeStorage(still, t.dir + "/still.mot");
  auto r = test::runGaitapp({"centroidal", "--model", kBundled, "--coordinates", t.dir + "/still.mot", "--out",
                             t.dir + "/still.sto"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  Table c = readStorage(t.dir + "/still.sto");
  EXPECT_EQ(c.nrow(), 21);
  for (const char* l : {"L_x", "L_y", "L_z", "cog_vx", "cog_vy", "cog_vz"})
    EXPECT_LE(test::maxAbs(c.column(l)), 1e-9) << l;
  EXPECT_NEAR(c.column("cog_z").mean(), 0.0, 0.01);  // the body is symmetric but for the bent knee
  r = test::runGaitapp({"centroidal", "--model", kBundled, "--coordinates", t.motion, "--out", t.dir + "/swing.sto"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  Table w = readStorage(t.dir + "/swing.sto");
  EXPECT_GT(test::maxAbs(w.column("L_z")), 0.01);  // sagittal component (about ground z)
  fs::remove_all(t.dir);
}

}  // namespace
}  // namespace gaitapp
