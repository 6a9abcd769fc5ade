// The torque cross-check of static optimization on the bundled model, with no ../shared: along
// the golden normal gait's motion (tests/data/golden), the muscles' sum r F plus the reserves
// equals the inverse-dynamics torque on every driven coordinate at every frame. The pelvis
// carries the body's weight through strong residual actuators (no ground loads here).
#include <cmath>
#include <iostream>
#include <sstream>

#include <gtest/gtest.h>

#include "core/dynamics/kinematics_input.h"
#include "core/io/actuator_set.h"
#include "core/so/actuators.h"
#include "core/so/static_optimization.h"
#include "max_error.h"
#include "test_support.h"

namespace gaitapp {
namespace {

TEST(StaticOptimizationBundled, SuppliedForcesEqualInverseDynamicsEveryFrame) {
  auto model = loadModel(test::sourceDir() + "/models/osim/komura2004_29dof86.osim", test::builtinRegistry());
  KinematicsOptions o;
  o.coordinatesFile = test::dataPath("golden/normal_gait/normal/motion.mot");
  const Motion motion = readKinematics(*model, o);
  ASSERT_GE(motion.nframe(), 80);
  // Pelvis residuals of 1000 (N or N m per unit control), 1 N m reserves elsewhere, as the studies use.
  std::ostringstream fs;
  fs << "<OpenSimDocument Version=\"40000\"><ForceSet name=\"r\"><objects>";
  for (const auto& c : model->coordinates())
    fs << "<CoordinateActuator name=\"reserve_" << c.name << "\"><coordinate>" << c.name << "</coordinate><optimal_force>"
       << (c.name.rfind("pelvis_", 0) == 0 ? 1000 : 1) << "</optimal_force><min_control>-1e4</min_control>"
       << "<max_control>1e4</max_control></CoordinateActuator>";
  fs << "</objects></ForceSet></OpenSimDocument>";
  StaticOptimizer so(*model, bindActuators(*model, parseActuatorSet(fs.str(), "reserves.xml")), SoOptions{});
  test::MaxError worst;
  double peakMuscle = 0;
  for (int f = 0; f < motion.nframe(); ++f) {
    setCoordinatesAndSpeeds(*model, so.data(), motion.q.row(f).transpose(), motion.u.row(f).transpose());
    const SoFrame& fr = so.solveFrame(motion.time[f], motion.udot.row(f).transpose(), {});
    ASSERT_TRUE(fr.status.converged()) << "t " << motion.time[f];
    const Eigen::VectorXd g = so.suppliedGeneralizedForce();
    for (int j : so.rows())
      worst.add(g[j] - fr.tau[j], [&] { return model->coordinates()[j].name + " at t " + std::to_string(motion.time[f]); });
    peakMuscle = std::max(peakMuscle, test::maxAbs(fr.muscleForce));
  }
  std::cout << "bundled SO cross-check: max |sum r F + reserves - tau| = " << worst << ", peak muscle force "
            << peakMuscle << " N\n";
  EXPECT_GE(static_cast<int>(so.rows().size()), 23);
  EXPECT_TRUE(worst.within(1e-6));
  EXPECT_GT(peakMuscle, 100.0);  // the muscles, not the reserves, carry the joints
}

}  // namespace
}  // namespace gaitapp
