// Muscle lengths and moment arms against OpenSim 4.6 at the reference poses
// (../shared/reference/opensim46/muscle_paths; skipped when absent) and on the bundled
// model against the project's own OpenSim golden data (tests/data/bundled).
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "core/io/table.h"
#include "core/model/model.h"
#include "core/model/model_data.h"
#include "core/muscle/muscle_paths.h"
#include "max_error.h"
#include "test_support.h"

namespace gaitapp {
namespace {

struct Errors {
  test::MaxError length, momentArm;  // m
  int lengthRows = 0, momentArmRows = 0;
};

// Reads rows "pose_id muscle [coordinate] value" into a map keyed by the text fields.
std::map<std::string, double> readKeyed(const std::string& path, int nkeys) {
  std::ifstream in(path);
  std::map<std::string, double> out;
  std::string line;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) { header = true; continue; }
    std::istringstream is(line);
    std::string key, f;
    for (int i = 0; i < nkeys; ++i) { is >> f; key += f + "|"; }
    double v;
    is >> v;
    out[key] = v;
  }
  return out;
}

Errors compare(const std::string& mp, const std::string& dir, const std::string& modelName) {
  auto model = loadModel(mp, test::builtinRegistry());
  Table poses = readTsv(dir + "/" + modelName + "_poses.tsv");
  auto lengths = readKeyed(dir + "/" + modelName + "_lengths.tsv", 2);
  auto arms = readKeyed(dir + "/" + modelName + "_moment_arms.tsv", 3);
  ModelData data(*model);
  PathData paths(*model);
  Errors e;
  Eigen::VectorXd q(model->ncoord()), u = Eigen::VectorXd::Zero(model->ncoord());
  for (int r = 0; r < poses.nrow(); ++r) {
    for (int c = 0; c < model->ncoord(); ++c) q[c] = poses.data(r, poses.columnIndex(model->coordinates()[c].name));
    setCoordinatesAndSpeeds(*model, data, q, u);
    computeMusclePaths(*model, data, paths);
    std::string pid = std::to_string(static_cast<int>(poses.time[r])) + "|";
    for (int m = 0; m < model->nmuscle(); ++m) {
      const std::string& mn = model->muscles()[m].name;
      auto it = lengths.find(pid + mn + "|");
      EXPECT_NE(it, lengths.end()) << pid << mn;
      if (it == lengths.end()) continue;
      e.length.add(paths.length[m] - it->second, [&] { return pid + mn; });
      ++e.lengthRows;
      for (int c = 0; c < model->ncoord(); ++c) {
        auto a = arms.find(pid + mn + "|" + model->coordinates()[c].name + "|");
        double ref = a == arms.end() ? 0.0 : a->second;
        double err = paths.momentArm(m, c) - ref;
        if (a == arms.end() && std::abs(paths.momentArm(m, c)) <= 1e-6) err = 0;  // below print threshold
        e.momentArm.add(err, [&] { return pid + mn + "|" + model->coordinates()[c].name; });
        if (a != arms.end()) ++e.momentArmRows;
      }
    }
  }
  return e;
}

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
