#include "core/muscle/wrap_surfaces.h"

#include <cfloat>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

namespace gaitapp {

namespace {

using V3 = Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;
constexpr double kRoundoff = 2e-13;   // OpenSim's ROUNDOFF_ERROR
constexpr double kLineEps = 1e-5;     // OpenSim's LINE_EPSILON
constexpr double kTangency = 0.1 * kPi / 180.0;  // tangency tolerance of the correction, rad
constexpr int kMaxTangencyIterations = 100;
constexpr double kWrapSegment = 0.002;  // OpenSim samples wraps every 2 mm (m)
const V3 kAxisPoint(0, 0, -1), kAxis(0, 0, 1);

int sideOf(double v) { return v >= 0.0 ? 1 : -1; }

// Unit vector of a, or zero when |a| is below machine epsilon; returns |a|.
double normalizeOrZero(const V3& a, V3& out) {
  const double mag = a.norm();
  if (mag >= DBL_EPSILON) out = a * (1.0 / mag);
  else out.setZero();
  return mag;
}

V3 normalized(const V3& a) {
  V3 out;
  normalizeOrZero(a, out);
  return out;
}

// Closest point on the line through linePt with direction `line` (not necessarily unit) to pt;
// t is the parameter in units of |line|.
V3 closestOnLine(const V3& pt, const V3& linePt, const V3& line, double* tOut = nullptr) {
  V3 v1, v2;
  const double mag = normalizeOrZero(pt - linePt, v1);
  const double mag2 = normalizeOrZero(line, v2);
  const double t = v1.dot(v2) * mag;
  if (tOut) *tOut = t / mag2;
  return linePt + t * v2;
}

double det3(const V3& a, const V3& b, const V3& c) { return a.dot(b.cross(c)); }

// Closest points of the lines p1-p2 and p3-p4: pInt1 = p1 + s (p2 - p1), pInt2 = p3 + t (p4 - p3).
// False (and NaN results) for parallel lines.
bool intersectLines(const V3& p1, const V3& p2, const V3& p3, const V3& p4, V3& pInt1, double& s, V3& pInt2,
                    double& t) {
  V3 u1, u2;
  const double mag1 = normalizeOrZero(p2 - p1, u1);
  const double mag2 = normalizeOrZero(p4 - p3, u2);
  const V3 cross = u1.cross(u2);
  const double denom = cross.squaredNorm();
  if (std::abs(denom) <= kRoundoff) {
    s = t = std::numeric_limits<double>::quiet_NaN();
    pInt1 = pInt2 = V3::Constant(std::numeric_limits<double>::quiet_NaN());
    return false;
  }
  const V3 d = p3 - p1;
  t = det3(d, u1, cross) / denom;
  pInt2 = p3 + t * u2;
  s = det3(d, u2, cross) / denom;
  pInt1 = p1 + s * u1;
  s /= mag1;
  t /= mag2;
  return true;
}

// Intersection of the segment pt1-pt2 with the plane n.x + d = 0 (within LINE_EPSILON of the ends).
bool intersectSegmentPlane(const V3& pt1, const V3& pt2, const V3& n, double d, V3& inter) {
  const V3 v = pt2 - pt1;
  const double dot = v.dot(n);
  if (std::abs(dot) < kLineEps) return false;
  const double t = (-d - n[0] * pt1[0] - n[1] * pt1[1] - n[2] * pt1[2]) / dot;
  if (t < -kLineEps || t > 1.0 + kLineEps) return false;
  inter = pt1 + t * v;
  return true;
}

// The two tangent points (in the plane normal to z through p) of the lines from p to the
// cylinder; also the distance from p to the axis.
void cylinderTangents(double radius, const V3& p, const V3& pAxis, V3& ra, V3& rb, double& axisDist) {
  V3 v;
  axisDist = normalizeOrZero(p - pAxis, v);
  const double sinTheta = radius / axisDist;
  double dist = radius * sinTheta;
  const V3 foot = pAxis + dist * v;
  dist = std::sqrt(radius * radius - dist * dist);
  const V3 u = kAxis.cross(v);
  ra = foot + dist * u;
  rb = foot - dist * u;
}

// Helix through r1 (radial angle and axial distance to r2) and its length.
void cylinderHelix(double radius, bool longWrap, SurfaceWrap& w) {
  const V3 a1 = closestOnLine(w.r1, kAxisPoint, kAxis);
  const V3 a2 = closestOnLine(w.r2, kAxisPoint, kAxis);
  w.axial = (a2 - a1).dot(kAxis);
  const V3 u = w.r1 - a1, v = w.r2 - a2;
  w.theta = std::atan2(u.cross(v).dot(kAxis), u.dot(v));
  if (longWrap) w.theta = 2.0 * kPi - w.theta;
  w.sense = longWrap ? -1.0 : 1.0;
  const double x = radius * w.theta, y = w.axial;
  w.length = std::sqrt(x * x + y * y);
}

// OpenSim's tangency correction: when the line p -> r leaves r at an angle to the axis that
// differs from the helix's by more than kTangency, r slides along its generator (1.5 times the
// step to where the line p-w meets the generator). True when it moved.
bool correctTangentPoint(const V3& p, V3& r, const V3& w) {
  const V3 pr = normalized(r - p), rw = normalized(w - r);
  const double alpha = std::acos(pr.dot(kAxis)), omega = std::acos(rw.dot(kAxis));
  if (!(std::abs(alpha - omega) > kTangency)) return false;
  const V3 pa = closestOnLine(p, r, kAxis), wa = closestOnLine(w, r, kAxis);
  V3 i1, i2;
  double s, t;
  if (!intersectLines(p, w, pa, wa, i1, s, i2, t)) return false;
  r += 1.5 * (i2 - r);
  return true;
}

}  // namespace

Eigen::Vector3d cylinderWrapPoint(const SurfaceWrap& w, double t) {
  const double a = w.sense * t * w.theta;
  const double c = std::cos(a), s = std::sin(a);
  const V3& r = w.r1;
  return V3(c * r[0] - s * r[1], s * r[0] + c * r[1], r[2]) + kAxis * (t * w.axial);
}

SurfaceWrap wrapCylinder(const WrapSurface& c, const V3& p1, const V3& p2, bool singleWrap) {
  SurfaceWrap out;
  const double R = c.radius, R2 = R * R;
  const bool constrained = c.wrapSign != 0;
  const int ax = c.wrapAxis, sg = c.wrapSign;
  bool farSide = false, longWrap = false;
  WrapStatus code = WrapStatus::Wrapped;

  // A point inside the (infinite) cylinder: no wrap.
  if (p1[0] * p1[0] + p1[1] * p1[1] < R2 || p2[0] * p2[0] + p2[1] * p2[1] < R2) {
    out.status = WrapStatus::InsideRadius;
    return out;
  }
  // Closest approach of the segment to the cylinder's axis segment.
  V3 near12, near00;
  double t12, t00;
  intersectLines(p1, p2, V3(0, 0, -0.5 * c.length), V3(0, 0, 0.5 * c.length), near12, t12, near00, t00);
  const bool crosses = (near12 - near00).squaredNorm() < R2 && t12 > 0.0 && t12 < 1.0;
  if (!constrained) {
    if (!crosses) return out;
    code = WrapStatus::Mandatory;
  }

  // Tangent point candidates in the planes normal to the axis through p1 and p2.
  const V3 p11 = closestOnLine(p1, kAxisPoint, kAxis), p22 = closestOnLine(p2, kAxisPoint, kAxis);
  V3 r1a, r1b, r2a, r2b;
  double d11, d22;
  cylinderTangents(R, p1, p11, r1a, r1b, d11);
  cylinderTangents(R, p2, p22, r2a, r2b, d22);

  if (constrained) {
    if (sideOf(p1[ax]) == sg || sideOf(p2[ax]) == sg) {
      if (crosses) code = WrapStatus::Mandatory;
      else if (sideOf(p1[ax]) != sideOf(p2[ax]) && sideOf(near12[ax]) != sg) code = WrapStatus::Wrapped;
      else return out;
    }
    const V3 m1a = r1a - p11, m1b = r1b - p11, m2a = r2a - p22, m2b = r2b - p22;
    const double alpha = std::acos(m1a.dot(m2b) / (m1a.norm() * m2b.norm()));
    const double beta = std::acos(m1b.dot(m2a) / (m1b.norm() * m2a.norm()));
    // Pair A = (r1a, r2b) or B = (r1b, r2a), by which candidates lie on the active side.
    const bool s1a = sideOf(r1a[ax]) == sg, s1b = sideOf(r1b[ax]) == sg, s2a = sideOf(r2a[ax]) == sg,
               s2b = sideOf(r2b[ax]) == sg;
    bool pairA;
    bool none = false;
    if (s1a && s1b) pairA = !s2a;
    else if (s1a) pairA = true;
    else if (s1b) pairA = false;
    else if (s2a) pairA = false;
    else if (s2b) pairA = true;
    else {
      none = true;
      pairA = alpha > beta;
    }
    out.r1 = pairA ? r1a : r1b;
    out.r2 = pairA ? r2b : r2a;
    farSide = none ? true : (pairA ? alpha > beta : !(alpha > beta));
    // A wrap over more than half the cylinder.
    const V3 sumMuscle = (out.r1 - p1) + (out.r2 - p2), sumR = (out.r1 - p11) + (out.r2 - p22);
    if (sumR.dot(sumMuscle) < 0.0) longWrap = true;
  } else {
    // Unconstrained: the pair whose radial directions agree most.
    const V3 m1a = normalized(r1a - p11), m1b = normalized(r1b - p11), m2a = normalized(r2a - p22),
             m2b = normalized(r2b - p22);
    const double d1 = m1a.dot(m2a), d2 = m1a.dot(m2b), d3 = m1b.dot(m2a), d4 = m1b.dot(m2b);
    if (d1 > d2 && d1 > d3 && d1 > d4) { out.r1 = r1a; out.r2 = r2a; }
    else if (d2 > d3 && d2 > d4) { out.r1 = r1a; out.r2 = r2b; }
    else if (d3 > d4) { out.r1 = r1b; out.r2 = r2a; }
    else { out.r1 = r1b; out.r2 = r2b; }
  }

  // The apex: the cylinder's edge point in the plane of p1, p2 and the axis point nearest the
  // segment's point that divides it in the ratio of the axis distances.
  const double t = d11 / (d11 + d22);
  const V3 mpt = p1 + t * (p2 - p1);
  const V3 axisPt = closestOnLine(mpt, kAxisPoint, kAxis);
  const V3 l1 = normalized(p1 - axisPt), l2 = normalized(p2 - axisPt);
  V3 normal = l1.cross(l2);
  normal = normal / normal.norm();
  normalizeOrZero(normal, normal);
  const V3 apex1 = axisPt + R * normalized(kAxis.cross(normal));
  const V3 apex2 = axisPt + R * normalized(normal.cross(kAxis));
  const bool nearer1 = (mpt - apex1).squaredNorm() < (mpt - apex2).squaredNorm();
  const V3 apex = (farSide ? !nearer1 : nearer1) ? apex1 : apex2;

  // Slide r1 and r2 along their generators to the plane through p1, p2 and the apex.
  const V3 u = normalized(p1 - apex), v = normalized(p2 - apex);
  V3 n = u.cross(v);
  n = n / n.norm();
  const double d = -p1[0] * n[0] - p1[1] * n[1] - p1[2] * n[2];
  V3 r1p, r2p;
  const bool r1Hits = intersectSegmentPlane(out.r1 - 10.0 * kAxis, out.r1 + 10.0 * kAxis, n, d, r1p);
  const bool r2Hits = intersectSegmentPlane(out.r2 - 10.0 * kAxis, out.r2 + 10.0 * kAxis, n, d, r2p);
  // (OpenSim passes the axis points p22 and p11 as line directions here; kept for equality.)
  if (r1Hits && (closestOnLine(r1p, p11, p22) - p22).squaredNorm() < (p11 - p22).squaredNorm()) out.r1 = r1p;
  if (r2Hits && (closestOnLine(r2p, p22, p11) - p11).squaredNorm() < (p22 - p11).squaredNorm()) out.r2 = r2p;

  // Both tangent points beyond the cylinder's ends: no wrap.
  const double halfL = 0.5 * c.length;
  if ((out.r1[2] < -halfL || out.r1[2] > halfL) && (out.r2[2] < -halfL || out.r2[2] > halfL)) return out;

  // The helix from r1 to r2; with several wraps on the path, OpenSim corrects r1 and r2
  // until the straight parts leave them at the helix's pitch (within kTangency).
  int iterations = 0;
  for (;;) {
    cylinderHelix(R, longWrap, out);
    if (singleWrap) break;
    const int nseg = std::max(1, static_cast<int>(out.length / kWrapSegment));
    if (nseg < 2 || iterations >= kMaxTangencyIterations) break;
    const double ts = 1.0 / nseg;
    const V3 w1 = cylinderWrapPoint(out, ts);
    const bool moved1 = correctTangentPoint(p1, out.r1, w1);
    const V3 w2 = cylinderWrapPoint(out, 1.0 - ts);  // with the corrected r1, as OpenSim
    const bool moved2 = correctTangentPoint(p2, out.r2, w2);
    if (!moved1 && !moved2) break;
    ++iterations;
  }
  out.status = code;
  out.wraps = true;
  return out;
}

SurfaceWrap wrapSphere(const WrapSurface& sp, const V3& p1, const V3& p2) {
  SurfaceWrap out;
  const double R = sp.radius;
  bool farSide = false;
  WrapStatus code = WrapStatus::Wrapped;
  if (p1.norm() < R || p2.norm() < R) {
    out.status = WrapStatus::InsideRadius;
    return out;
  }
  // Does the segment cross the sphere (both roots of |p2 + l (p1 - p2)| = R in (0, 1))?
  const V3 ri = p1 - p2, mp = -p2;
  const double a = ri.dot(ri), b = -2.0 * mp.dot(ri), c = mp.dot(mp) - R * R;
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0) return out;
  const double l1 = (-b + std::sqrt(disc)) / (2.0 * a), l2 = (-b - std::sqrt(disc)) / (2.0 * a);
  if (!(0.0 < l1 && l1 < 1.0) || !(0.0 < l2 && l2 < 1.0) || l1 < l2) return out;
  const V3 p1p2 = normalized(p1 - p2), np2 = normalized(p2);
  const V3 hp2 = p1p2.cross(np2);
  // The line through the centre: the plane of the wrap is undefined (OpenSim reuses its
  // previous wrap); no wrap here.
  if (hp2.norm() < 0.00001) return out;
  const V3 n = normalized(hp2);

