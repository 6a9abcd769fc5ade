#pragma once
// Musculotendon geometry for all muscles at once: path length, lengthening speed and
// moment arms with OpenSim's definition r = -dL/dq (total derivative along coordinate
// couplings). See docs/model_representation.md, "Muscle geometry".
#include <vector>

#include <Eigen/Core>

#include "core/model/model.h"
#include "core/model/model_data.h"
#include "core/muscle/path_wrapping.h"

namespace gaitapp {

struct PathData {
  explicit PathData(const Model& model);

  Eigen::VectorXd length;     // nmuscle, musculotendon length, m
  Eigen::VectorXd speed;      // nmuscle, lengthening speed, m/s
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> dLdu;  // nmuscle x nu, partial
                              // dL/du in mobility order (zero outside the spanned mobilities), m
  Eigen::MatrixXd momentArm;  // nmuscle x ncoord, r = -dL/dq along couplings, m (or -)
  // scratch (sized once)
  std::vector<SimTK::Transform> X_GB;                // nbody, body poses in ground
  PathNodes nodes;                                   // the current muscle's path (wrap tangent points included)
};

/// Computes every muscle's length, speed and moment arms at data.state, which must be
/// realized to Velocity (use setCoordinatesAndSpeeds). Allocates nothing.
void computeMusclePaths(const Model& model, ModelData& data, PathData& out);

/// Positions in ground along the path of muscle `muscle` (conditional points outside their
/// range are skipped, moving points are evaluated, arcs over wrap surfaces are sampled every
/// 5 mm) at data.state, which must be realized to Position. Writes the first n columns of
/// `points` (resized if it has too few) and returns n. Used by the renderer
/// (core/render/scene.h).
int activePathPoints(const Model& model, const ModelData& data, int muscle,
                     Eigen::Matrix<double, 3, Eigen::Dynamic>& points);

}  // namespace gaitapp
