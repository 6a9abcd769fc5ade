#pragma once
// Conversions from Simbody's small vectors and rotations to Eigen (one place for them).
#include <Eigen/Core>
#include <SimTKcommon.h>

namespace gaitapp {

inline Eigen::Vector3d toEigen(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }

inline Eigen::Matrix3d toEigen(const SimTK::Rotation& R) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = R[i][j];
  return m;
}

}  // namespace gaitapp
