#pragma once
// Muscle lengths and moment arms of a model against golden OpenSim files
// (<name>_poses.tsv, _lengths.tsv, _moment_arms.tsv as written by tools/model/make_golden.py
// and tools/model/make_models_golden.py). Shared by the path reference tests.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "core/io/table.h"
#include "core/model/model.h"
#include "core/model/model_data.h"
#include "core/muscle/muscle_paths.h"
#include "max_error.h"
#include "test_support.h"

namespace gaitapp::test {

struct Errors {
  MaxError length, momentArm;  // m; where: "pose|muscle[|coordinate]"
  int lengthRows = 0, momentArmRows = 0;
  double rigidOpenSim = 0;  // largest |OpenSim r| about a coordinate that moves the path rigidly, m
};

// Reads rows "pose_id muscle [coordinate] value" into a map keyed by the text fields.
inline std::map<std::string, double> readKeyed(const std::string& path, int nkeys) {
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

inline Errors compare(const std::string& mp, const std::string& dir, const std::string& modelName) {
  auto model = loadModel(mp, builtinRegistry());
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
        // A coordinate that moves the whole path rigidly (not spanned): r = -dL/dq = 0 exactly.
        // OpenSim reports a spurious value there for paths with several wraps (docs/wrapping.md);
        // it is recorded apart and ours must be 0.
        const auto& spanned = model->muscles()[m].spannedCoordinates;
        if (std::find(spanned.begin(), spanned.end(), c) == spanned.end()) {
          EXPECT_EQ(paths.momentArm(m, c), 0.0) << pid << mn;
          e.rigidOpenSim = std::max(e.rigidOpenSim, std::abs(ref));
          continue;
        }
        e.momentArm.add(err, [&] { return pid + mn + "|" + model->coordinates()[c].name; });
        if (a != arms.end()) ++e.momentArmRows;
      }
    }
  }
  return e;
}

}  // namespace gaitapp::test
