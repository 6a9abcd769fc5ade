// CustomJoint mobilizer without per-call heap allocation (see custom_joint_mobilizer.h).
//
// H (the 2 x nu matrix of spatial columns mapping u to V_FM, expressed in F) and HDot are
// kept in a State cache entry keyed by the q (and u) they were computed for, so Simbody's
// nu calls per realization (one per unit vector) compute them once and any change of q or
// u recomputes them whatever the realization order.
#include "core/model/custom_joint_mobilizer.h"

#include "core/common/error.h"

namespace gaitapp {
namespace {

using SimTK::Real;
using SimTK::SpatialVec;
using SimTK::Vec3;

// Per-state cache: function values and derivatives at qKey, and H, HDot.
struct JointCache {
  bool positionValid = false, velocityValid = false;
  int firstQ = -1, firstU = -1;           // the joint's first q and u index in the state (-1: not looked up)
  Real qKey[6] = {}, uKey[6] = {};        // q, u the entries below were computed for
  Real value[6] = {}, d1[6] = {}, d2[6] = {};  // per axis f, df/dq, d2f/dq2 (rad or m per q^k)
  Vec3 w[3];                              // rotation axes in F: a1, R1 a2, R1 R2 a3
  SimTK::Rotation R12;                    // R1 R2: rotation of the first two axes
  SpatialVec H[6], HDot[6];               // columns of H_FM and HDot_FM, in F
};

class CustomJointMobilizer : public SimTK::MobilizedBody::Custom::Implementation {
 public:
  CustomJointMobilizer(SimTK::SimbodyMatterSubsystem& matter, int nu, const std::array<CustomJointAxis, 6>& axes,
                       bool exactHDot)
      : Implementation(matter, nu, nu, 0),
        nu_(nu),
        exactHDot_(exactHDot),
        subsystem_(matter.getMySubsystemIndex()),
        axes_(axes) {
    GAITAPP_DEMAND(nu >= 1 && nu <= 6, "a CustomJoint has 1 to 6 coordinates");
    for (int i = 0; i < 6; ++i) {
      GAITAPP_DEMAND(axes_[i].mobility < nu, "TransformAxis coordinate out of range");
      GAITAPP_DEMAND(axes_[i].mobility < 0 || axes_[i].function, "a TransformAxis with a coordinate needs a function");
      unit_[i] = SimTK::UnitVec3(axes_[i].direction);
    }
    // The rotation about a constant axis is constant.
    for (int i = 0; i < 3; ++i)
      if (axes_[i].mobility < 0) fixedRotation_[i] = SimTK::Rotation(axes_[i].constant, unit_[i]);
  }

  // Set once the body is in the tree: the implementation reads its own q and u through the
  // matter subsystem (Model owns the system and never copies it, so the pointer stays valid).
  void attach(const SimTK::SimbodyMatterSubsystem& matter, SimTK::MobilizedBodyIndex mbx) {
    matter_ = &matter;
    mbx_ = mbx;
  }

  Implementation* clone() const override { return new CustomJointMobilizer(*this); }

  SimTK::Transform calcMobilizerTransformFromQ(const SimTK::State& s, int nq, const Real* q) const override {
    GAITAPP_DEMAND(nq == nu_, "CustomJoint mobilizer: wrong nq");
    // At the state's own q (as in realizePosition) the values come from (and fill) the cache
    // that H needs next; at any other q they are computed here.
    // Rotation first: body-fixed sequence about the three rotation axes.
    const JointCache* c = sameValues(stateQ(s), q) ? &positionCache(s) : nullptr;
    Real v[6];
    for (int i = 0; i < 6; ++i) v[i] = c ? c->value[i] : axisValue(i, q);
    const SimTK::Rotation R = c ? c->R12 * axisRotation(2, v[2])
                                : axisRotation(0, v[0]) * axisRotation(1, v[1]) * axisRotation(2, v[2]);
    const Vec3 p = v[3] * unit_[3] + v[4] * unit_[4] + v[5] * unit_[5];
    return SimTK::Transform(R, p);
  }

  SpatialVec multiplyByHMatrix(const SimTK::State& s, int nu, const Real* u) const override {
    const JointCache& c = positionCache(s);
    SpatialVec V(Vec3(0), Vec3(0));
    for (int j = 0; j < nu; ++j) V += c.H[j] * u[j];
    return V;
  }

  void multiplyByHTranspose(const SimTK::State& s, const SpatialVec& F, int nu, Real* f) const override {
    const JointCache& c = positionCache(s);
    for (int j = 0; j < nu; ++j) f[j] = SimTK::dot(c.H[j][0], F[0]) + SimTK::dot(c.H[j][1], F[1]);
  }

