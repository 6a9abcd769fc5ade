// Inverse dynamics on OpenSim's subject01 walking trial with its ground reaction forces,
// against OpenSim 4.6's InverseDynamicsTool (../shared; skipped when absent).
#include <cmath>
#include <iostream>

#include <gtest/gtest.h>

#include "core/dynamics/inverse_dynamics.h"
#include "core/dynamics/kinematics_input.h"
#include "core/io/table.h"
#include "max_error.h"
#include "test_support.h"

namespace gaitapp {
namespace {

struct Result {
  test::MaxError tau;          // |tau - OpenSim| over all coordinates and frames, N m or N
  test::MaxError worstRelRms;  // over coordinates: RMS error / peak |tau|
  int frames = 0;
};

Result compareWithTool(const Motion& m, const Model& model, const ExternalLoadsSpec& loadsSpec, const Table& ref) {
  BoundExternalLoads loads = bindExternalLoads(model, loadsSpec);
  ModelData data(model);
  IdData id(model);
  std::vector<BodyLoad> bl;
  Eigen::VectorXd tau;
  Result res;
  std::vector<double> sq(model.ncoord(), 0), peak(model.ncoord(), 0);
  for (int r = 0; r < ref.nrow(); ++r) {
    // The frame of the motion at the tool's time.
    int k = 0;
    for (int i = 0; i < m.nframe(); ++i)
      if (std::abs(m.time[i] - ref.time[r]) < std::abs(m.time[k] - ref.time[r])) k = i;
    EXPECT_LT(std::abs(m.time[k] - ref.time[r]), 1e-6);
    setCoordinatesAndSpeeds(model, data, m.q.row(k).transpose(), m.u.row(k).transpose());
    sampleBodyLoads(model, data, loads, m.time[k], bl);
    inverseDynamics(model, data, id, m.udot.row(k).transpose(), bl, tau);
    for (int c = 0; c < model.ncoord(); ++c) {
      const CoordinateInfo& ci = model.coordinates()[c];
      std::string label = ci.name + (ci.motionType == MotionType::Rotational ? "_moment" : "_force");
      double refv = ref.data(r, ref.columnIndex(label));
      double err = tau[c] - refv;
      res.tau.add(err, [&] { return label + " at t " + std::to_string(ref.time[r]); });
      sq[c] += err * err;
      peak[c] = std::max(peak[c], std::abs(refv));
    }
    ++res.frames;
  }
  for (int c = 0; c < model.ncoord(); ++c)
    if (peak[c] > 1e-3) res.worstRelRms.add(std::sqrt(sq[c] / res.frames) / peak[c], model.coordinates()[c].name);
  return res;
}

TEST(InverseDynamicsSubject01, ExplicitKinematicsMatchTool) {
  GAITAPP_REQUIRE_REFERENCE(dir, "subject01_walk1");
  GAITAPP_REQUIRE_REFERENCE(mp, "models/subject01_simbody_adjusted.osim");
  auto model = loadModel(mp, test::builtinRegistry());
  KinematicsOptions o;
  o.coordinatesFile = dir + "/subject01_walk1_ID_kinematics_q.sto";
  o.speedsFile = dir + "/subject01_walk1_ID_kinematics_u.sto";
  o.accelerationsFile = dir + "/subject01_walk1_ID_kinematics_udot.sto";
  Motion m = readKinematics(*model, o);
  ExternalLoadsSpec loads = readExternalLoads(dir + "/subject01_walk1_grf.xml");
  Table ref = readStorage(dir + "/subject01_walk1_InverseDynamics.sto");
  Result r = compareWithTool(m, *model, loads, ref);
  std::cout << "subject01 explicit: max |tau - OpenSim| = " << r.tau << " over " << r.frames << " frames\n";
  EXPECT_EQ(r.frames, 37);
  EXPECT_TRUE(r.tau.within(1e-9));  // measured 2.8e-13
}

TEST(InverseDynamicsSubject01, FromIkWithLowpassWithinOnePercent) {
  GAITAPP_REQUIRE_REFERENCE(dir, "subject01_walk1");
  GAITAPP_REQUIRE_REFERENCE(mp, "models/subject01_simbody_adjusted.osim");
  auto model = loadModel(mp, test::builtinRegistry());
  KinematicsOptions o;
  o.coordinatesFile = dir + "/subject01_walk1_ik.mot";
  o.lowpassHz = 6;
  Motion m = readKinematics(*model, o);
  ExternalLoadsSpec loads = readExternalLoads(dir + "/subject01_walk1_grf.xml");
  Table ref = readStorage(dir + "/subject01_walk1_InverseDynamics.sto");
  Result r = compareWithTool(m, *model, loads, ref);
  std::cout << "subject01 from ik.mot: max |tau - OpenSim| = " << r.tau << ", worst RMS/peak = " << r.worstRelRms
            << " over " << r.frames << " frames\n";
  // Measured 5.8e-8 N m peak, 5.0e-10 RMS/peak: the same 6 Hz filter and GCV splines as the tool.
  EXPECT_TRUE(r.tau.within(1e-6));
  EXPECT_TRUE(r.worstRelRms.within(1e-8));
}

}  // namespace
}  // namespace gaitapp
