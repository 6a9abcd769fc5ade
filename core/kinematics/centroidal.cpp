#include "core/kinematics/centroidal.h"

#include "core/common/simtk_eigen.h"

#include "core/common/error.h"

namespace gaitapp {

namespace {

// The system Jacobian on the bodies' chains (the tree recursion of core/model/system_jacobian.cpp
// restricted to the non-zero entries): a body is carried rigidly by its parent under the
// parent's chain and moves with its own mobilities (the first entries of its chain) by its
// mobilizer's H columns. Also stores the body frames. Bodies come parents first
// (Model::bodies() is breadth-first). J is column-major: entry (row, k) at J[k * nb + row].
void chainJacobian(const Model& model, const SimTK::State& s, CentroidalData& c) {
  SimTK::SpatialVec* J = &c.J(0, 0);
  const int nb = model.nbody();
  for (int b = 1; b < nb; ++b) {
    const BodyInfo& info = model.bodies()[b];
    const SimTK::MobilizedBody& mb = *c.mobod[b];
    c.X[b] = mb.getBodyTransform(s);
    const int row = info.mobod, parentRow = model.bodies()[info.parent].mobod;
    const SimTK::Vec3 d = c.X[b].p() - c.X[info.parent].p();
    // Rigidly carried by the parent: omega unchanged, v + omega x d.
    for (int k : c.chain[info.parent]) {
      const SimTK::SpatialVec& P = J[k * nb + parentRow];
      J[k * nb + row] = SimTK::SpatialVec(P[0], P[1] + P[0] % d);
    }
    // Its own mobilities.
    const int n = static_cast<int>(c.chain[b].size() - c.chain[info.parent].size());
    for (int i = 0; i < n; ++i) J[c.chain[b][i] * nb + row] = mb.getHCol(s, SimTK::MobilizerUIndex(i));
  }
}

}  // namespace

CentroidalData::CentroidalData(const Model& model)
    : J(model.nbody(), model.nu()), bias(model.nbody()), centralInertia(model.nbody()),
      mobilityToCoord(model.nu(), -1), mobod(model.nbody(), nullptr), X(model.nbody()), com(model.nbody(), SimTK::Vec3(0)),
      bodyOfMobod(model.nbody(), 0),
      Jcog(3, model.ncoord()), A(3, model.ncoord()) {
  // Body inertias about their own COM (constant, body frame).
  const SimTK::State& s = model.defaultState();
  for (int b = 1; b < model.nbody(); ++b) {
    const SimTK::MobilizedBody& mb = model.matter().getMobilizedBody(model.bodies()[b].mobod);
    centralInertia[b] = mb.getBodyMassProperties(s).calcCentralInertia();
  }
  for (int i = 0; i < model.ncoord(); ++i) mobilityToCoord[model.coordinates()[i].uIndex] = i;
  // The Jacobian row of a body is non-zero only for the mobilities on its path to ground.
  GAITAPP_DEMAND(model.matter().getNumBodies() == model.nbody(), "centroidal: one Model body per mobilized body");
  J.setTo(SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
  GAITAPP_DEMAND(model.nbody() < 2 || (&J(1, 0) - &J(0, 0) == 1 && (model.nu() < 2 || &J(0, 1) - &J(0, 0) == model.nbody())),
                 "centroidal: unexpected system Jacobian storage");
  for (int b = 1; b < model.nbody(); ++b) {
    mobod[b] = &model.matter().getMobilizedBody(model.bodies()[b].mobod);
    bodyOfMobod[model.bodies()[b].mobod] = b;
  }
  chain.resize(model.nbody());
  for (int b = 1; b < model.nbody(); ++b) {
    const SimTK::MobilizedBody* mb = &model.matter().getMobilizedBody(model.bodies()[b].mobod);
    while (!mb->isGround()) {
      const int u0 = mb->getFirstUIndex(s);
      for (int k = 0; k < mb->getNumU(s); ++k) chain[b].push_back(u0 + k);
      mb = &mb->getParentMobilizedBody();
    }
  }
  GAITAPP_DEMAND(model.nu() == model.ncoord(), "centroidal: expected one mobility per coordinate");
  cog.setZero(); cogVel.setZero(); angMom.setZero(); cogBias.setZero(); angBias.setZero();
}

void computeCentroidal(const Model& model, const ModelData& data, CentroidalData& c) {
  const SimTK::State& s = data.state;
  chainJacobian(model, s, c);
  model.matter().calcBiasForSystemJacobian(s, c.bias);
  const double M = model.totalMass();
  const SimTK::SpatialVec* J = &c.J(0, 0);
  const int nb = model.nbody();
  // System COG: the body COMs weighted by mass, summed in mobilized-body order as
  // SimbodyMatterSubsystem::calcSystemMassCenterLocationInGround does (same bits).
  double mass = 0;
  SimTK::Vec3 cog(0);
  for (int mi = 1; mi < nb; ++mi) {
    const int b = c.bodyOfMobod[mi];
    const BodyInfo& info = model.bodies()[b];
    c.com[b] = c.X[b] * SimTK::Vec3(info.massCenter.x(), info.massCenter.y(), info.massCenter.z());
    mass += info.mass;
    cog += info.mass * c.com[b];
  }
  if (mass != 0) cog /= mass;

  c.Jcog.setZero();
  c.A.setZero();
  SimTK::Vec3 cogVel(0), cogBias(0), angMom(0), angBias(0);
  // Sum over bodies: COM station Jacobians weighted by mass, and the momentum about the COG.
  for (int b = 1; b < nb; ++b) {
    const BodyInfo& info = model.bodies()[b];
    const SimTK::MobilizedBody& mb = *c.mobod[b];
    const SimTK::Rotation& R = c.X[b].R();
    const SimTK::Vec3 r = R * SimTK::Vec3(info.massCenter.x(), info.massCenter.y(), info.massCenter.z());
    const SimTK::Vec3 rc = c.com[b] - cog;  // COM relative to the COG
    const SimTK::SpatialVec& V = mb.getBodyVelocity(s);
    const SimTK::Vec3& w = V[0];
    const SimTK::Mat33 I = c.centralInertia[b].reexpress(~R).toMat33();  // ground axes
    const double m = info.mass;
    const SimTK::Vec3 Iw = I * w;
    const SimTK::Vec3 vc = V[1] + w % r;
    // Velocity-level quantities.
    cogVel += (m / M) * vc;
    angMom += Iw + m * (rc % vc);
    // Bias: COM acceleration bias and d/dt(I w) + r x m a at udot = 0.
    const SimTK::SpatialVec& bb = c.bias[info.mobod];
    const SimTK::Vec3 ac = bb[1] + bb[0] % r + w % (w % r);
    cogBias += (m / M) * ac;
    angBias += I * bb[0] + w % Iw + m * (rc % ac);
    // Jacobian columns (only the body's own chain is non-zero).
    for (int k : c.chain[b]) {
      const SimTK::SpatialVec& Jk = J[k * nb + info.mobod];
      const SimTK::Vec3 Jv = Jk[1] + Jk[0] % r;
      const SimTK::Vec3 Ja = I * Jk[0] + m * (rc % Jv);
      const int col = c.mobilityToCoord[k];
      for (int i = 0; i < 3; ++i) {
        c.Jcog(i, col) += (m / M) * Jv[i];
        c.A(i, col) += Ja[i];
      }
    }
  }
  c.cog = toEigen(cog);
  c.cogVel = toEigen(cogVel);
  c.cogBias = toEigen(cogBias);
  c.angMom = toEigen(angMom);
  c.angBias = toEigen(angBias);
}

void pointFrameJacobian(const Model& model, const ModelData& data, const CentroidalData& c,
                        int body, const Eigen::Vector3d& pointInBody, Eigen::MatrixXd& Jp,
                        Eigen::Matrix<double, 6, 1>& biasp) {
  GAITAPP_DEMAND(body > 0 && body < model.nbody(), "pointFrameJacobian: bad body index");
  const BodyInfo& info = model.bodies()[body];
  const SimTK::MobilizedBody& mb = *c.mobod[body];
  const SimTK::State& s = data.state;
  const SimTK::Vec3 r = c.X[body].R() * SimTK::Vec3(pointInBody.x(), pointInBody.y(), pointInBody.z());
  const SimTK::Vec3& w = mb.getBodyAngularVelocity(s);
  if (Jp.rows() != 6 || Jp.cols() != model.ncoord()) Jp.resize(6, model.ncoord());
  // Shift the body-origin Jacobian to P: v_P = v_O + w x r (zero off the body's chain).
  Jp.setZero();
  const SimTK::SpatialVec* J = &c.J(0, 0);
  for (int k : c.chain[body]) {
    const SimTK::SpatialVec& Jk = J[k * model.nbody() + info.mobod];
    const SimTK::Vec3 Jv = Jk[1] + Jk[0] % r;
    const int col = c.mobilityToCoord[k];
    for (int i = 0; i < 3; ++i) {
      Jp(i, col) = Jk[0][i];
      Jp(3 + i, col) = Jv[i];
    }
  }
  const SimTK::SpatialVec& bb = c.bias[info.mobod];
  const SimTK::Vec3 a = bb[1] + bb[0] % r + w % (w % r);
  for (int i = 0; i < 3; ++i) {
    biasp[i] = bb[0][i];
    biasp[3 + i] = a[i];
  }
}

void pointFramePose(const Model& model, const ModelData& data, int body,
                    const Eigen::Vector3d& pointInBody, Eigen::Vector3d& p, Eigen::Matrix3d& R) {
  const SimTK::MobilizedBody& mb = model.matter().getMobilizedBody(model.bodies()[body].mobod);
  const SimTK::Transform& X = mb.getBodyTransform(data.state);
  const SimTK::Vec3 pg = X * SimTK::Vec3(pointInBody.x(), pointInBody.y(), pointInBody.z());
  p = toEigen(pg);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = X.R()[i][j];
}

}  // namespace gaitapp