  SpatialVec multiplyByHDotMatrix(const SimTK::State& s, int nu, const Real* u) const override {
    const JointCache& c = velocityCache(s);
    SpatialVec A(Vec3(0), Vec3(0));
    for (int j = 0; j < nu; ++j) A += c.HDot[j] * u[j];
    return A;
  }

  void multiplyByHDotTranspose(const SimTK::State& s, const SpatialVec& F, int nu, Real* f) const override {
    const JointCache& c = velocityCache(s);
    for (int j = 0; j < nu; ++j) f[j] = SimTK::dot(c.HDot[j][0], F[0]) + SimTK::dot(c.HDot[j][1], F[1]);
  }

  // qdot = u: N and its inverse are the identity, NDot is zero.
  void multiplyByN(const SimTK::State&, bool, int nIn, const Real* in, int nOut, Real* out) const override {
    GAITAPP_DEMAND(nIn == nu_ && nOut == nu_, "CustomJoint mobilizer: wrong N size");
    for (int i = 0; i < nOut; ++i) out[i] = in[i];
  }
  void multiplyByNInv(const SimTK::State&, bool, int nIn, const Real* in, int nOut, Real* out) const override {
    GAITAPP_DEMAND(nIn == nu_ && nOut == nu_, "CustomJoint mobilizer: wrong NInv size");
    for (int i = 0; i < nOut; ++i) out[i] = in[i];
  }
  void multiplyByNDot(const SimTK::State&, bool, int, const Real*, int nOut, Real* out) const override {
    for (int i = 0; i < nOut; ++i) out[i] = 0;
  }

  // Like FunctionBased, fitting q or u to a transform or velocity is not provided (a no-op,
  // rather than Simbody's default optimizer).
  void setQToFitTransform(const SimTK::State&, const SimTK::Transform&, int, Real*) const override {}
  void setUToFitVelocity(const SimTK::State&, const SpatialVec&, int, Real*) const override {}

  void realizeTopology(SimTK::State& s) const override {
    cacheIndex_ = s.allocateCacheEntry(subsystem_, SimTK::Stage::Topology, new SimTK::Value<JointCache>());
  }

  // The q and u indices are Model-stage quantities: looked up again after each realizeModel.
  void realizeModel(SimTK::State& s) const override {
    JointCache& c = cache(s);
    c.firstQ = c.firstU = -1;
    c.positionValid = c.velocityValid = false;
  }

 private:
  // f_i(q) of axis i at the joint's coordinates q.
  Real axisValue(int i, const Real* q) const {
    const CustomJointAxis& a = axes_[i];
    return a.mobility < 0 ? a.constant : a.function->value(q[a.mobility]);
  }

  // Rotation about rotation axis i (0..2) by v, rad.
  SimTK::Rotation axisRotation(int i, Real v) const {
    return axes_[i].mobility < 0 ? fixedRotation_[i] : SimTK::Rotation(v, unit_[i]);
  }

  JointCache& cache(const SimTK::State& s) const {
    GAITAPP_DEMAND(matter_ != nullptr, "CustomJoint mobilizer used before attach()");
    // The entry is the Value<JointCache> allocated in realizeTopology (no dynamic_cast needed).
    return static_cast<SimTK::Value<JointCache>&>(s.updCacheEntry(subsystem_, cacheIndex_)).upd();
  }

  // This joint's q (u) in the state; the indices are looked up once per Model realization.
  const Real* stateQ(const SimTK::State& s) const {
    JointCache& c = cache(s);
    if (c.firstQ < 0) {
      const SimTK::MobilizedBody& mb = matter_->getMobilizedBody(mbx_);
      c.firstQ = mb.getFirstQIndex(s);
      c.firstU = mb.getFirstUIndex(s);
    }
    return &s.getQ()[c.firstQ];
  }
  const Real* stateU(const SimTK::State& s) const {
    stateQ(s);
    return &s.getU()[cache(s).firstU];
  }

  // Function values and slopes and H at the state's q (recomputed when q changed).
  const JointCache& positionCache(const SimTK::State& s) const {
    JointCache& c = cache(s);
    const Real* q = stateQ(s);
    if (c.positionValid && sameValues(c.qKey, q)) return c;
    for (int j = 0; j < nu_; ++j) c.qKey[j] = q[j];
    // Values and slopes of every axis.
    for (int i = 0; i < 6; ++i) {
      const CustomJointAxis& a = axes_[i];
      c.value[i] = axisValue(i, q);
      c.d1[i] = a.mobility < 0 ? 0 : a.function->deriv1(q[a.mobility]);
    }
    // Rotation axes in F: each is turned by the rotations that precede it (computed as
    // FunctionBased does, so that the results agree to the last bit).
    const SimTK::Rotation R1 = axisRotation(0, c.value[0]);
    c.R12 = R1 * axisRotation(1, c.value[1]);
    c.w[0] = Vec3(unit_[0]);
    c.w[1] = Vec3(R1 * unit_[1]);
    c.w[2] = Vec3(c.R12 * unit_[2]);
    // Column j of H: sum over the axes driven by coordinate j of axis * slope.
    for (int j = 0; j < nu_; ++j) c.H[j] = SpatialVec(Vec3(0), Vec3(0));
    for (int i = 0; i < 3; ++i)
      if (axes_[i].mobility >= 0) c.H[axes_[i].mobility][0] += c.w[i] * c.d1[i];
    for (int i = 3; i < 6; ++i)
      if (axes_[i].mobility >= 0) c.H[axes_[i].mobility][1] += Vec3(unit_[i]) * c.d1[i];
    c.positionValid = true;
    c.velocityValid = false;
    return c;
  }

