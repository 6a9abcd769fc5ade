#pragma once
// The first muscle's path length and moment arm about the only coordinate of a one-coordinate
// test model at q (tests of path wrapping and of the .osim up-conversion).
#include <Eigen/Core>

#include "core/model/model.h"
#include "core/model/model_data.h"
#include "core/muscle/muscle_paths.h"

namespace gaitapp::test {

struct PathAt {
  double length, momentArm;  // m
};

inline PathAt onePathAt(const Model& m, double q) {
  ModelData d(m);
  PathData p(m);
  Eigen::VectorXd qq(1), u = Eigen::VectorXd::Zero(1);
  qq[0] = q;
  setCoordinatesAndSpeeds(m, d, qq, u);
  computeMusclePaths(m, d, p);
  return {p.length[0], p.momentArm(0, 0)};
}

}  // namespace gaitapp::test
