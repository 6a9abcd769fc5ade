// Wrapping models of current gait research against OpenSim 4.6: muscle lengths and moment
// arms at 101 poses per model (golden data made by tools/model/make_models_golden.py, in
// tests/data/models; the .osim files are read from ../shared/reference/opensim-models and
// the tests skip without them), and OpenSim's own wrapping regression (muscle lengths of
// subject_walk_armless_18musc along a walk, testGeometryPathWrapping, 1e-6).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <gtest/gtest.h>

#include "core/muscle/path_golden.h"
#include "test_support.h"

namespace gaitapp {
namespace {

namespace fs = std::filesystem;

// ../shared/reference/opensim-models/<rel>, or "" when absent.
std::string modelsPath(const std::string& rel) { return test::sharedPath("reference/opensim-models/" + rel); }

struct Case {
  const char* file;      // under ../shared/reference/opensim-models
  const char* stem;      // golden file prefix in tests/data/models
  double lengthTol, momentArmTol;
};

void checkModel(const Case& c) {
  GAITAPP_REQUIRE_SHARED(osim, std::string("reference/opensim-models/") + c.file);
  ASSERT_TRUE(fs::exists(test::dataPath(std::string("models/") + c.stem + "_lengths.tsv"))) << c.stem;
  test::Errors e = test::compare(osim, test::dataPath("models"), c.stem);
  std::cout << c.stem << ": max |dL| = " << e.length << " m over " << e.lengthRows << " rows, max |dr| = "
            << e.momentArm << " m over " << e.momentArmRows
            << " rows; OpenSim's largest |r| about a coordinate moving a path rigidly " << e.rigidOpenSim << " m\n";
  EXPECT_GE(e.lengthRows, 101);
  EXPECT_TRUE(e.length.within(c.lengthTol));
  EXPECT_TRUE(e.momentArm.within(c.momentArmTol));
}

TEST(WrappingReference, Rajagopal2016) { checkModel({"models/Rajagopal2016.osim", "Rajagopal2016", 1e-9, 1e-8}); }

TEST(WrappingReference, RajagopalLaiUhlrich2023) {
  checkModel({"models/RajagopalLaiUhlrich2023.osim", "RajagopalLaiUhlrich2023", 1e-9, 1e-8});
}

TEST(WrappingReference, SubjectWalkArmless18Musc) {
  checkModel({"oracles/wrapping/subject_walk_armless_18musc.osim", "subject_walk_armless_18musc", 1e-9, 1e-8});
}

TEST(WrappingReference, WrapPathCustomJointMomentArm) {
  checkModel({"oracles/wrapping/WrapPathCustomJointMomentArmTest.osim", "WrapPathCustomJointMomentArmTest", 1e-9, 1e-8});
}

TEST(WrappingReference, Rajagopal2015OpenSim30File) {
  checkModel({"models/Rajagopal2015.osim", "Rajagopal2015", 1e-9, 1e-8});
}

TEST(WrappingReference, Falisse2022) { checkModel({"models/Falisse_et_al_2022.osim", "Falisse_et_al_2022", 1e-9, 1e-8}); }

TEST(WrappingReference, Gait2354) { checkModel({"models/gait2354_simbody.osim", "gait2354_simbody", 1e-9, 1e-8}); }

TEST(WrappingReference, Gait10dof18musc) { checkModel({"models/gait10dof18musc.osim", "gait10dof18musc", 1e-9, 1e-8}); }

TEST(WrappingReference, Hamner2010) {
  checkModel({"models/FullBodyModel_Hamner2010_v2_0.osim", "FullBodyModel_Hamner2010_v2_0", 1e-9, 1e-8});
}

// OpenSim's testGeometryPathWrapping: lengths of the 18 muscles along 238 frames of a walk.
TEST(WrappingReference, OpenSimGeometryPathWrappingRegression) {
  GAITAPP_REQUIRE_SHARED(osim, "reference/opensim-models/oracles/wrapping/subject_walk_armless_18musc.osim");
  auto model = loadModel(osim, test::builtinRegistry());
  Table q = readStorage(modelsPath("oracles/wrapping/subject_walk_armless_coordinates.mot"));
  Table ref = readStorage(modelsPath("oracles/wrapping/std_testGeometryPathWrapping_subject_walk_armless_muscle_lengths.sto"));
  ASSERT_EQ(q.nrow(), ref.nrow());
  ModelData data(*model);
  PathData paths(*model);
  Eigen::VectorXd qq = model->defaultCoordinates(), u = Eigen::VectorXd::Zero(model->ncoord());
  const double toRad = q.inDegrees() ? M_PI / 180.0 : 1.0;
  test::MaxError worst;
  for (int r = 0; r < q.nrow(); ++r) {
    for (int c = 0; c < model->ncoord(); ++c) {
      const auto& ci = model->coordinates()[c];
      const int col = q.findColumn(ci.name);
      if (col < 0) continue;
      qq[c] = q.data(r, col) * (ci.motionType == MotionType::Translational ? 1.0 : toRad);
    }
    // OpenSim assembles each state (StatesTrajectory::createFromStatesTable): coupled
    // coordinates follow their constraint.
    for (int c = 0; c < model->ncoord(); ++c) {
      const auto& ci = model->coordinates()[c];
      if (ci.independent >= 0) qq[c] = ci.coupling->value(qq[ci.independent]);
    }
    setCoordinatesAndSpeeds(*model, data, qq, u);
    computeMusclePaths(*model, data, paths);
    for (int m = 0; m < model->nmuscle(); ++m) {
      const int col = ref.findColumn("/forceset/" + model->muscles()[m].name + "|length");
      ASSERT_GE(col, 0) << model->muscles()[m].name;
      worst.add(paths.length[m] - ref.data(r, col),
                [&] { return model->muscles()[m].name + " at t = " + std::to_string(q.time[r]); });
    }
  }
  std::cout << "testGeometryPathWrapping regression: max |dL| = " << worst << " m over " << q.nrow() << " frames x "
            << model->nmuscle() << " muscles\n";
  EXPECT_TRUE(worst.within(1e-6));
}

}  // namespace
}  // namespace gaitapp