  // HDot at the state's q and u (recomputed when either changed).
  const JointCache& velocityCache(const SimTK::State& s) const {
    JointCache& c = const_cast<JointCache&>(positionCache(s));
    const Real* u = stateU(s);
    if (c.velocityValid && sameValues(c.uKey, u)) return c;
    for (int j = 0; j < nu_; ++j) c.uKey[j] = u[j];
    // Curvatures of every axis; angular velocity of each rotation, (axis * slope) * speed.
    Vec3 spin[3];
    for (int i = 0; i < 6; ++i) {
      const CustomJointAxis& a = axes_[i];
      c.d2[i] = a.mobility < 0 ? 0 : a.function->deriv2(c.qKey[a.mobility]);
      if (i < 3) spin[i] = a.mobility < 0 ? Vec3(0) : (c.w[i] * c.d1[i]) * u[a.mobility];
    }
    // d/dt of the rotation axes in F: axis k turns with the angular velocity w of the frame
    // it is fixed in. Exact: the rotations before it, w_F1 = spin1 and w_F2 = spin1 + spin2.
    // OpenSim's (Simbody's MobilizedBody::FunctionBased): w_F1 = mobility 0's column of H
    // times u_0, w_F2 = every column but mobility 2's; the same when rotation k is driven by
    // mobility k alone (docs/model_representation.md, "CustomJoint mobilizer").
    Vec3 w1 = spin[0], w2 = spin[0] + spin[1];
    if (!exactHDot_) {
      w1 = c.H[0][0] * u[0];
      w2 = Vec3(0);
      for (int j = 0; j < nu_; ++j)
        if (j != 2) w2 += c.H[j][0] * u[j];
    }
    const Vec3 wDot[3] = {Vec3(0), SimTK::cross(w1, c.w[1]), SimTK::cross(w2, c.w[2])};
    // Column j of HDot: d/dt (axis * slope) over the axes driven by coordinate j.
    for (int j = 0; j < nu_; ++j) c.HDot[j] = SpatialVec(Vec3(0), Vec3(0));
    for (int i = 0; i < 3; ++i) {
      const int j = axes_[i].mobility;
      if (j >= 0) c.HDot[j][0] += wDot[i] * c.d1[i] + c.w[i] * (c.d2[i] * u[j]);
    }
    for (int i = 3; i < 6; ++i) {
      const int j = axes_[i].mobility;
      if (j >= 0) c.HDot[j][1] += Vec3(unit_[i]) * (c.d2[i] * u[j]);
    }
    c.velocityValid = true;
    return c;
  }

  bool sameValues(const Real* key, const Real* x) const {
    for (int j = 0; j < nu_; ++j)
      if (!(key[j] == x[j])) return false;
    return true;
  }

  int nu_;
  bool exactHDot_;  // exact HDot, or FunctionBased's (see velocityCache)
  SimTK::SubsystemIndex subsystem_;
  std::array<CustomJointAxis, 6> axes_;
  SimTK::UnitVec3 unit_[6];                                   // normalized axes
  SimTK::Rotation fixedRotation_[3];                          // rotation about each constant rotation axis
  const SimTK::SimbodyMatterSubsystem* matter_ = nullptr;     // owner of this mobilizer
  SimTK::MobilizedBodyIndex mbx_;                             // this body
  mutable SimTK::CacheEntryIndex cacheIndex_;                 // the JointCache entry
};

}  // namespace

SimTK::MobilizedBodyIndex addCustomJointMobilizer(SimTK::MobilizedBody& parent, const SimTK::Transform& X_PF,
                                                  const SimTK::Body& body, const SimTK::Transform& X_BM, int nu,
                                                  const std::array<CustomJointAxis, 6>& axes, bool exactHDot) {
  auto* impl = new CustomJointMobilizer(parent.updMatterSubsystem(), nu, axes, exactHDot);
  SimTK::MobilizedBody::Custom mb(parent, impl, X_PF, body, X_BM);  // takes ownership of impl
  impl->attach(mb.getMatterSubsystem(), mb.getMobilizedBodyIndex());
  return mb.getMobilizedBodyIndex();
}

}  // namespace gaitapp
