#include "core/render/scene.h"

#include <Eigen/Eigenvalues>

#include "core/muscle/muscle_paths.h"
#include "core/render/colormap.h"
#include "render_fixture.h"
#include "tests/max_error.h"

namespace gaitapp {
namespace {

TEST(Scene, ActivePathPointsSumToMuscleLength) {
  // The polyline the renderer draws has exactly the musculotendon length of muscle_paths.
  const Model& model = test::bundledModel();
  ModelData data(model);
  setCoordinatesAndSpeeds(model, data, test::syntheticPose(model, 0.3), Eigen::VectorXd::Zero(model.ncoord()));
  PathData paths(model);
  computeMusclePaths(model, data, paths);
  Eigen::Matrix<double, 3, Eigen::Dynamic> pts;
  test::MaxError maxErr;
  for (int m = 0; m < model.nmuscle(); ++m) {
    const int n = activePathPoints(model, data, m, pts);
    ASSERT_GE(n, 2);
    double L = 0;
    for (int k = 0; k + 1 < n; ++k) L += (pts.col(k + 1) - pts.col(k)).norm();
    maxErr.add(std::abs(L - paths.length[m]));
  }
  EXPECT_TRUE(maxErr.within(1e-12));
  EXPECT_THROW(activePathPoints(model, data, model.nmuscle(), pts), InputError);
}

TEST(Scene, BonesMusclesAndOverlayFromTheModel) {
  const Model& model = test::bundledModel();
  ModelData data(model);
  setCoordinates(model, data, model.defaultCoordinates());
  Eigen::VectorXd act = Eigen::VectorXd::LinSpaced(model.nmuscle(), 0, 1);
  SceneOverlay overlay;
  overlay.forces.push_back({Eigen::Vector3d(0, 0, 0.1), Eigen::Vector3d(0, 700, 0)});
  overlay.zmp = Eigen::Vector3d(0.02, 0, 0);
  overlay.footprints.push_back(Footprint{});
  Scene scene;
  buildScene(model, data, act, overlay, SceneOptions{}, scene);
  // One tube per muscle coloured by its activation.
  ASSERT_EQ(static_cast<int>(scene.lines.size()), model.nmuscle());
  EXPECT_FLOAT_EQ(scene.lines.front().color.r, viridis(0).r);
  EXPECT_FLOAT_EQ(scene.lines.back().color.g, viridis(1).g);
  // Pelvis and torso (>= 2 children) get ellipsoids; the femur capsule spans hip to knee.
  const auto& X = [&](const char* b) {
    return model.matter().getMobilizedBody(model.bodies()[model.bodyIndex(b)].mobod).getBodyTransform(data.state).p();
  };
  const SimTK::Vec3 hip = X("femur_r"), knee = X("tibia_r");
  bool femur = false;
  for (const Capsule& c : scene.capsules)
    if ((c.a - Eigen::Vector3d(hip[0], hip[1], hip[2])).norm() < 1e-12 &&
        (c.b - Eigen::Vector3d(knee[0], knee[1], knee[2])).norm() < 1e-3)
      femur = true;
  EXPECT_TRUE(femur);
  // Arrow length = force * scale; floor + footprint quads.
  ASSERT_EQ(scene.arrows.size(), 1u);
  EXPECT_NEAR((scene.arrows[0].tip - scene.arrows[0].tail).norm(), 0.7, 1e-12);
  EXPECT_EQ(scene.quads.size(), 2u);
  EXPECT_THROW(buildScene(model, data, Eigen::VectorXd::Zero(3), overlay, SceneOptions{}, scene), InputError);
}

TEST(Scene, TrunkEllipsoidHasTheBodysMomentRatios) {
  // A uniform solid ellipsoid with the scene's semi-axes (on the body axes) has moments
  // proportional to the body's diagonal moments: I_x ~ b^2 + c^2.
  const Model& model = test::bundledModel();
  ModelData data(model);
  setCoordinates(model, data, model.defaultCoordinates());
  SceneOptions opt;
  opt.muscles = false;
  opt.centerOfMass = false;
  Scene scene;
  buildScene(model, data, Eigen::VectorXd(), SceneOverlay{}, opt, scene);
  const BodySpec* torso = nullptr;
  for (const auto& b : model.spec().bodies)
    if (b.name == "torso") torso = &b;
  ASSERT_NE(torso, nullptr);
  Eigen::Matrix3d I;
  const auto& v = torso->inertia;
  I << v[0], 0, 0, 0, v[1], 0, 0, 0, v[2];
  // The ellipsoid centred at the torso COM (torso frame = ground orientation at the default pose).
  const int ti = model.bodyIndex("torso");
  const SimTK::Vec3 p = model.matter().getMobilizedBody(model.bodies()[ti].mobod).getBodyTransform(data.state).p();
  const Eigen::Vector3d com = Eigen::Vector3d(p[0], p[1], p[2]) + model.bodies()[ti].massCenter;
  const Ellipsoid* e = nullptr;
  for (const Ellipsoid& x : scene.ellipsoids)
    if ((x.center - com).norm() < 1e-12) e = &x;
  ASSERT_NE(e, nullptr);
  const Eigen::Vector3d r2 = e->radii.cwiseAbs2();
  const Eigen::Matrix3d Ie =
      e->R * Eigen::Vector3d(r2[1] + r2[2], r2[0] + r2[2], r2[0] + r2[1]).asDiagonal() * e->R.transpose();
  const double k = I.trace() / Ie.trace();
  EXPECT_LT((k * Ie - I).norm(), 1e-9 * I.norm());
  // Its volume is mass / density.
  EXPECT_NEAR(4.0 / 3.0 * M_PI * e->radii.prod(), torso->mass / opt.tissueDensity, 1e-12);
}

TEST(Scene, ProjectionPutsTheTargetAtTheViewportCentre) {
  const Camera cam = sagittalCamera(Eigen::Vector3d(0.3, 0.9, 0), 3.5);
  const Viewport vp{100, 50, 640, 360};
  auto p = projectToPixel(cam, vp, cam.target);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x(), 420, 1e-9);
  EXPECT_NEAR(p->y(), 230, 1e-9);
  // Sagittal view: forward (+x) is to the right, up is up (smaller pixel y).
  auto fwd = projectToPixel(cam, vp, cam.target + Eigen::Vector3d(0.1, 0.1, 0));
  EXPECT_GT(fwd->x(), 420);
  EXPECT_LT(fwd->y(), 230);
  // A point at the top of the field of view lands on the viewport's top edge.
  const double h = 3.5 * std::tan(0.5 * cam.fovy * M_PI / 180);
  EXPECT_NEAR(projectToPixel(cam, vp, cam.target + Eigen::Vector3d(0, h, 0))->y(), 50, 1e-9);
  EXPECT_FALSE(projectToPixel(cam, vp, cam.eye + Eigen::Vector3d(0, 0, 1)));
}

TEST(Scene, ViridisEndpointsAndMonotoneLightness) {
  EXPECT_NEAR(viridis(0).r, 0.267004, 1e-6);
  EXPECT_NEAR(viridis(1).g, 0.906157, 1e-6);
  EXPECT_NEAR(viridis(-3).b, viridis(0).b, 0);
  EXPECT_NEAR(viridis(std::nan("")).r, viridis(0).r, 0);
  // Viridis is designed with monotonically increasing lightness: check luma at 101 samples.
  double prev = -1;
  for (int i = 0; i <= 100; ++i) {
    const Rgba c = viridis(i / 100.0);
    const double luma = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
    EXPECT_GT(luma, prev);
    prev = luma;
  }
}

}  // namespace
}  // namespace gaitapp
