// OpenSim's wrapping oracle test_wrapAllVis.osim (../shared; skipped without it), with one wrap
// object activated and moved as tools/make_wrap_surfaces_golden.py does (the file's objects
// are all inactive): vas_int_r's length and knee moment arm over the sphere (quadrant +x) and
// the cylinder against OpenSim 4.6 at 100 random knee angles (tests/data/wrapping/). The
// ellipsoid and torus golden files are there for when those surfaces are implemented.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <gtest/gtest.h>

#include "core/model/model.h"
#include "core/muscle/muscle_paths.h"
#include "max_error.h"
#include "test_support.h"

namespace gaitapp {
namespace {

struct Row {
  double q = 0, length = 0, straight = 0, momentArm = 0;
};

// The golden rows and the translation named in the header ("translation (x, y, z)").
std::vector<Row> readGolden(const std::string& variant, std::string& translation) {
  std::ifstream in(test::dataPath("wrapping/test_wrapAllVis_" + variant + ".tsv"));
  std::string line;
  std::getline(in, line);
  const size_t a = line.find("translation (");
  if (a != std::string::npos) {
    translation = line.substr(a + 13, line.find(')', a) - a - 13);
    for (char& c : translation)
      if (c == ',') c = ' ';
  }
  std::getline(in, line);  // column labels
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::istringstream is(line);
    std::string kind;
    Row r;
    if (is >> kind >> r.q >> r.length >> r.straight >> r.momentArm) rows.push_back(r);
  }
  return rows;
}

// The oracle's text with only `object` active (moved to `translation`) and only its PathWrap.
std::string variantXml(std::string xml, const std::string& object, const std::string& translation) {
  const size_t at = xml.find("name=\"" + object + "\"");
  EXPECT_NE(at, std::string::npos) << object;
  const size_t act = xml.find("<active>false</active>", at);
  xml.replace(act, 22, "<active>true</active>");
  const size_t t0 = xml.find("<translation>", at), t1 = xml.find("</translation>", at);
  xml.replace(t0 + 13, t1 - t0 - 13, translation);
  for (size_t p = xml.find("<PathWrap>"); p != std::string::npos;) {
    const size_t end = xml.find("</PathWrap>", p) + 11;
    if (xml.substr(p, end - p).find("<wrap_object>" + object + "</wrap_object>") == std::string::npos) {
      xml.erase(p, end - p);
      p = xml.find("<PathWrap>", p);
    } else {
      p = xml.find("<PathWrap>", end);
    }
  }
  return xml;
}

void checkVariant(const std::string& variant, const std::string& object, double lengthTol, double momentArmTol) {
  GAITAPP_REQUIRE_SHARED(osim, "reference/opensim-models/oracles/wrapping/test_wrapAllVis.osim");
  std::string translation;
  const std::vector<Row> rows = readGolden(variant, translation);
  ASSERT_EQ(rows.size(), 100u);
  ASSERT_FALSE(translation.empty());
  const std::string dir = test::tempDir("wrap_all_vis_" + variant), file = dir + "/model.osim";
  std::ofstream(file) << variantXml(test::slurp(osim), object, translation);
  auto model = loadModel(file, test::builtinRegistry());
  std::filesystem::remove_all(dir);
  const int m = model->muscleIndex("vas_int_r"), j = model->coordinateIndex("knee_angle_r");
  ASSERT_GE(m, 0);
  ASSERT_GE(j, 0);
  ModelData data(*model);
  PathData paths(*model);
  test::MaxError length, momentArm;
  int wrapped = 0;
  for (const Row& r : rows) {
    Eigen::VectorXd q = model->defaultCoordinates();
    q[j] = r.q;
    for (int c = 0; c < model->ncoord(); ++c)
      if (model->coordinates()[c].independent >= 0)
        q[c] = model->coordinates()[c].coupling->value(q[model->coordinates()[c].independent]);
    setCoordinatesAndSpeeds(*model, data, q, Eigen::VectorXd::Zero(model->ncoord()));
    computeMusclePaths(*model, data, paths);
    length.add(paths.length[m] - r.length, [&] { return "q " + std::to_string(r.q); });
    momentArm.add(paths.momentArm(m, j) - r.momentArm, [&] { return "q " + std::to_string(r.q); });
    wrapped += std::abs(r.length - r.straight) > 1e-12;
  }
  std::cout << "test_wrapAllVis, " << variant << " (" << wrapped << " of 100 angles wrapped): max |dL| " << length
            << " m, max |dr| " << momentArm << " m\n";
  EXPECT_GT(wrapped, 10);
  EXPECT_TRUE(length.within(lengthTol));
  EXPECT_TRUE(momentArm.within(momentArmTol));
}

TEST(WrapAllVis, SphereQuadrantPlusXMatchesOpenSim) { checkVariant("sphere", "KnExt_at_fem_sphere_r", 1e-9, 1e-8); }

TEST(WrapAllVis, CylinderMatchesOpenSim) { checkVariant("cylinder", "KnExt_at_fem_r", 1e-9, 1e-8); }

}  // namespace
}  // namespace gaitapp
