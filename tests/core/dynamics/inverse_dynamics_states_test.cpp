// Inverse dynamics at explicit random states against OpenSim 4.6: the bundled model's
// golden data (tests/data/bundled, always present) and gait2392's reference states
// (../shared, skipped when absent).
#include <cmath>
#include <iostream>

#include <gtest/gtest.h>

#include "core/dynamics/inverse_dynamics.h"
#include "core/io/table.h"
#include "max_error.h"
#include "test_support.h"

namespace gaitapp {
namespace {

struct IdErrors {
  test::MaxError tau;  // |tau - OpenSim|, N m or N
  int states = 0;
};

IdErrors runStates(const std::string& modelPath, const std::string& statesPath) {
  auto model = loadModel(modelPath, test::builtinRegistry());
  Table t = readTsv(statesPath);
  ModelData data(*model);
  IdData id(*model);
  Eigen::VectorXd q(model->ncoord()), u(model->ncoord()), a(model->ncoord()), tau;
  IdErrors e;
  for (int r = 0; r < t.nrow(); ++r) {
    for (int c = 0; c < model->ncoord(); ++c) {
      const std::string& n = model->coordinates()[c].name;
      q[c] = t.data(r, t.columnIndex("q_" + n));
      u[c] = t.data(r, t.columnIndex("u_" + n));
      a[c] = t.data(r, t.columnIndex("udot_" + n));
    }
    setCoordinatesAndSpeeds(*model, data, q, u);
    inverseDynamics(*model, data, id, a, {}, tau);
    for (int c = 0; c < model->ncoord(); ++c) {
      const std::string& n = model->coordinates()[c].name;
      e.tau.add(tau[c] - t.data(r, t.columnIndex("tau_" + n)),
                [&] { return n + " at state " + std::to_string(r); });
    }
    ++e.states;
  }
  return e;
}

TEST(InverseDynamicsStates, BundledModelMatchesOpenSimGolden) {
  IdErrors e = runStates(test::sourceDir() + "/models/osim/komura2004_29dof86.osim",
                         test::dataPath("bundled/komura2004_29dof86_id_states.tsv"));
  std::cout << "bundled: max |tau - OpenSim| = " << e.tau << " over " << e.states << " states\n";
  EXPECT_GE(e.states, 100);
  EXPECT_TRUE(e.tau.within(1e-9));
}

TEST(InverseDynamicsStates, Gait2392MatchesOpenSimReference) {
  GAITAPP_REQUIRE_REFERENCE(states, "inverse_dynamics/gait2392_thelen2003muscle_id_states.tsv");
  GAITAPP_REQUIRE_REFERENCE(model, "models/gait2392_thelen2003muscle.osim");
  IdErrors e = runStates(model, states);
  std::cout << "gait2392: max |tau - OpenSim| = " << e.tau << " over " << e.states << " states\n";
  EXPECT_GE(e.states, 150);
  EXPECT_TRUE(e.tau.within(1e-9));
}

// The models of current gait research (../shared/reference/opensim-models/models, skipped
// when absent): 20 random states each, golden data by tools/model/make_models_id_golden.py.
// Rajagopal's walker knees need OpenSim's CustomJoint HDot (docs/model_representation.md).
TEST(InverseDynamicsStates, GaitResearchModelsMatchOpenSimGolden) {
  GAITAPP_REQUIRE_SHARED(dir, "reference/opensim-models/models");
  auto run = [&](const std::string& name) {
    IdErrors e = runStates(dir + "/" + name + ".osim", test::dataPath("models/" + name + "_id_states.tsv"));
    std::cout << name << ": max |tau - OpenSim| = " << e.tau << " over " << e.states << " states\n";
    EXPECT_EQ(e.states, 20) << name;
    return e;
  };
  for (const char* name : {"FullBodyModel_Hamner2010_v2_0", "Rajagopal2016", "RajagopalLaiUhlrich2023",
                           "gait10dof18musc", "gait2354_simbody"})
    EXPECT_TRUE(run(name).tau.within(1e-9)) << name;
  // Open (docs/model.md, "Inverse dynamics at random states"): these two toes' inertias break
  // the triangle inequality, which Debian's Simbody refuses and gaitapp makes physical, so
  // their mass-matrix terms differ from OpenSim's (gravity terms agree to 1e-15): measured
  // 0.022 N m and 0.019 N m; bounded here so that it cannot grow unnoticed.
  for (const char* name : {"Falisse_et_al_2022", "Rajagopal2015"}) EXPECT_TRUE(run(name).tau.within(0.05)) << name;
}

}  // namespace
}  // namespace gaitapp
