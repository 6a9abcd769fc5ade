// The leading foot's share of the ground force in double support (core/gait/double_support_share):
// 0 at its contact, 1 at the trailing foot's toe off, inside [0, 1] and non-decreasing in
// between on the example plan; no share in single support.
#include "core/gait/double_support_share.h"

#include "core/study/study_compile.h"
#include "example_study.h"
#include "test_support.h"

namespace gaitapp {
namespace {

TEST(DoubleSupportShare, RisesFromZeroAtContactToOneAtToeOff) {
  const test::ExampleStudy& e = test::exampleStudy("normal_gait");
  const std::unique_ptr<GaitPlan> plan = e.planner->plan(e.p0);
  const double T = plan->cycleTime();
  const DoubleSupportShares shares(*plan, 0.0, 2 * T);
  int doubleSupports = 0;
  for (int lead = 0; lead < 2; ++lead)
    for (const StanceKeyframes& k : plan->stancePhases(lead, 0.0, 2 * T)) {
      if (k.tIc <= 0 || k.tIc > 1.5 * T) continue;
      // The trailing foot's toe off after this contact.
      double tTo = -1;
      for (const StanceKeyframes& o : plan->stancePhases(1 - lead, 0.0, 2 * T))
        if (o.tIc < k.tIc && o.tTo > k.tIc) tTo = o.tTo;
      ASSERT_GT(tTo, k.tIc);
      ++doubleSupports;
      const std::array<bool, 2> both = {true, true};
      EXPECT_EQ(shares.at(k.tIc, both).lead, lead);
      EXPECT_NEAR(shares.at(k.tIc, both).share, 0.0, 1e-12);
      EXPECT_NEAR(shares.at(tTo, both).share, 1.0, 1e-12);
      double previous = 0;
      for (int i = 1; i < 50; ++i) {
        const DoubleSupportShare s = shares.at(k.tIc + (tTo - k.tIc) * i / 50.0, both);
        EXPECT_EQ(s.lead, lead);
        EXPECT_GE(s.share, previous - 1e-12) << i;
        EXPECT_LE(s.share, 1.0);
        previous = s.share;
      }
      // Single support after the toe off: no share; one foot down: none either.
      EXPECT_EQ(shares.at(tTo + 0.02, both).lead, -1);
      EXPECT_EQ(shares.at(0.5 * (k.tIc + tTo), {true, false}).lead, -1);
    }
  EXPECT_GE(doubleSupports, 2);  // one per half cycle in (0, 1.5 T]
}

}  // namespace
}  // namespace gaitapp
