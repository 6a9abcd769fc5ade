#include "core/io/table.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/common/error.h"
#include "max_error.h"
#include "test_support.h"

namespace gaitapp {
namespace {

std::string writeFile(const std::string& dir, const std::string& name, const std::string& text) {
  std::string p = dir + "/" + name;
  std::ofstream(p) << text;
  return p;
}

// The message of the InputError thrown by f, or "" if none.
template <class F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* kGood =
    "Coordinates\nversion=1\nnRows=3\nnColumns=3\ninDegrees=yes\nsome comment\nendheader\n"
    "time\tknee\thip\n0.0\t1.0\t2.0\n0.1\t1.5\t2.5\n0.2\t2.0\t3.5\n";

TEST(Table, ReadsStorageHeaderAndData) {
  std::string d = test::tempDir("table");
  Table t = readStorage(writeFile(d, "a.sto", kGood));
  EXPECT_EQ(t.name, "Coordinates");
  EXPECT_TRUE(t.inDegrees());
  EXPECT_EQ(t.header.at("nRows"), "3");
  ASSERT_EQ(t.ncol(), 2);
  EXPECT_EQ(t.labels[1], "hip");
  EXPECT_DOUBLE_EQ(t.data(2, 1), 3.5);
  EXPECT_EQ(t.lines[0], 9);
  EXPECT_EQ(t.comments.at(0), "some comment");
}

TEST(Table, StorageRoundTripIsExact) {
  std::string d = test::tempDir("table");
  Table t;
  t.name = "rt";
  t.labels = {"a", "b"};
  t.time = Eigen::VectorXd::LinSpaced(5, 0.1, 0.5);
  t.data = Eigen::MatrixXd::Random(5, 2) * 1e3;
  t.data(0, 0) = 1.0 / 3.0;
  t.header["inDegrees"] = "no";
  writeStorage(t, d + "/rt.sto");
  Table back = readStorage(d + "/rt.sto");
  EXPECT_EQ(back.labels, t.labels);
  EXPECT_EQ(test::maxAbs(back.data - t.data), 0.0);
  EXPECT_EQ(test::maxAbs(back.time - t.time), 0.0);
  EXPECT_FALSE(back.inDegrees());
}

TEST(Table, TsvRoundTripIsExact) {
  std::string d = test::tempDir("table");
  Table t;
  t.firstLabel = "pose_id";
  t.labels = {"x", "y"};
  t.time = Eigen::VectorXd::LinSpaced(4, -1, 2);
  t.data = Eigen::MatrixXd::Random(4, 2);
  t.comments = {"made by a test"};
  writeTsv(t, d + "/rt.tsv");
  Table back = readTsv(d + "/rt.tsv");
  EXPECT_EQ(back.firstLabel, "pose_id");
  EXPECT_EQ(back.comments.at(0), "made by a test");
  EXPECT_EQ(test::maxAbs(back.data - t.data), 0.0);
}

TEST(Table, FormatDoubleIsShortestRoundTrip) {
  EXPECT_EQ(formatDouble(0.1), "0.1");
  double v = 0.30000000000000004;
  EXPECT_EQ(std::strtod(formatDouble(v).c_str(), nullptr), v);
}

TEST(Table, MissingEndheaderIsAnError) {
  std::string d = test::tempDir("table");
  std::string p = writeFile(d, "bad.sto", "name\nversion=1\ntime\ta\n0\t1\n");
  EXPECT_NE(errorOf([&] { readStorage(p); }).find("missing 'endheader'"), std::string::npos);
}

TEST(Table, WrongFieldCountNamesTheLine) {
  std::string d = test::tempDir("table");
  std::string p = writeFile(d, "bad.sto", "x\nendheader\ntime\ta\tb\n0\t1\t2\n0.1\t1\n");
  std::string e = errorOf([&] { readStorage(p); });
  EXPECT_NE(e.find("bad.sto:5"), std::string::npos) << e;
  EXPECT_NE(e.find("2 fields, expected 3"), std::string::npos) << e;
}

TEST(Table, NonNumberNamesTheColumn) {
  std::string d = test::tempDir("table");
  std::string p = writeFile(d, "bad.sto", "x\nendheader\ntime\ta\tb\n0\t1\tabc\n");
  std::string e = errorOf([&] { readStorage(p); });
  EXPECT_NE(e.find("not a number 'abc' in column b at line 4"), std::string::npos) << e;
}

TEST(Table, NaNNamesColumnAndLine) {
  std::string d = test::tempDir("table");
  std::string p = writeFile(d, "bad.sto", "x\nendheader\ntime\thip_flexion_r\n0\t1\n0.1\tNaN\n");
  std::string e = errorOf([&] { readStorage(p); });
  EXPECT_NE(e.find("NaN in column hip_flexion_r at line 5"), std::string::npos) << e;
}

TEST(Table, DuplicateLabelIsAnError) {
  std::string d = test::tempDir("table");
  std::string p = writeFile(d, "bad.sto", "x\nendheader\ntime\ta\ta\n0\t1\t2\n");
  std::string e = errorOf([&] { readStorage(p); });
  EXPECT_NE(e.find("duplicate column label 'a'"), std::string::npos) << e;
}

TEST(Table, NonIncreasingTimeIsAnError) {
  std::string d = test::tempDir("table");
  std::string p = writeFile(d, "bad.sto", "x\nendheader\ntime\ta\n0\t1\n0.2\t1\n0.1\t1\n");
  std::string e = errorOf([&] { readStorage(p); });
  EXPECT_NE(e.find("line 6 does not increase"), std::string::npos) << e;
}

TEST(Table, ColumnIndexListsCloseMatches) {
  std::string d = test::tempDir("table");
  Table t = readStorage(writeFile(d, "a.sto", kGood));
  EXPECT_EQ(t.columnIndex("hip"), 1);
  std::string e = errorOf([&] { t.columnIndex("knea"); });
  EXPECT_NE(e.find("a.sto"), std::string::npos) << e;
  EXPECT_NE(e.find("close matches: knee"), std::string::npos) << e;
}

TEST(Table, TimeRangeCheckNamesBothRanges) {
  Table t;
  t.source = "/x/grf.mot";
  t.labels = {"a"};
  t.time = Eigen::VectorXd::LinSpaced(13, 0.6, 1.8);
  t.data = Eigen::MatrixXd::Zero(13, 1);
  EXPECT_NO_THROW(requireTimeRange(t, 0.7, 1.8, "motion"));
  std::string e = errorOf([&] { requireTimeRange(t, 0.5, 1.9, "motion"); });
  EXPECT_NE(e.find("motion 0.5\u20131.9 s is not covered by grf.mot 0.6\u20131.8 s"), std::string::npos) << e;
}

TEST(Table, InterpolationLinearAndNaturalCubic) {
  Table t;
  t.labels = {"lin", "cub"};
  t.time = Eigen::VectorXd::LinSpaced(41, 0.0, 2.0);
  t.data.resize(41, 2);
  for (int i = 0; i < 41; ++i) {
    t.data(i, 0) = 3 * t.time[i] + 1;
    t.data(i, 1) = std::sin(t.time[i]);
  }
  Eigen::VectorXd out(2);
  interpolateLinear(t, 0.333, out);
  EXPECT_NEAR(out[0], 3 * 0.333 + 1, 1e-12);
  Eigen::MatrixXd m = naturalCubicSecondDerivs(t);
  interpolateCubic(t, m, 1.01, out);
  EXPECT_NEAR(out[1], std::sin(1.01), 1e-6);  // h = 0.05: cubic error ~ h^4
  EXPECT_NEAR(out[0], 3 * 1.01 + 1, 1e-12);   // exact on a line
}

TEST(Table, ReadsReferenceFormats) {
  GAITAPP_REQUIRE_REFERENCE(ik, "subject01_walk1/subject01_walk1_ik.mot");
  GAITAPP_REQUIRE_REFERENCE(grf, "subject01_walk1/subject01_walk1_grf.mot");
  GAITAPP_REQUIRE_REFERENCE(poses, "muscle_paths/leg6dof9musc_poses.tsv");
  Table a = readStorage(ik);
  EXPECT_EQ(a.nrow(), 211);
  EXPECT_EQ(a.ncol(), 23);
  EXPECT_TRUE(a.inDegrees());
  Table g = readStorage(grf);
  EXPECT_EQ(g.nrow(), 1501);
  EXPECT_EQ(g.ncol(), 18);
  Table p = readTsv(poses);
  EXPECT_EQ(p.firstLabel, "pose_id");
  EXPECT_EQ(p.nrow(), 51);
  EXPECT_EQ(p.labels.size(), 7u);
}

}  // namespace
}  // namespace gaitapp
