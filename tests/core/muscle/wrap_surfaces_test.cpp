// Wrap surface geometry (core/muscle/wrap_surfaces.h): OpenSim's analytic cylinder cases
// (opensim-core OpenSim/Tests/Wrapping/testWrapCylinder.cpp, tolerance 1e-9), tangency, arc
// lengths, and how far OpenSim's cylinder construction is from the true geodesic.
#include <cmath>
#include <cstdio>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "core/muscle/wrap_surfaces.h"

namespace gaitapp {
namespace {

using V3 = Eigen::Vector3d;

WrapSurface unitCylinder() { return WrapSurface{1.0, 10.0, -1, 0}; }

void expectNear(const V3& a, const V3& b, double tol) {
  EXPECT_LE((a - b).norm(), tol) << a.transpose() << " vs " << b.transpose();
}

TEST(WrapCylinder, OpenSimAnalyticCaseTouchPoints) {
  const SurfaceWrap w = wrapCylinder(unitCylinder(), V3(2, -2, 0), V3(-2, 2.1, 0), true);
  ASSERT_TRUE(w.wraps);
  EXPECT_EQ(w.status, WrapStatus::Mandatory);
  expectNear(w.r1, V3(0.911437827766147, 0.411437827766148, 0), 1e-9);
  expectNear(w.r2, V3(0.441911556159668, 0.897058624913969, 0), 1e-9);
  EXPECT_NEAR(w.length, 0.689036814042993, 1e-9);
}

TEST(WrapCylinder, OpenSimAnalyticCasesReversed) {
  const SurfaceWrap w = wrapCylinder(unitCylinder(), V3(-2, 2.1, 0), V3(2, -2, 0), true);
  ASSERT_TRUE(w.wraps);
  expectNear(w.r2, V3(0.911437827766147, 0.411437827766148, 0), 1e-9);
  expectNear(w.r1, V3(0.441911556159668, 0.897058624913969, 0), 1e-9);
  EXPECT_NEAR(w.length, 0.689036814042993, 1e-9);
  for (bool reversed : {false, true}) {
    const V3 a(2, 0.9, 0), b(-2, 1, 0);
    const SurfaceWrap s = reversed ? wrapCylinder(unitCylinder(), b, a, true) : wrapCylinder(unitCylinder(), a, b, true);
    ASSERT_TRUE(s.wraps);
    EXPECT_NEAR(s.length, 0.0505974872969326, 1e-9);
  }
}

TEST(WrapCylinder, PointInsideDoesNotWrap) {
  const SurfaceWrap w = wrapCylinder(unitCylinder(), V3(0.5, 0, 0), V3(-2, 2, 0), true);
  EXPECT_FALSE(w.wraps);
  EXPECT_EQ(w.status, WrapStatus::InsideRadius);
  // A segment that misses an unconstrained cylinder does not wrap.
  EXPECT_FALSE(wrapCylinder(unitCylinder(), V3(2, 1.5, 0), V3(-2, 1.5, 0), true).wraps);
}

// In a plane normal to the axis the straight parts are tangent at r1, r2 and the arc is R theta.
TEST(WrapCylinder, PlanarWrapIsTangentAndCircular) {
  const SurfaceWrap w = wrapCylinder(unitCylinder(), V3(3, -0.5, 0.2), V3(-2.5, 0.7, 0.2), true);
  ASSERT_TRUE(w.wraps);
  for (const auto& [p, r] : {std::pair<V3, V3>{V3(3, -0.5, 0.2), w.r1}, {V3(-2.5, 0.7, 0.2), w.r2}}) {
    const V3 radial(r[0], r[1], 0);
    EXPECT_NEAR(radial.norm(), 1.0, 1e-12);
    EXPECT_NEAR((r - p).dot(radial), 0.0, 1e-12);  // tangent
  }
  const double angle = std::acos(V3(w.r1[0], w.r1[1], 0).dot(V3(w.r2[0], w.r2[1], 0)));
  EXPECT_NEAR(w.length, angle, 1e-12);
  // The helix ends at r2.
  expectNear(cylinderWrapPoint(w, 1.0), w.r2, 1e-12);
}

// True geodesic over the same two radial tangent lines: unroll the cylinder; the path is a
// straight line of horizontal run D and rise dz.
double geodesicLength(const V3& p1, const V3& p2, const SurfaceWrap& w) {
  const V3 r1(w.r1[0], w.r1[1], 0), r2(w.r2[0], w.r2[1], 0);
  const double d1 = (V3(p1[0], p1[1], 0) - r1).norm(), d2 = (V3(p2[0], p2[1], 0) - r2).norm();
  const double D = d1 + std::abs(w.theta) + d2, dz = p2[2] - p1[2];
  return std::sqrt(D * D + dz * dz);
}

TEST(WrapCylinder, OpenSimConstructionVersusGeodesic) {
  const V3 p1(2.5, -1.2, -1.5), p2(-2.0, 1.4, 2.0);
  const SurfaceWrap single = wrapCylinder(unitCylinder(), p1, p2, true);
  const SurfaceWrap corrected = wrapCylinder(unitCylinder(), p1, p2, false);
  ASSERT_TRUE(single.wraps && corrected.wraps);
  auto total = [&](const SurfaceWrap& w) { return (w.r1 - p1).norm() + w.length + (p2 - w.r2).norm(); };
  const double geo = geodesicLength(p1, p2, single);
  std::printf("cylinder 3-D wrap: geodesic %.12f, OpenSim single-wrap %.12f (+%.3g), corrected %.12f (+%.3g)\n",
              geo, total(single), total(single) - geo, total(corrected), total(corrected) - geo);
  // Both are paths over the surface, so no shorter than the geodesic; the tangency correction
  // (used by OpenSim with several wraps on a path) brings the length closer to it.
  EXPECT_GE(total(single), geo - 1e-12);
  EXPECT_GE(total(corrected), geo - 1e-12);
  EXPECT_LE(total(corrected) - geo, total(single) - geo + 1e-15);
  EXPECT_LT(total(single) - geo, 1e-2 * geo);
}

TEST(WrapSphere, TangentGreatCircle) {
  const WrapSurface s{0.8, 0, -1, 0};
  const V3 p1(2, 0.1, 0.05), p2(-1.5, -0.2, 0.3);
  const SurfaceWrap w = wrapSphere(s, p1, p2);
  ASSERT_TRUE(w.wraps);
  for (const auto& [p, r] : {std::pair<V3, V3>{p1, w.r1}, {p2, w.r2}}) {
    EXPECT_NEAR(r.norm(), 0.8, 1e-12);
    EXPECT_NEAR((r - p).dot(r), 0.0, 1e-12);
  }
  // r1, r2, p1, p2 and the centre are coplanar; the arc is R times the angle.
  const V3 n = p1.cross(p2).normalized();
  EXPECT_NEAR(w.r1.dot(n), 0.0, 1e-12);
  EXPECT_NEAR(w.r2.dot(n), 0.0, 1e-12);
  EXPECT_NEAR(w.length, 0.8 * std::acos(w.r1.normalized().dot(w.r2.normalized())), 1e-12);
  // A segment that misses the sphere does not wrap.
  EXPECT_FALSE(wrapSphere(s, V3(2, 1, 0), V3(-2, 1, 0)).wraps);
}

}  // namespace
}  // namespace gaitapp
