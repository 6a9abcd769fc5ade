// The .trc reader: OpenSim's layout, units, missing markers, and located errors.
#include <cmath>

#include <gtest/gtest.h>

#include "core/common/error.h"
#include "core/io/trc.h"
#include "test_support.h"

namespace gaitapp {
namespace {

const std::string kHead =
    "PathFileType\t4\t(X/Y/Z)\tt.trc\n"
    "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n"
    "60.00\t60.00\t3\t2\tmm\t60.00\t1\t3\n"
    "Frame#\tTime\tA\t\t\tB\t\t\n"
    "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n"
    "\n";

std::string errorOf(const std::string& text) {
  try {
    parseTrc(text, "t.trc");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Trc, ReadsMillimetresAsMetresAndBlanksAsMissing) {
  const MarkerTrajectories m = parseTrc(kHead +
                                            "1\t0.0\t1000\t2000\t3000\t4\t5\t6\n"
                                            "2\t0.5\t1\t2\t3\t\t\t\n"
                                            "3\t1.0\t7\t8\t9\n",
                                        "t.trc");
  ASSERT_EQ(m.names, (std::vector<std::string>{"A", "B"}));
  ASSERT_EQ(m.nframe(), 3);
  EXPECT_DOUBLE_EQ(m.xyz(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(m.xyz(0, 5), 0.006);
  EXPECT_TRUE(std::isnan(m.xyz(1, 3)));
  EXPECT_TRUE(std::isnan(m.xyz(2, 4)));  // a short row: the trailing marker is missing
  EXPECT_EQ(m.lines[0], 7);
  EXPECT_EQ(m.nearestRow(0.74), 1);
  EXPECT_EQ(m.nearestRow(0.76), 2);
  EXPECT_EQ(m.nearestRow(-5), 0);
}

TEST(Trc, ReadsSubject01) {
  GAITAPP_REQUIRE_SHARED(trc, "reference/opensim-models/data/gait2392_pipeline/subject01_walk1.trc");
  const MarkerTrajectories m = readTrc(trc);
  EXPECT_EQ(m.nmarker(), 41);
  EXPECT_EQ(m.nframe(), 151);
  EXPECT_NEAR(m.xyz(0, 0), 0.61724762, 1e-12);  // R.ASIS x of frame 1, 617.247620 mm
}

TEST(Trc, BadInputNamesFileAndLine) {
  EXPECT_NE(errorOf("Nope\n").find("t.trc:1"), std::string::npos);
  EXPECT_NE(errorOf(kHead + "1\t0\t1\t2\t3\t4\t5\t6\t7\n").find("t.trc:7"), std::string::npos);
  EXPECT_NE(errorOf(kHead + "1\t0\t1\tx\t3\t4\t5\t6\n").find("t.trc:7"), std::string::npos);
  EXPECT_NE(errorOf(kHead + "1\t0\t1\t\t3\t4\t5\t6\n").find("some but not all"), std::string::npos);
  EXPECT_NE(errorOf(kHead + "1\t0.5\t1\t2\t3\t4\t5\t6\n2\t0.5\t1\t2\t3\t4\t5\t6\n").find("t.trc:8"), std::string::npos);
  std::string inches = kHead;
  inches.replace(inches.find("\tmm\t"), 4, "\tin\t");
  EXPECT_NE(errorOf(inches + "1\t0\t1\t2\t3\t4\t5\t6\n").find("unknown units"), std::string::npos);
  std::string count = kHead;
  count.replace(count.find("\t3\t2\t"), 5, "\t3\t3\t");
  EXPECT_NE(errorOf(count).find("t.trc:4"), std::string::npos);
}

}  // namespace
}  // namespace gaitapp
