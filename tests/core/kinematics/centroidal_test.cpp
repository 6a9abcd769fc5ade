// COG Jacobian and centroidal momentum matrix against Simbody's system quantities and
// finite differences.
#include "core/kinematics/centroidal.h"

#include <random>

#include "core/common/registry.h"
#include "max_error.h"
#include "test_support.h"

namespace gaitapp {
namespace {

struct CentroidalTest : ::testing::Test {
  static void SetUpTestSuite() {
    model = loadModel(test::sourceDir() + "/models/osim/komura2004_29dof86.osim", test::builtinRegistry())
                .release();
  }
  static Model* model;
  // A seeded random state: rotations within +-0.5 rad, speeds within +-2.
  void randomState(int seed, Eigen::VectorXd& q, Eigen::VectorXd& u, Eigen::VectorXd& a) const {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> U(-1, 1);
    q = model->defaultCoordinates();
    u.resize(q.size());
    a.resize(q.size());
    for (int i = 0; i < q.size(); ++i) {
      q[i] += 0.5 * U(rng);
      u[i] = 2 * U(rng);
      a[i] = 10 * U(rng);
    }
  }
};
Model* CentroidalTest::model = nullptr;

TEST_F(CentroidalTest, CogJacobianTimesSpeedIsMassCenterVelocity) {
  ModelData d(*model);
  CentroidalData c(*model);
  Eigen::VectorXd q, u, a;
  test::MaxError worst;
  for (int seed = 0; seed < 5; ++seed) {
    randomState(seed, q, u, a);
    setCoordinatesAndSpeeds(*model, d, q, u);
    computeCentroidal(*model, d, c);
    const SimTK::Vec3 v = model->matter().calcSystemMassCenterVelocityInGround(d.state);
    const Eigen::Vector3d Ju = c.Jcog * u;
    for (int i = 0; i < 3; ++i) worst.add(std::abs(Ju[i] - v[i]));
    EXPECT_NEAR((c.cogVel - Ju).norm(), 0, 1e-12);
  }
  EXPECT_TRUE(worst.within(1e-12));
}

TEST_F(CentroidalTest, CogJacobianEqualsFiniteDifferenceInQ) {
  ModelData d(*model);
  CentroidalData c(*model);
  Eigen::VectorXd q, u, a;
  randomState(11, q, u, a);
  setCoordinatesAndSpeeds(*model, d, q, u);
  computeCentroidal(*model, d, c);
  const Eigen::MatrixXd J = c.Jcog;
  const double h = 1e-6;
  test::MaxError worst;
  for (int i = 0; i < q.size(); ++i) {
    Eigen::VectorXd qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    setCoordinates(*model, d, qp);
    const SimTK::Vec3 cp = model->matter().calcSystemMassCenterLocationInGround(d.state);
    setCoordinates(*model, d, qm);
    const SimTK::Vec3 cm = model->matter().calcSystemMassCenterLocationInGround(d.state);
    for (int k = 0; k < 3; ++k) worst.add(std::abs((cp[k] - cm[k]) / (2 * h) - J(k, i)));
  }
  EXPECT_TRUE(worst.within(1e-8));
}

TEST_F(CentroidalTest, MomentumMatrixTimesSpeedIsCentralAngularMomentum) {
  ModelData d(*model);
  CentroidalData c(*model);
  Eigen::VectorXd q, u, a;
  double scale = 0;
  test::MaxError worst;
  for (int seed = 20; seed < 25; ++seed) {
    randomState(seed, q, u, a);
    setCoordinatesAndSpeeds(*model, d, q, u);
    computeCentroidal(*model, d, c);
    const SimTK::SpatialVec h = model->matter().calcSystemCentralMomentum(d.state);
    const Eigen::Vector3d Au = c.A * u;
    for (int i = 0; i < 3; ++i) {
      worst.add(std::abs(Au[i] - h[0][i]));
      worst.add(std::abs(c.angMom[i] - h[0][i]));
      scale = std::max(scale, std::abs(h[0][i]));
    }
  }
  EXPECT_GT(scale, 1.0);
  EXPECT_TRUE(worst.within(1e-11));
}

// d/dt (J u) - J udot along q(t) = q0 + u0 t + a t^2 / 2 equals the analytic bias.
TEST_F(CentroidalTest, BiasTermsEqualFiniteDifferenceInTime) {
  ModelData d(*model);
  CentroidalData c(*model);
  Eigen::VectorXd q, u, a;
  randomState(31, q, u, a);
  const double h = 1e-5;
  Eigen::Vector3d vp = Eigen::Vector3d::Zero(), vm = vp, hp = vp, hm = vp;
  Eigen::Matrix<double, 6, 1> fp = Eigen::Matrix<double, 6, 1>::Zero(), fm = fp, fbias = fp;
  Eigen::MatrixXd Jf(6, q.size());
  const int calcn = model->bodyIndex("calcn_r");
  const Eigen::Vector3d heel(0.01, -0.01, 0.0);
  for (double t : {h, -h}) {
    setCoordinatesAndSpeeds(*model, d, q + u * t + 0.5 * a * t * t, u + a * t);
    computeCentroidal(*model, d, c);
    pointFrameJacobian(*model, d, c, calcn, heel, Jf, fbias);
    (t > 0 ? vp : vm) = c.cogVel;
    (t > 0 ? hp : hm) = c.angMom;
    (t > 0 ? fp : fm) = Jf * (u + a * t);
  }
  setCoordinatesAndSpeeds(*model, d, q, u);
  computeCentroidal(*model, d, c);
  pointFrameJacobian(*model, d, c, calcn, heel, Jf, fbias);
  const Eigen::Vector3d cogBiasFd = (vp - vm) / (2 * h) - c.Jcog * a;
  const Eigen::Vector3d angBiasFd = (hp - hm) / (2 * h) - c.A * a;
  const Eigen::Matrix<double, 6, 1> footBiasFd = (fp - fm) / (2 * h) - Jf * a;
  EXPECT_GT(c.cogBias.norm(), 0.1);
  EXPECT_GT(c.angBias.norm(), 0.1);
  EXPECT_LT((cogBiasFd - c.cogBias).norm(), 1e-5 * (1 + c.cogBias.norm()));
  EXPECT_LT((angBiasFd - c.angBias).norm(), 1e-5 * (1 + c.angBias.norm()));
  EXPECT_LT((footBiasFd - fbias).norm(), 1e-5 * (1 + fbias.norm()));
}

// The point-frame Jacobian times u equals Simbody's station velocity and body angular velocity.
TEST_F(CentroidalTest, PointFrameJacobianMatchesStationVelocity) {
  ModelData d(*model);
  CentroidalData c(*model);
  Eigen::VectorXd q, u, a;
  randomState(41, q, u, a);
  setCoordinatesAndSpeeds(*model, d, q, u);
  computeCentroidal(*model, d, c);
  const int calcn = model->bodyIndex("calcn_l");
  const Eigen::Vector3d p(0.18, -0.01, -0.001);
  Eigen::MatrixXd Jf(6, q.size());
  Eigen::Matrix<double, 6, 1> bias;
  pointFrameJacobian(*model, d, c, calcn, p, Jf, bias);
  const SimTK::MobilizedBody& mb = model->matter().getMobilizedBody(model->bodies()[calcn].mobod);
  const SimTK::Vec3 v = mb.findStationVelocityInGround(d.state, SimTK::Vec3(p.x(), p.y(), p.z()));
  const SimTK::Vec3& w = mb.getBodyAngularVelocity(d.state);
  const Eigen::Matrix<double, 6, 1> Ju = Jf * u;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(Ju[i], w[i], 1e-12);
    EXPECT_NEAR(Ju[3 + i], v[i], 1e-12);
  }
}

}  // namespace
}  // namespace gaitapp
