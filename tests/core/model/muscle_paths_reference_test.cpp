// Muscle lengths and moment arms against OpenSim 4.6 at the reference poses
// (../shared/reference/opensim46/muscle_paths; skipped when absent) and on the bundled
// model against the project's own OpenSim golden data (tests/data/bundled).
#include <iostream>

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
  std::cout << "gait2392: max |dL| = " << e.length << " m over " << e.lengthRows << " rows, max |dr| = "
            << e.momentArm << " m over " << e.momentArmRows << " rows\n";
  EXPECT_GT(e.lengthRows, 18000);
  EXPECT_TRUE(e.length.within(1e-9));
  EXPECT_TRUE(e.momentArm.within(1e-8));
}

TEST(MusclePathsReference, Leg6Dof9MuscMatchesOpenSim) {
  GAITAPP_REQUIRE_REFERENCE(dir, "muscle_paths/leg6dof9musc_poses.tsv");
  Errors e = compare(test::referencePath("models/leg6dof9musc.osim"), test::referencePath("muscle_paths"),
                     "leg6dof9musc");
  std::cout << "leg6dof9musc: max |dL| = " << e.length << " m over " << e.lengthRows << " rows, max |dr| = "
            << e.momentArm << " m over " << e.momentArmRows << " rows\n";
  EXPECT_GT(e.lengthRows, 400);
  EXPECT_TRUE(e.length.within(1e-9));
  EXPECT_TRUE(e.momentArm.within(1e-8));
}

TEST(MusclePathsReference, BundledModelMatchesOpenSimGolden) {
  Errors e = compare(test::sourceDir() + "/models/osim/komura2004_29dof86.osim", test::dataPath("bundled"),
                     "komura2004_29dof86");
  std::cout << "bundled: max |dL| = " << e.length << " m over " << e.lengthRows << " rows, max |dr| = "
            << e.momentArm << " m over " << e.momentArmRows << " rows\n";
  EXPECT_GE(e.lengthRows, 86 * 101);
  EXPECT_TRUE(e.length.within(1e-9));
  EXPECT_TRUE(e.momentArm.within(1e-8));
}

}  // namespace
}  // namespace gaitapp