  // Tangent points from p in the plane with normal n: p + |p| cos(a) (cos(a) y -+ sin(a) z),
  // y towards the centre, z = n x y, sin(a) = R / |p|.
  auto tangents = [&](const V3& p, V3& ta, V3& tb) {
    const V3 y = normalized(-p);
    const V3 z = n.cross(y);
    const double ang = std::asin(R / p.norm());
    const double k = p.norm() * std::cos(ang);
    ta = p + k * (std::cos(ang) * y - std::sin(ang) * z);
    tb = p + k * (std::cos(ang) * y + std::sin(ang) * z);
  };
  V3 r1a, r1b, r2a, r2b;
  tangents(p1, r1a, r1b);
  tangents(p2, r2a, r2b);
  const V3 m1a = normalized(r1a), m1b = normalized(r1b), m2a = normalized(r2a), m2b = normalized(r2b);
  // The pair whose radial directions agree most; the other pair is kept for a flip.
  const double j1 = m1a.dot(m2a), j2 = m1a.dot(m2b), j3 = m1b.dot(m2a), j4 = m1b.dot(m2b);
  V3 o1, o2;
  if (j1 > j2 && j1 > j3 && j1 > j4) { out.r1 = r1a; out.r2 = r2a; o1 = r1b; o2 = r2b; }
  else if (j2 > j3 && j2 > j4) { out.r1 = r1a; out.r2 = r2b; o1 = r1b; o2 = r2a; }
  else if (j3 > j4) { out.r1 = r1b; out.r2 = r2a; o1 = r1a; o2 = r2b; }
  else { out.r1 = r1b; out.r2 = r2b; o1 = r1a; o2 = r2a; }

