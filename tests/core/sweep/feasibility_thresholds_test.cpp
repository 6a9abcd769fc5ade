// feasibilityThresholds: per group of a strength sweep, the strength below which no feasible
// gait was found, from sweep.tsv's k, status and feasibility columns.
#include "core/sweep/feasibility_thresholds.h"

#include <gtest/gtest.h>

namespace gaitapp {
namespace {

const char* const kTsv =
    "id\tmuscles\tk\tstatus\tgait_speed_m_s\tfeasibility\terror\twall_s\n"
    "a1\tgmed\t1\tok\t1.1\tfeasible\t-\t1\n"
    "a2\tgmed\t0.7\tok\t1.1\tfeasible\t-\t1\n"
    "a3\tgmed\t0.4\tok\t1.1\tinfeasible\t-\t1\n"
    "a4\tgmed\t0.1\tfailed\t-\t-\t2 no plan\t1\n"
    "b1\tvasti\t1\tok\t1.1\tinfeasible\t-\t1\n"
    "b2\tvasti\t0.7\tok\t1.1\tinfeasible\t-\t1\n"
    "c1\tgmax\t0.4\tok\t1.1\tfeasible\t-\t1\n"
    "c2\tgmax\t1\tok\t1.1\tfeasible\t-\t1\n";

TEST(FeasibilityThresholds, SmallestFeasibleStrengthPerGroup) {
  const std::vector<FeasibilityThreshold> t = feasibilityThresholds(kTsv);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].group, "gmed");
  EXPECT_EQ(t[0].threshold, 0.7);
  EXPECT_EQ(t[0].feasible, 2);
  EXPECT_EQ(t[0].infeasible, 1);
  EXPECT_EQ(t[0].failed, 1);
  EXPECT_EQ(t[0].studies.back(), (std::pair<double, int>{0.1, -1}));
  EXPECT_EQ(t[1].group, "vasti");
  EXPECT_EQ(t[1].feasible, 0);
  EXPECT_EQ(t[2].threshold, 0.4);
  EXPECT_EQ(t[2].studies.front().first, 1.0);  // by decreasing k
  EXPECT_EQ(thresholdsTsv(t),
            "group\tthreshold_k\tfeasible\tinfeasible\tfailed\ngmed\t0.7\t2\t1\t1\nvasti\tnone\t0\t2\t0\ngmax\t0.4\t2\t0\t0\n");
}

TEST(FeasibilityThresholds, NothingWithoutTheColumns) {
  EXPECT_TRUE(feasibilityThresholds("id\tk\tstatus\n a\t1\tok\n").empty());
  EXPECT_TRUE(feasibilityThresholds("").empty());
}

}  // namespace
}  // namespace gaitapp
