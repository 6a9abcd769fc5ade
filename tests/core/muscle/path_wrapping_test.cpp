// Wrapped muscle paths on a pulley fixture: a cylinder coaxial with a pin joint, so that
// while the path wraps its moment arm is exactly the radius; moment arms against central
// differences of the length; continuity where the path starts touching.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "core/model/model.h"
#include "core/model/model_data.h"
#include "core/model/osim_reader.h"
#include "core/muscle/muscle_paths.h"
#include "one_coordinate_path.h"
#include "test_support.h"

namespace gaitapp {
namespace {

constexpr double kRadius = 0.04;

std::string replaceOnce(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

// tests/data/fixtures/pendulum.osim with the muscle from ground (0.3, 1, 0) (level with the
// pin, 0.3 m to its right) to the bob's (-0.3, 0, 0.02), over a cylinder on the bob coaxial
// with the pin. OpenSim 4.6 gives on this model (tools: same edits of pendulum.osim)
// L(-0.2) = 0.597676000 m, r(-0.2) = -0.039977598428 m, L(0.2674) = 0.594981517 m.
// The drum sits 0.05 m below the path's plane: with an end exactly in the cylinder's mid-plane
// OpenSim's construction turns on the rounding of a zero vector (docs/wrapping.md, step 5).
std::unique_ptr<Model> pulley(const std::string& quadrant, const std::string& cylinderZ = "-0.05") {
  std::ifstream in(test::dataPath("fixtures/pendulum.osim"));
  std::stringstream ss;
  ss << in.rdbuf();
  std::string t = ss.str();
  t = replaceOnce(t, "<location>0.1 0.9 0</location>", "<location>0.3 1 0</location>");
  t = replaceOnce(t, "<location>0.05 -0.3 0</location>", "<location>-0.3 0 0.02</location>");
  t = replaceOnce(t, "<inertia>0.05 0.01 0.05 0 0 0</inertia>",
                  "<inertia>0.05 0.01 0.05 0 0 0</inertia>\n<WrapObjectSet><objects><WrapCylinder name=\"drum\">"
                  "<xyz_body_rotation>0 0 0</xyz_body_rotation><translation>0 0 " + cylinderZ + "</translation>"
                  "<quadrant>" + quadrant + "</quadrant><radius>0.04</radius><length>0.2</length>"
                  "</WrapCylinder></objects></WrapObjectSet>");
  t = replaceOnce(t, "<PathWrapSet>\n\t\t\t\t\t\t\t<objects />",
                  "<PathWrapSet><objects><PathWrap name=\"w\"><wrap_object>drum</wrap_object>"
                  "<method>hybrid</method><range>-1 -1</range></PathWrap></objects>");
  t = replaceOnce(t, "<range>-1.5 1.5</range>", "<range>-3 3</range>");
  return Model::build(readOsimText(t, "pulley.osim"), test::builtinRegistry());
}

using test::PathAt;
PathAt at(const Model& m, double q) { return test::onePathAt(m, q); }

TEST(PathWrapping, PulleyMomentArmIsTheRadiusWhileWrapped) {
  auto m = pulley("all");
  ASSERT_EQ(m->wrapObjects().size(), 1u);
  // At q = 0 the straight line crosses the drum's axis (the wrap changes side there: a kink);
  // it wraps within about +-15 deg.
  EXPECT_NEAR(at(*m, -0.2).length, 0.597676000239804, 1e-9);  // OpenSim 4.6
  EXPECT_NEAR(at(*m, -0.2).momentArm, -0.039977598428, 1e-11);
  EXPECT_NEAR(at(*m, 0.2674).length, 0.594981517, 1e-9);
  for (double q : {-0.2, -0.1, 0.02, 0.05, 0.15}) {
    const PathAt e = at(*m, q);
    // The insertion sits 0.02 m off the plane: the wrap is a helix, its moment arm about the
    // pin is still the radius projected on the plane normal to the axis.
    const double h = 1e-6;
    const double fd = -(at(*m, q + h).length - at(*m, q - h).length) / (2 * h);
    std::printf("q = %+.2f: L = %.9f m, r = %.12f m, -dL/dq (central) = %.12f m\n", q, e.length, e.momentArm, fd);
    EXPECT_NEAR(std::abs(e.momentArm), kRadius, 2e-4);
    EXPECT_NEAR(e.momentArm, fd, 1e-8);
  }
  // The straight path (far from the drum): the moment arm is the distance from the pin to the line.
  const PathAt far = at(*m, 1.2);
  EXPECT_GT(std::abs(far.momentArm), 0.1);
}

TEST(PathWrapping, PlanarPulleyIsExact) {
  // Insertion in the drum's plane: OpenSim's construction is the exact geodesic there.
  auto m = pulley("all");
  ModelSpec spec = m->spec();
  for (auto& f : spec.forces)
    for (auto& p : f.path.points) p.location.z() = 0;
  auto planar = Model::build(spec, test::builtinRegistry());
  for (double q : {-0.2, -0.05, 0.1}) {
    const PathAt e = at(*planar, q);
    const double h = 1e-6;
    const double fd = -(at(*planar, q + h).length - at(*planar, q - h).length) / (2 * h);
    EXPECT_NEAR(std::abs(e.momentArm), kRadius, 1e-12);
    EXPECT_NEAR(e.momentArm, fd, 1e-8);
    // L = 2 sqrt(a^2 - R^2) + R (pi - |q| - 2 acos(R / a)) for a = 0.3: the radii to the two
    // ends are pi + q apart and the path wraps the short way.
    const double a = 0.3, R = kRadius;
    const double expected = 2 * std::sqrt(a * a - R * R) + R * (M_PI - std::abs(q) - 2 * std::acos(R / a));
    EXPECT_NEAR(e.length, expected, 1e-12);
  }
}

TEST(PathWrapping, LengthIsContinuousWhereThePathStartsTouching) {
  auto m = pulley("all");
  // Scan q: where the contact changes the length has no jump (steps of 1e-4 rad change the
  // length by at most |r| 1e-4 + O(1e-8)).
  double prev = at(*m, 0.1).length;
  int changes = 0;
  bool wrappedPrev = std::abs(std::abs(at(*m, 0.1).momentArm) - kRadius) < 1e-3;
  for (double q = 0.1 + 1e-4; q < 0.5; q += 1e-4) {
    const PathAt e = at(*m, q);
    EXPECT_LE(std::abs(e.length - prev), 0.31 * 1e-4 + 1e-7) << "q = " << q;
    const bool wrapped = std::abs(std::abs(e.momentArm) - kRadius) < 1e-3;
    if (wrapped != wrappedPrev) ++changes;
    wrappedPrev = wrapped;
    prev = e.length;
  }
  EXPECT_EQ(changes, 1);  // the path leaves the drum once in this range
}

TEST(PathWrapping, QuadrantKeepsThePathOnItsSide) {
  // +y: the path may only wrap over the drum's upper half; -y: the lower half. Both give a
  // moment arm of magnitude R, of opposite signs, at q = 0.
  auto up = pulley("+y"), down = pulley("-y");
  const PathAt eu = at(*up, 0.0), ed = at(*down, 0.0);
  EXPECT_NEAR(std::abs(eu.momentArm), kRadius, 2e-4);
  EXPECT_NEAR(std::abs(ed.momentArm), kRadius, 2e-4);
  EXPECT_LT(eu.momentArm * ed.momentArm, 0.0);
}

TEST(PathWrapping, RenderedPathFollowsTheDrum) {
  auto m = pulley("all");
  ModelData d(*m);
  Eigen::VectorXd q = Eigen::VectorXd::Constant(1, 0.1), u = Eigen::VectorXd::Zero(1);
  setCoordinatesAndSpeeds(*m, d, q, u);
  Eigen::Matrix<double, 3, Eigen::Dynamic> pts;
  const int n = activePathPoints(*m, d, 0, pts);
  ASSERT_GE(n, 4);  // origin, r1, arc samples (one per 5 mm), r2, insertion
  // Inner points lie on the drum (distance R from its axis, the z axis through the pin).
  const Eigen::Vector3d pin(0, 1, 0);
  for (int k = 1; k + 1 < n; ++k) {
    const Eigen::Vector3d v = pts.col(k) - pin;
    EXPECT_NEAR(std::hypot(v.x(), v.y()), kRadius, 1e-9) << k;
  }
}

}  // namespace
}  // namespace gaitapp
