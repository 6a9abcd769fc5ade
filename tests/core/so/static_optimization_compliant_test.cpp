// Static optimization with compliant tendons (SoTendon::Compliant) anywhere (no ../shared):
// on a pendulum with one compliant Millard2012 muscle and a reserve, the solution satisfies the KKT conditions of the nonlinear problem
//   min sum a^2 + sum c^2   s.t.  R'F(a) + diag(R0) c = tau,
// checked from the outputs alone: the reserves give the multipliers lambda_j = c_j / R0_j, and
// a free muscle must have a_m = F_m'(a_m) sum_j r_mj lambda_j with F_m' from the muscle model.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "core/io/actuator_set.h"
#include "core/so/actuators.h"
#include "core/so/static_optimization.h"
#include "max_error.h"
#include "test_support.h"

namespace gaitapp {
namespace {

// The pendulum fixture with its muscle made a compliant Millard2012 muscle whose tendon is
// stretched over the poses used (lMT - lTs from 0.05 to 0.15 m, l0 = 0.1 m).
std::unique_ptr<Model> compliantPendulum() {
  std::string xml = test::slurp(test::sourceDir() + "/tests/data/fixtures/pendulum.osim");
  auto replace = [&](const std::string& from, const std::string& to) {
    for (size_t at = xml.find(from); at != std::string::npos; at = xml.find(from, at + to.size())) xml.replace(at, from.size(), to);
  };
  replace("Thelen2003Muscle", "Millard2012EquilibriumMuscle");
  replace("<location>0.1 0.9 0</location>", "<location>0.1 1.3 0</location>");
  replace("<tendon_slack_length>0.2</tendon_slack_length>", "<tendon_slack_length>0.5</tendon_slack_length>");
  const std::string dir = test::tempDir("so_compliant"), path = dir + "/pendulum_millard.osim";
  std::ofstream(path) << xml;
  auto model = loadModel(path, test::builtinRegistry());
  std::filesystem::remove_all(dir);
  return model;
}

TEST(StaticOptimizationCompliant, MeetsTheNonlinearKktConditions) {
  auto model = compliantPendulum();
  ASSERT_EQ(model->nmuscle(), 1);
  ASSERT_TRUE(model->muscles()[0].model->hasCompliantTendon());
  const double r0 = 20;  // reserve optimal force: comparable to the muscle's torque
  std::ostringstream fs;
  fs << "<OpenSimDocument Version=\"40000\"><ForceSet name=\"r\"><objects>";
  for (const auto& c : model->coordinates())
    fs << "<CoordinateActuator name=\"reserve_" << c.name << "\"><coordinate>" << c.name << "</coordinate><optimal_force>"
       << r0 << "</optimal_force><min_control>-1e6</min_control><max_control>1e6</max_control></CoordinateActuator>";
  fs << "</objects></ForceSet></OpenSimDocument>";
  const std::vector<BoundActuator> acts = bindActuators(*model, parseActuatorSet(fs.str(), "reserves.xml"));
  SoOptions o;
  o.tendon = SoTendon::Compliant;
  StaticOptimizer so(*model, acts, o);
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> unit(0, 1), sym(-1, 1);
  const int nc = model->ncoord(), nm = model->nmuscle();
  test::MaxError kkt, balance;
  int freeMuscle = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Eigen::VectorXd q(nc), u(nc), ud(nc);
    for (int j = 0; j < nc; ++j) {
      const auto& c = model->coordinates()[j];
      q[j] = c.defaultValue + 0.4 * sym(rng);
      u[j] = 0.5 * sym(rng);
      ud[j] = 20 * sym(rng);
    }
    setCoordinatesAndSpeeds(*model, so.data(), q, u);
    const SoFrame& fr = so.solveFrame(0.01 * trial, ud, {});
    ASSERT_TRUE(fr.status.converged()) << trial;
    ASSERT_TRUE(fr.tendonConverged) << trial;
    const Eigen::VectorXd supplied = so.suppliedGeneralizedForce();
    for (int j : so.rows()) balance.add((supplied[j] - fr.tau[j]) / (1 + fr.tau.cwiseAbs().maxCoeff()), "balance");
    Eigen::VectorXd lambda = Eigen::VectorXd::Zero(nc);
    for (int k = 0; k < static_cast<int>(acts.size()); ++k) lambda[acts[k].coordinate] = fr.control[k] / r0;
    for (int m = 0; m < nm; ++m) {
      const MuscleModel& mm = *model->muscles()[m].model;
      const double a = fr.activation[m];
      if (!(a > mm.params().minControl + 1e-9 && a < mm.params().maxControl - 1e-9)) continue;
      const double l = so.paths().length[m], v = so.paths().speed[m];
      const double slope = mm.hasCompliantTendon() ? mm.tendonEquilibrium(l, v, a, -1).dForceDa
                                                   : mm.rigidTendonForce(l, v).activeMax;
      double rl = 0;
      for (int j : so.rows()) rl += so.paths().momentArm(m, j) * lambda[j];
      kkt.add(a - slope * rl, [&] { return model->muscles()[m].name + " trial " + std::to_string(trial); });
      ++freeMuscle;
    }
  }
  std::cout << "compliant SO on the pendulum, 40 random states: KKT a - F'(a) R lambda " << kkt << ", balance " << balance
            << ", muscle free in " << freeMuscle << "\n";
  EXPECT_GT(freeMuscle, 10);
  EXPECT_TRUE(kkt.within(1e-8));
  EXPECT_TRUE(balance.within(1e-10));
}

// On a model without compliant-tendon muscles the option is rigid tendons with the passive
// fiber force (--include-passive).
TEST(StaticOptimizationCompliant, WithoutCompliantMusclesIsRigidWithPassive) {
  auto model = loadModel(test::sourceDir() + "/models/osim/komura2004_29dof86.osim", test::builtinRegistry());
  for (const auto& m : model->muscles()) ASSERT_FALSE(m.model->hasCompliantTendon());
  std::ostringstream fs;
  fs << "<OpenSimDocument Version=\"40000\"><ForceSet name=\"r\"><objects>";
  for (const auto& c : model->coordinates())
    fs << "<CoordinateActuator name=\"reserve_" << c.name << "\"><coordinate>" << c.name
       << "</coordinate><optimal_force>1000</optimal_force><min_control>-1e4</min_control><max_control>1e4</max_control>"
          "</CoordinateActuator>";
  fs << "</objects></ForceSet></OpenSimDocument>";
  const auto acts = bindActuators(*model, parseActuatorSet(fs.str(), "reserves.xml"));
  SoOptions compliant, passive;
  compliant.tendon = SoTendon::Compliant;
  passive.includePassive = true;
  StaticOptimizer a(*model, acts, compliant), b(*model, acts, passive);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model->ncoord()), u = q, ud = q;
  for (int j = 0; j < model->ncoord(); ++j) {
    q[j] = model->coordinates()[j].defaultValue;
    u[j] = 0.3;
    ud[j] = 1;
  }
  setCoordinatesAndSpeeds(*model, a.data(), q, u);
  setCoordinatesAndSpeeds(*model, b.data(), q, u);
  const SoFrame& fa = a.solveFrame(0, ud, {});
  const SoFrame& fb = b.solveFrame(0, ud, {});
  EXPECT_LT((fa.activation - fb.activation).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((fa.muscleForce - fb.muscleForce).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_EQ(fa.tendonIterations, 1);
}

}  // namespace
}  // namespace gaitapp
