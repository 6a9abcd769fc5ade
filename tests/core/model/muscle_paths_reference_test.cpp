// Muscle lengths and moment arms against OpenSim 4.6 at the reference poses
// (../shared/reference/opensim46/muscle_paths; skipped when absent) and on the bundled
// model against the project's own OpenSim golden data (tests/data/bundled).
#include <gtest/gtest.h>

#include "core/muscle/path_golden.h"
#include "test_support.h"

namespace gaitapp {
namespace {

using test::compare;
using test::Errors;

TEST(MusclePathsReference, Gait2392MatchesOpenSim) {
  GAITAPP_REQUIRE_REFERENCE(dir, "muscle_paths/gait2392_thelen2003muscle_poses.tsv");
  Errors e = compare(test::referencePath("models/gait2392_thelen2003muscle.osim"), test::referencePath("muscle_paths"),
                     "gait2392_thelen2003muscle");
  std::printf("gait2392: max |dL| = %.3g m over %d rows, max |dr| = %.3g m over %d rows\n", e.length,
              e.lengthRows, e.momentArm, e.momentArmRows);
  EXPECT_GT(e.lengthRows, 18000);
  EXPECT_LE(e.length, 1e-6);
  EXPECT_LE(e.momentArm, 1e-5);
}

TEST(MusclePathsReference, Leg6Dof9MuscMatchesOpenSim) {
  GAITAPP_REQUIRE_REFERENCE(dir, "muscle_paths/leg6dof9musc_poses.tsv");
  Errors e = compare(test::referencePath("models/leg6dof9musc.osim"), test::referencePath("muscle_paths"),
                     "leg6dof9musc");
  std::printf("leg6dof9musc: max |dL| = %.3g m over %d rows, max |dr| = %.3g m over %d rows\n", e.length,
              e.lengthRows, e.momentArm, e.momentArmRows);
  EXPECT_GT(e.lengthRows, 400);
  EXPECT_LE(e.length, 1e-6);
  EXPECT_LE(e.momentArm, 1e-5);
}

TEST(MusclePathsReference, BundledModelMatchesOpenSimGolden) {
  Errors e = compare(test::sourceDir() + "/models/osim/komura2004_29dof86.osim", test::dataPath("bundled"),
                     "komura2004_29dof86");
  std::printf("bundled: max |dL| = %.3g m over %d rows, max |dr| = %.3g m over %d rows\n", e.length,
              e.lengthRows, e.momentArm, e.momentArmRows);
  EXPECT_GE(e.lengthRows, 86 * 101);
  EXPECT_LE(e.length, 1e-6);
  EXPECT_LE(e.momentArm, 1e-5);
}

}  // namespace
}  // namespace gaitapp
