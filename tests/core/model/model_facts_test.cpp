// The bundled model against the facts OpenSim 4.6 reports of it (tests/data/bundled/model_facts.json,
// written by tools/model/make_golden.py): total mass, default COG, sizes, body masses, the
// CoordinateSet order, Simbody's mobility order and the muscles in their file order.
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "core/model/model.h"
#include "core/model/model_data.h"
#include "test_support.h"

namespace gaitapp {
namespace {

class ModelFacts : public ::testing::Test {
 protected:
  void SetUp() override {
    facts = nlohmann::json::parse(test::slurp(test::dataPath("bundled/model_facts.json")));
    model = loadModel(test::sourceDir() + "/models/osim/" + facts["model"].get<std::string>(), test::builtinRegistry());
  }
  nlohmann::json facts;
  std::shared_ptr<const Model> model;
};

TEST_F(ModelFacts, MassAndDefaultCogEqualOpenSims) {
  ModelData d(*model);
  setCoordinates(*model, d, model->defaultCoordinates());
  EXPECT_NEAR(model->matter().calcSystemMass(d.state), facts["total_mass_kg"].get<double>(), 1e-9);
  const SimTK::Vec3 c = model->matter().calcSystemMassCenterLocationInGround(d.state);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(c[i], facts["default_com_m"][i].get<double>(), 1e-12) << i;
}

TEST_F(ModelFacts, SizesAndBodyMassesEqualOpenSims) {
  EXPECT_EQ(model->ncoord(), facts["n_coordinates"].get<int>());
  EXPECT_EQ(model->nmuscle(), facts["n_muscles"].get<int>());
  ASSERT_GE(facts["bodies"].size(), 14u);
  for (const auto& b : facts["bodies"]) {
    const int i = model->bodyIndex(b["name"].get<std::string>());
    ASSERT_GE(i, 0) << b["name"];
    EXPECT_DOUBLE_EQ(model->bodies()[i].mass, b["mass_kg"].get<double>()) << b["name"];
  }
}

TEST_F(ModelFacts, CoordinateAndMobilityOrdersEqualOpenSims) {
  const auto& order = facts["coordinates_coordinateset_order"];
  ASSERT_EQ(order.size(), static_cast<size_t>(model->ncoord()));
  for (int c = 0; c < model->ncoord(); ++c) {
    EXPECT_EQ(model->coordinates()[c].name, order[c].get<std::string>()) << c;
    // Simbody's mobility (u) index of each coordinate, as OpenSim's model assigns it.
    EXPECT_EQ(model->coordinates()[c].uIndex, facts["mobility_index_of_coordinate"][order[c].get<std::string>()].get<int>())
        << order[c];
  }
}

TEST_F(ModelFacts, MusclesInOpenSimsOrder) {
  const auto& muscles = facts["muscles"];
  ASSERT_EQ(muscles.size(), static_cast<size_t>(model->nmuscle()));
  for (int m = 0; m < model->nmuscle(); ++m) EXPECT_EQ(model->muscles()[m].name, muscles[m].get<std::string>()) << m;
}

}  // namespace
}  // namespace gaitapp
