#pragma once
// Splitting the ground reaction between the feet (paper section 4, ref. [17]): at each frame
// of a planned motion, find contact forces on the stance feet and the joint torques tau that
// together produce the motion, minimizing sum_j w_j tau_j^2 — small joint torques, and
// (heavily weighted) pelvis residuals near zero — with each foot's vertical force >= 0 and its
// centre of pressure inside the foot. Derivation in docs/gait_pipeline.md.
//
// Each stance foot carries a vertical force >= 0 at each of eight corners on the ground (heel,
// ball, toe tip and forefoot pad, medial and lateral; the heel corners on calcn, the ball and tip corners on
// the toes, so the centre of pressure is inside the convex hull of the corners touching the
// ground -- in push-off, with the heel up, the toes' footprint from the mtp line to the tip),
// two horizontal forces and a vertical free moment at the centre of the loaded part (calcn,
// or the toes when the heel is up). With tau0 the inverse dynamics without ground loads and B
// the generalized forces of unit contact forces, tau = tau0 - B f, and
//     minimize 1/2 (tau0 - B f)' W (tau0 - B f) + 1/2 eps |f|^2   subject to bounds on f,
// an 18-unknown bound-constrained least-squares problem solved exactly by a primal
// active-set method (the unknowns are scaled to body weights).
#include <array>

#include <Eigen/Core>
#include <Simbody.h>

#include "core/dynamics/inverse_dynamics.h"

namespace gaitapp {

/// A point fixed on a body.
struct BodyPoint {
  int body = -1;                                    // index into Model::bodies()
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // in the body frame, m
};

/// Where a foot touches the ground.
struct FootContact {
  static constexpr int kCorners = 8;
  // Heel medial/lateral (calcn), ball medial/lateral, toe tip medial/lateral (toes), forefoot
  // pad medial/lateral (calcn: behind the ball line, under the metatarsal heads).
  static constexpr int kHeelCorners = 2;  // the first two: the heel is down when one touches
  static constexpr int kPadCorner = 6;    // the last two: the forefoot pad (used with the heel up)
  std::array<BodyPoint, kCorners> corners;
  BodyPoint center;      // horizontal forces act under it when the heel corners touch (calcn)
  BodyPoint toesCenter;  // ... and under this one when only the toes touch (toes)
};

struct ContactSplitSettings {
  double pelvisWeight = 1e4;        // w for the 6 pelvis coordinates (residuals), others 1
  double forceRegularization = 1e-3;// eps on contact forces in body weights (f / m g)^2
  double contactHeight = 0.01;      // a corner this close to the ground can push, m
  // A corner's force bound falls smoothly from cornerCapacity (on the ground) to 0 at
  // contactHeight above the foot's lowest corner, so that a corner entering or leaving the
  // contact band takes or sheds its load gradually (docs/gait_pipeline.md, "Continuous split").
  double cornerCapacity = 3.0;      // body weights
  double shareWeight = 3e5;         // weight of the double-support share rows, 1/(body weight)^2
};

/// The double support at one frame: the leading foot (the one that touched down last) carries
/// `share` of the feet's total force (vertical and horizontal), the trailing one 1 - share.
/// lead < 0: no prescribed share (single support, or a free split).
struct DoubleSupportShare {
  int lead = -1;       // 0 right, 1 left
  double share = 0;    // 0 at the leading foot's contact .. 1 at the trailing foot's toe off
};

/// Length of the forefoot pad behind the ball line (defaultFootContacts), m.
inline constexpr double kForefootPadLength = 0.01;

/// A ground wrench on one body as OpenSim's ExternalForce states it (ground frame): a force
/// at a point on the ground plus a torque. The point is the centre of pressure of that wrench
/// (where the torque has no horizontal component: a free moment about the vertical) when the
/// vertical force is large enough, otherwise a given fallback point (the torque is then the
/// whole moment about it).
struct GroundWrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // N
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   // on the ground (y = 0), m
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // about point, N m
};

