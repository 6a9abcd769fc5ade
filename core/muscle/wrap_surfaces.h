#pragma once
// One straight path segment p1-p2 wrapped over one surface, in the surface's own frame W
// (cylinder: axis = z, centred on the origin; sphere: centred on the origin). The
// construction is OpenSim 4.6's (WrapCylinder::wrapLine, WrapSphere::wrapLine), derived and
// discussed in docs/wrapping.md; the results equal OpenSim's to rounding.
#include <Eigen/Core>

namespace gaitapp {

/// OpenSim's WrapObject::WrapAction, in the same order.
enum class WrapStatus { NoWrap = 0, InsideRadius = 1, Wrapped = 2, Mandatory = 3 };

/// What a wrap object needs to wrap a segment.
struct WrapSurface {
  double radius = 0;  // m
  double length = 0;  // cylinder length along z, m (the tangent points must touch it)
  int wrapAxis = -1;  // quadrant: axis 0..2 of W, -1 for all
  int wrapSign = 0;   // quadrant: +1 or -1, 0 for all
};

/// The wrapped segment: p1 -> r1 (straight), r1 -> r2 over the surface (arc, `length`),
/// r2 -> p2 (straight). Tangent points in W, m.
struct SurfaceWrap {
  WrapStatus status = WrapStatus::NoWrap;
  bool wraps = false;            // true when r1, r2 and length describe a wrap
  Eigen::Vector3d r1 = Eigen::Vector3d::Zero(), r2 = Eigen::Vector3d::Zero();
  double length = 0;             // over the surface from r1 to r2, m
  // Cylinder: helix r(t) = Rz(sense t theta) r1 + t axial z, t in [0, 1].
  double theta = 0, axial = 0, sense = 1;
};

/// OpenSim's WrapCylinder. `singleWrap`: the path has one PathWrap (OpenSim then skips its
/// iterative tangency correction of r1 and r2).
SurfaceWrap wrapCylinder(const WrapSurface& c, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                         bool singleWrap);

/// OpenSim's WrapSphere (great-circle arc in the plane of p1, p2 and the centre).
SurfaceWrap wrapSphere(const WrapSurface& s, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2);

/// Point at parameter t in [0, 1] along a cylinder wrap's helix from r1 to r2, in W.
Eigen::Vector3d cylinderWrapPoint(const SurfaceWrap& w, double t);

}  // namespace gaitapp
