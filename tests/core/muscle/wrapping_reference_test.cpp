// Wrapping models of current gait research against OpenSim 4.6: muscle lengths and moment
// arms at 101 poses per model (golden data made by tools/model/make_models_golden.py, in
// tests/data/models; the .osim files are read from ../shared/reference/opensim-models and
// the tests skip without them), and OpenSim's own wrapping regression (muscle lengths of
// subject_walk_armless_18musc along a walk, testGeometryPathWrapping, 1e-6).
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "core/muscle/path_golden.h"
#include "test_support.h"

namespace gaitapp {
namespace {

namespace fs = std::filesystem;

// ../shared/reference/opensim-models/<rel>, or "" when absent.
std::string modelsPath(const std::string& rel) {
  fs::path shared = fs::path(test::sourceDir()).parent_path() / "shared";
  if (const char* env = std::getenv("GAITAPP_SHARED_DIR")) shared = env;
  fs::path p = shared / "reference" / "opensim-models" / rel;
  return fs::exists(p) ? p.string() : std::string();
}

#define GAITAPP_REQUIRE_OPENSIM_MODEL(var, rel)                                         \
  const std::string var = modelsPath(rel);                                              \
  if (var.empty()) GTEST_SKIP() << "../shared/reference/opensim-models/" << (rel)       \
                                << " is absent (reference models are not part of the project)"

struct Case {
  const char* file;      // under ../shared/reference/opensim-models
  const char* stem;      // golden file prefix in tests/data/models
  double lengthTol, momentArmTol;
};

void checkModel(const Case& c) {
  GAITAPP_REQUIRE_OPENSIM_MODEL(osim, c.file);
  ASSERT_TRUE(fs::exists(test::dataPath(std::string("models/") + c.stem + "_lengths.tsv"))) << c.stem;
  test::Errors e = test::compare(osim, test::dataPath("models"), c.stem);
  std::printf("%s: max |dL| = %.3g m (%s) over %d rows, max |dr| = %.3g m (%s) over %d rows; OpenSim's largest "
              "|r| about a coordinate moving a path rigidly %.3g m\n",
              c.stem, e.length, e.worstLength.c_str(), e.lengthRows, e.momentArm, e.worstMomentArm.c_str(),
              e.momentArmRows, e.rigidOpenSim);
  EXPECT_GE(e.lengthRows, 101);
  EXPECT_LE(e.length, c.lengthTol);
  EXPECT_LE(e.momentArm, c.momentArmTol);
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
  GAITAPP_REQUIRE_OPENSIM_MODEL(osim, "oracles/wrapping/subject_walk_armless_18musc.osim");
  auto model = loadModel(osim, test::builtinRegistry());
  Table q = readStorage(modelsPath("oracles/wrapping/subject_walk_armless_coordinates.mot"));
  Table ref = readStorage(modelsPath("oracles/wrapping/std_testGeometryPathWrapping_subject_walk_armless_muscle_lengths.sto"));
  ASSERT_EQ(q.nrow(), ref.nrow());
  ModelData data(*model);
  PathData paths(*model);
  Eigen::VectorXd qq = model->defaultCoordinates(), u = Eigen::VectorXd::Zero(model->ncoord());
  const double toRad = q.inDegrees() ? M_PI / 180.0 : 1.0;
  double worst = 0;
  std::string where;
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
      const double err = std::abs(paths.length[m] - ref.data(r, col));
      if (err > worst) {
        worst = err;
        where = model->muscles()[m].name + " at t = " + std::to_string(q.time[r]);
      }
    }
  }
  std::printf("testGeometryPathWrapping regression: max |dL| = %.3g m (%s) over %d frames x %d muscles\n", worst,
              where.c_str(), q.nrow(), model->nmuscle());
  EXPECT_LE(worst, 1e-6);
}

}  // namespace
}  // namespace gaitapp