  if (sp.wrapSign != 0) {
    const int ax = sp.wrapAxis, sg = sp.wrapSign;
    if (sideOf(p1[ax]) == sg || sideOf(p2[ax]) == sg) {
      double tt;
      const V3 mm = closestOnLine(V3::Zero(), p1, p1p2, &tt);
      tt = -tt;  // p1p2 points from p2 to p1
      if (mm.squaredNorm() < R * R && tt > 0.0 && tt < 1.0) code = WrapStatus::Mandatory;
      else if (sideOf(p1[ax]) != sideOf(p2[ax]) && sideOf(mm[ax]) != sg) code = WrapStatus::Wrapped;
      else return out;
    }
    if (sideOf(p1[ax]) != sg || sideOf(p2[ax]) != sg) {
      V3 wrapAxis = V3::Zero();
      wrapAxis[ax] = sg;
      // The tangent points towards the sum of the directions to the centre ...
      const V3 toCentre = normalized(-p1 - p2);
      if (m1a.dot(toCentre) > m1b.dot(toCentre)) { out.r1 = r1a; o1 = r1b; }
      else { out.r1 = r1b; o1 = r1a; }
      if (m2a.dot(toCentre) > m2b.dot(toCentre)) { out.r2 = r2a; o2 = r2b; }
      else { out.r2 = r2b; o2 = r2a; }
      // ... flipped to the other pair when they leave the active side.
      if (normalized((out.r1 - p1) + (out.r2 - p2)).dot(wrapAxis) < 0.0) {
        out.r1 = o1;
        out.r2 = o2;
      }
      const V3 sumMuscle = (out.r1 - p1) + (out.r2 - p2), sumR = out.r1 + out.r2;
      if (sumR.dot(sumMuscle) < 0.0) farSide = true;
    }
  }
  // The great-circle arc. OpenSim gives a far-side arc the negative length -(2 pi - angle) R;
  // kept for equality (docs/wrapping.md).
  const V3 r1n = normalized(out.r1), r2n = normalized(out.r2);
  double angle = std::acos(r1n.dot(r2n));
  if (farSide) angle = -(2 * kPi - angle);
  out.length = R * angle;
  out.theta = angle;
  out.status = code;
  out.wraps = true;
  return out;
}

}  // namespace gaitapp
