// Marker-based inverse kinematics: OpenSim 4.6's InverseKinematicsTool on subject01's trial
// (golden files from tools/make_ik_golden.py), and a synthetic trial on the bundled model
// whose exact answer is known (runs anywhere).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "core/ik/marker_ik.h"
#include "core/io/table.h"
#include "core/io/trc.h"
#include "core/model/model_data.h"
#include "core/model/osim_reader.h"
#include "core/setup/run_tool.h"
#include "test_support.h"
#include "tests/max_error.h"

namespace gaitapp {
namespace {

namespace fs = std::filesystem;

// The solved .mot (degrees) in radians, per label.
Table readRadians(const std::string& path, const Model& model) {
  Table t = readStorage(path);
  for (int c = 0; c < t.ncol(); ++c) {
    const int k = model.coordinateIndex(t.labels[c]);
    if (t.inDegrees() && k >= 0 && model.coordinates()[k].motionType == MotionType::Rotational) t.data.col(c) *= M_PI / 180;
  }
  return t;
}

struct Subject01Run {
  std::unique_ptr<Model> model;
  Table q, errors;
};

// Runs OpenSim's own example setup (subject01_Setup_IK.xml) through run-tool, once.
const Subject01Run* subject01(const std::string& pipeline, const std::string& model) {
  static std::unique_ptr<Subject01Run> run;
  if (run) return run.get();
  const std::string dir = test::tempDir("ik_subject01");
  for (const char* f : {"subject01_Setup_IK.xml", "subject01_walk1.trc"}) fs::copy_file(pipeline + "/" + f, dir + "/" + f);
  runSetupFile(dir + "/subject01_Setup_IK.xml", test::builtinRegistry(), model);
  run = std::make_unique<Subject01Run>();
  run->model = loadModel(model, test::builtinRegistry());
  run->q = readRadians(dir + "/subject01_walk1_ik.mot", *run->model);
  run->errors = readStorage(dir + "/subject01_ik_marker_errors.sto");
  return run.get();
}

#define REQUIRE_SUBJECT01(r)                                                                  \
  GAITAPP_REQUIRE_REFERENCE(shared_model_, "models/subject01_simbody_adjusted.osim");        \
  GAITAPP_REQUIRE_SHARED(shared_pipeline_, "reference/opensim-models/data/gait2392_pipeline"); \
  const Subject01Run* r = subject01(shared_pipeline_, shared_model_)

// Largest |ours - OpenSim| over frames, in rotational (rad) and translational (m) columns.
void compareCoordinates(const Subject01Run& r, const Table& golden, test::MaxError& rot, test::MaxError& trans) {
  ASSERT_EQ(golden.nrow(), r.q.nrow());
  ASSERT_EQ(golden.labels, r.q.labels);
  for (int f = 0; f < golden.nrow(); ++f) {
    ASSERT_NEAR(golden.time[f], r.q.time[f], 1e-12);
    for (int c = 0; c < golden.ncol(); ++c) {
      const int k = r.model->coordinateIndex(golden.labels[c]);
      const bool rotational = r.model->coordinates()[k].motionType == MotionType::Rotational;
      (rotational ? rot : trans).add(golden.data(f, c) - r.q.data(f, c),
                                     [&] { return golden.labels[c] + " at t = " + std::to_string(golden.time[f]); });
    }
  }
}

TEST(MarkerIkSubject01, MatchesConvergedOpenSim) {
  REQUIRE_SUBJECT01(r);
  const Table golden = readRadians(test::dataPath("ik/subject01_walk1_ik_accuracy1e-9.mot"), *r->model);
  test::MaxError rot, trans;
  compareCoordinates(*r, golden, rot, trans);
  // Measured: 1.3e-6 rad, 4.7e-8 m.
  EXPECT_TRUE(rot.within(1e-5));
  EXPECT_TRUE(trans.within(1e-6));
  const Table e = readStorage(test::dataPath("ik/subject01_ik_marker_errors_accuracy1e-9.sto"));
  ASSERT_EQ(e.labels, r->errors.labels);
  ASSERT_EQ(e.labels, (std::vector<std::string>{"total_squared_error", "marker_error_RMS", "marker_error_max"}));
  for (int f = 0; f < e.nrow(); ++f) {
    EXPECT_NEAR(r->errors.data(f, 1), e.data(f, 1), 1e-7) << "RMS at t = " << e.time[f];  // measured 1.4e-8
    EXPECT_NEAR(r->errors.data(f, 2), e.data(f, 2), 1e-6) << "max at t = " << e.time[f];
  }
}

TEST(MarkerIkSubject01, AtLeastAsGoodAsOpenSimAtTheSetupsAccuracy) {
  REQUIRE_SUBJECT01(r);
  // OpenSim with the setup's accuracy (1e-5) stops short of the optimum: its own converged
  // run differs from it by up to 2.4e-3 rad (lumbar_rotation). Ours is the optimum.
  const Table golden = readRadians(test::dataPath("ik/subject01_walk1_ik.mot"), *r->model);
  test::MaxError rot, trans;
  compareCoordinates(*r, golden, rot, trans);
  EXPECT_TRUE(rot.within(3e-3));    // measured 2.44e-3 rad
  EXPECT_TRUE(trans.within(1e-4));  // measured 4.9e-5 m
  const Table e = readStorage(test::dataPath("ik/subject01_ik_marker_errors.sto"));
  double meanDiff = 0;
  for (int f = 0; f < e.nrow(); ++f) {
    EXPECT_LT(r->errors.data(f, 1), e.data(f, 1) + 1e-5) << "RMS at t = " << e.time[f];  // measured <= 8.9e-6 above
    meanDiff += (r->errors.data(f, 1) - e.data(f, 1)) / e.nrow();
  }
  EXPECT_LT(meanDiff, 0);  // lower on average (measured -1.5e-6 m)
}

// --- A synthetic trial on the bundled model: markers made from a known motion. ---

const std::string kBundled = test::sourceDir() + "/models/osim/komura2004_29dof86.osim";

// The bundled model's text with three markers on each of the given bodies.
std::string withMarkers(const std::vector<std::string>& bodies) {
  std::string text = test::slurp(kBundled);
  std::ostringstream ms;
  ms << "<objects>\n";
  for (const auto& b : bodies)
    for (int k = 0; k < 3; ++k)
      ms << "<Marker name=\"" << b << "_" << k << "\"><socket_parent_frame>/bodyset/" << b
         << "</socket_parent_frame><location>" << (k == 0 ? 0.05 : 0.0) << " " << (k == 1 ? -0.1 : 0.02) << " "
         << (k == 2 ? 0.04 : -0.01) << "</location><fixed>false</fixed></Marker>\n";
  ms << "</objects>\n";
  // The bundled model has an empty MarkerSet: fill it.
  const size_t at = text.find("<MarkerSet");
  const size_t objects = text.find("<objects />", at);
  EXPECT_NE(objects, std::string::npos);
  return text.replace(objects, std::string("<objects />").size(), ms.str());
}

const std::vector<std::string> kBodies = {"pelvis", "femur_r", "tibia_r", "calcn_r", "femur_l", "tibia_l", "calcn_l"};

// q(t) for a few coordinates, the others at their defaults.
Eigen::VectorXd trueCoordinates(const Model& model, double t) {
  Eigen::VectorXd q = model.defaultCoordinates();
  auto set = [&](const char* n, double v) { q[model.coordinateIndex(n)] = v; };
  set("pelvis_tx", 0.3 + 1.2 * t);
  set("pelvis_ty", 0.93 + 0.01 * std::sin(8 * t));
  set("pelvis_tilt", 0.05 * std::sin(5 * t));
  set("pelvis_list", 0.03 * std::cos(4 * t));
  set("hip_flexion_r", 0.4 * std::sin(6 * t));
  set("hip_adduction_r", 0.05 * std::sin(3 * t));
  set("knee_angle_r", -0.6 + 0.4 * std::sin(6 * t));
  set("ankle_angle_r", 0.2 * std::sin(6 * t + 1));
  set("hip_flexion_l", -0.4 * std::sin(6 * t));
  set("knee_angle_l", -0.5 + 0.3 * std::cos(6 * t));
  set("ankle_angle_l", 0.1 * std::cos(6 * t));
  return q;
}

// A .trc in millimetres of the model's markers along trueCoordinates; `missing` is left blank
// in frame 3.
std::string makeTrc(const Model& model, int frames, const std::string& missing) {
  ModelData data(model);
  std::ostringstream os;
  const auto& mk = model.spec().markers;
  os << "PathFileType\t4\t(X/Y/Z)\tsynthetic.trc\n"
     << "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n"
     << "100.00\t100.00\t" << frames << "\t" << mk.size() << "\tmm\t100.00\t1\t" << frames << "\n"
     << "Frame#\tTime";
  for (const auto& m : mk) os << "\t" << m.name << "\t\t";
  os << "\n\t";
  for (size_t i = 1; i <= mk.size(); ++i) os << "\tX" << i << "\tY" << i << "\tZ" << i;
  os << "\n\n";
  os.precision(17);
  for (int f = 0; f < frames; ++f) {
    const double t = 0.01 * f;
    setCoordinates(model, data, trueCoordinates(model, t));
    os << f + 1 << "\t" << t;
    for (const auto& m : mk) {
      const int b = model.bodyIndex(m.frame.body);
      const SimTK::Vec3 p = model.matter().getMobilizedBody(model.bodies()[b].mobod).findStationLocationInGround(
          data.state, SimTK::Vec3(m.location.x(), m.location.y(), m.location.z()));
      if (f == 3 && m.name == missing) os << "\t\t\t";
      else os << "\t" << 1000 * p[0] << "\t" << 1000 * p[1] << "\t" << 1000 * p[2];
    }
    os << "\n";
  }
  return os.str();
}

TEST(MarkerIkSynthetic, RecoversTheMotionThatMadeTheMarkers) {
  auto model = Model::build(readOsimText(withMarkers(kBodies), "bundled_with_markers.osim"), test::builtinRegistry());
  ASSERT_EQ(model->spec().markers.size(), 3 * kBodies.size());
  const MarkerTrajectories traj = parseTrc(makeTrc(*model, 12, "tibia_r_1"), "synthetic.trc");
  ASSERT_TRUE(std::isnan(traj.xyz(3, 3 * traj.markerIndex("tibia_r_1"))));
  std::vector<IkMarkerTask> tasks;
  for (const auto& m : model->spec().markers) tasks.push_back({m.name, m.name.rfind("pelvis", 0) == 0 ? 10.0 : 1.0, {}});
  // The markers do not see the arms, lumbar joint, subtalar, mtp or hip rotations well:
  // coordinate tasks hold those at the truth (their defaults).
  std::vector<IkCoordinateTask> ctasks;
  const Eigen::VectorXd q0 = model->defaultCoordinates();
  for (const auto& c : model->coordinates()) {
    const char* held[] = {"lumbar", "arm", "elbow", "shoulder", "subtalar", "mtp", "hip_rotation", "hip_adduction_l", "pelvis_rotation"};
    for (const char* h : held)
      if (c.name.find(h) != std::string::npos) {
        const double v = q0[model->coordinateIndex(c.name)];
        ctasks.push_back({c.name, 1.0, [v](double) { return v; }, {}});
      }
  }
  IkSettings settings;
  settings.startTime = 0.015;  // nearest frame: 0.01 (the earlier on a tie is not needed here)
  const IkResult r = solveMarkerIk(*model, traj, tasks, ctasks, settings);
  ASSERT_EQ(r.nframe(), 11);
  EXPECT_DOUBLE_EQ(r.time[0], 0.01);
  for (int f = 0; f < r.nframe(); ++f) {
    const Eigen::VectorXd truth = trueCoordinates(*model, r.time[f]);
    EXPECT_LE(test::maxAbs(r.q.row(f).transpose() - truth), 1e-8) << "t = " << r.time[f];
    EXPECT_LT(r.markerErrors(f, 1), 1e-9);
    EXPECT_LT(r.iterations[f], 60);
  }
}

TEST(MarkerIkSynthetic, ErrorsAreOpenSimsUnweightedSums) {
  auto model = Model::build(readOsimText(withMarkers({"pelvis", "femur_r"}), "m.osim"), test::builtinRegistry());
  MarkerTrajectories traj = parseTrc(makeTrc(*model, 4, "femur_r_2"), "synthetic.trc");
  // Displace one marker by 3 cm in frame 0 and only let the pelvis move: its error shows.
  traj.xyz(0, 3 * traj.markerIndex("femur_r_0") + 1) += 0.03;
  std::vector<IkMarkerTask> tasks;
  for (const auto& m : model->spec().markers) tasks.push_back({m.name, 1.0, {}});
  tasks.push_back({"not_in_model", 1.0, {}});  // skipped, as OpenSim skips it
  std::vector<IkCoordinateTask> ctasks;
  for (const auto& c : model->coordinates())
    if (c.name.rfind("pelvis", 0) != 0) {
      const double v = c.defaultValue;
      ctasks.push_back({c.name, 1e8, [v](double) { return v; }, {}});
    }
  const IkResult r = solveMarkerIk(*model, traj, tasks, ctasks, IkSettings{});
  ASSERT_EQ(r.markers.size(), 6u);
  // Frame 3 misses femur_r_2: it counts zero but is still one of the 6 markers in the RMS.
  for (int f = 0; f < r.nframe(); ++f) {
    const double total = r.markerErrors(f, 0);
    EXPECT_NEAR(r.markerErrors(f, 1), std::sqrt(total / 6), 1e-15);
    EXPECT_LE(r.markerErrors(f, 2) * r.markerErrors(f, 2), total + 1e-18);
  }
  EXPECT_GT(r.markerErrors(0, 2), 0.01);  // the displaced marker
}

TEST(MarkerIkErrors, BadTasksAreLocatedInputErrors) {
  auto model = Model::build(readOsimText(withMarkers({"pelvis"}), "m.osim"), test::builtinRegistry());
  const MarkerTrajectories traj = parseTrc(makeTrc(*model, 3, ""), "synthetic.trc");
  std::vector<IkMarkerTask> none = {{"absent", 1.0, SourceLoc{"setup.xml", 7, "IKMarkerTask"}}};
  EXPECT_THROW(solveMarkerIk(*model, traj, none, {}, IkSettings{}), InputError);
  std::vector<IkMarkerTask> ok = {{"pelvis_0", 1.0, {}}};
  std::vector<IkCoordinateTask> bad = {{"no_such_coordinate", 1.0, [](double) { return 0.0; }, SourceLoc{"setup.xml", 9, "IKCoordinateTask"}}};
  try {
    solveMarkerIk(*model, traj, ok, bad, IkSettings{});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("setup.xml:9"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gaitapp
