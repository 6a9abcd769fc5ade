#pragma once
// A muscle's current path: its active points with the tangent points of the wrap objects it
// wraps over inserted, as OpenSim 4.6's GeometryPath::applyWrapObjects builds it (several
// wraps iterated, PathWrap ranges, best segment by least length change). docs/wrapping.md.
#include <vector>

#include <Eigen/Core>

#include "core/model/model.h"
#include "core/muscle/wrap_surfaces.h"

namespace gaitapp {

/// The nodes of one muscle's current path, in ground. Sized once for the longest path.
struct PathNodes {
  Eigen::Matrix<double, 3, Eigen::Dynamic> p;  // 3 x capacity, node positions in ground, m
  Eigen::Matrix<double, 3, Eigen::Dynamic> pL; // 3 x capacity, the positions OpenSim measures straight
                                               // segments with (= p, except a tangent point moved by a
                                               // later iteration of several wraps: docs/wrapping.md), m
  Eigen::VectorXi body;                         // capacity, index into Model::bodies()
  Eigen::VectorXi point;                        // capacity, index into the muscle's path; -1 / -2: tangent
                                                // point r1 / r2
  Eigen::VectorXi wrap;                         // capacity, index into MuscleInfo::wraps; -1: path point
  Eigen::VectorXd arc;                          // capacity, length over a wrap surface from the
                                                // previous node to this one (0: straight), m
  std::vector<SurfaceWrap> surface;             // per PathWrap: its wrap when inserted (frame W)
  Eigen::Matrix<double, 3, Eigen::Dynamic> cached;  // 3 x 2 nwrap: first ground position of each
                                                    // tangent point measured in this evaluation, m
  std::vector<char> isCached;                   // 2 nwrap
  int n = 0;                                    // nodes in use

  explicit PathNodes(int capacity = 0);
  void resize(int capacity);
  int capacity() const { return static_cast<int>(body.size()); }
  /// True when the segment from node k-1 to node k lies on a wrap surface (its length is arc[k]).
  bool onSurface(const MuscleInfo& mi, int k) const;
};

/// Capacity a muscle's path can need: its points plus two tangent points per PathWrap.
int pathNodeCapacity(const MuscleInfo& mi);

/// Fills `nodes` with the active points of muscle mi (body poses X_GB, nbody) and inserts the
/// tangent points of its wraps. Allocates nothing when nodes has the capacity.
void buildPathNodes(const Model& model, const MuscleInfo& mi, const SimTK::State& s,
                    const std::vector<SimTK::Transform>& X_GB, PathNodes& nodes);

/// Points along the path in ground for drawing: straight segments as they are, arcs over a
/// wrap surface sampled about every `step` metres. Returns the number of columns written.
int samplePathNodes(const Model& model, const MuscleInfo& mi, const std::vector<SimTK::Transform>& X_GB,
                    const PathNodes& nodes, double step, Eigen::Matrix<double, 3, Eigen::Dynamic>& out);

}  // namespace gaitapp