/// The wrench (force F, moment M about the ground origin) stated at its centre of pressure on
/// the ground y = 0 (docs/gait_pipeline.md): p = (M_z / F_y, 0, -M_x / F_y), torque M - p x F,
/// whose x and z components vanish; at `fallback` when |F_y| <= minVertical.
GroundWrench wrenchAtCentreOfPressure(const Eigen::Vector3d& force, const Eigen::Vector3d& momentAboutOrigin,
                                      const Eigen::Vector3d& fallback, double minVertical);

/// One foot's load at a frame (ground frame).
struct FootLoad {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // on the foot, N
  Eigen::Vector3d cop = Eigen::Vector3d::Zero();    // centre of pressure on the ground, m
  double freeMoment = 0;                            // about the vertical through the COP, N m
  bool loaded = false;
  // The same load by the body that carries it: 0 = calcn, 1 = toes. Their sum is the foot's
  // (force, cop, freeMoment).
  std::array<GroundWrench, 2> bodies;
};

class ContactSplitter {
 public:
  ContactSplitter(const Model& model, std::array<FootContact, 2> feet, ContactSplitSettings settings = {});

  /// data.state realized to Velocity; udot coordinate order; stance: right, left.
  /// Writes tau (ncoord) and the foot loads; returns the QP status.
  /// Returns false if the active-set iteration hit its cap (the result is then the last
  /// feasible iterate).
  bool solve(ModelData& data, const Eigen::VectorXd& udot, const std::array<bool, 2>& stance,
             Eigen::VectorXd& tau, std::array<FootLoad, 2>& loads, const DoubleSupportShare& share = {});

  /// Forgets the previous solution (the next solve starts from zero contact forces).
  void resetWarmStart() { x_.setZero(); }

  /// Body loads equivalent to the last solution (for inverse dynamics or rendering).
  const std::vector<BodyLoad>& bodyLoads() const { return bodyLoads_; }

 private:
  static constexpr int kCorners = FootContact::kCorners;
  static constexpr int kPerFoot = kCorners + 3;  // vertical corners, 2 horizontal, 1 free moment
  const Model& model_;
  std::array<FootContact, 2> feet_;
  ContactSplitSettings settings_;
  std::vector<int> pelvis_;  // coordinates of the pelvis (root) joint
  bool solveBoxLeastSquares();
  IdData id_;
  Eigen::VectorXd tau0_, w_, lb_, ub_, x_;  // w_: ncoord weights; lb_, ub_, x_: 2*kPerFoot
  Eigen::MatrixXd B_;                        // ncoord x 2*kPerFoot
  Eigen::MatrixXd H_;                        // 2*kPerFoot square: B' W B + eps I
  Eigen::VectorXd g_;                        // -B' W tau0
  double forceScale_ = 1;  // contact unknowns are f / forceScale_ (body weight, N)
  SimTK::Vector_<SimTK::SpatialVec> bodyForces_;
  SimTK::Vector mobility_;
  std::array<std::array<Eigen::Vector3d, kCorners>, 2> cornersG_;  // corner positions in ground
  std::array<Eigen::Vector3d, 2> centerG_, toesCenterG_;            // where the horizontal forces act, ground
  std::array<double, 2> heelUp_ = {0, 0};  // 0 heel down .. 1 heel up: the part of the horizontal
                                           // forces and free moment on the toes (the rest on calcn)
  std::vector<BodyLoad> bodyLoads_;
};

/// The bundled-model (gait2392-style) feet from core/kinematics/foot_trajectory's FootGeometry:
/// heel corners at the heel point +-halfWidth laterally, ball corners on the mtp line (the
/// ground line under the oblique mtp axis) and tip corners on the parallel line through the toe
/// tip, both spanning +-halfWidth laterally, and the forefoot pad: the ball corners moved
/// kForefootPadLength back along the flat foot, on the calcn (the metatarsal heads' plantar
/// pad, which stays within the contact band while the heel rises about the mtp axis).
std::array<FootContact, 2> defaultFootContacts(const Model& model, double halfWidth = 0.04);

}  // namespace gaitapp
