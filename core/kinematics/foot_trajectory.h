#pragma once
// Foot trajectories from footstep data (Komura et al. A3, Fig. 9). Each foot alternates
// stance phases and swings. A stance phase has four keyframes: initial contact (IC: heel on
// the ground, foot pitched up by pitch_ic), foot flat (FF), heel rise (HR) and toe off (TO).
// IC->FF rotates the foot about the heel point, FF->HR keeps it flat and still. From HR the
// calcaneus rotates about the mtp joint axis while the toes stay flat and still on the ground
// (mtp dorsiflexion phi); in the last part of HR->TO (tip_roll) the whole foot also pitches
// about the toe-tip line (psi, about ground z), with phi + psi = |pitch_to| at TO. The
// swing from TO to the next IC is a cubic spline (Hermite pieces) leaving with the forward
// lift-off speed v0 = l_s / T_swing (paper) and arriving at rest. Every acceleration jump of
// the cubic pieces (heel rise, tip-roll start, toe off, apex, mtp return, contact) is blended
// out over acceleration_blend (a quintic correction on the side that moves), so that the
// accelerations are continuous. Walking is straight along ground x. Derivation in
// docs/whole_body_ik.md section 2.
//
// Frames (OpenSim ground): x forward, y up, z to the right. The foot frame is the calcn body
// frame with its origin moved to the heel point (FootGeometry::heel); the toes frame is the
// toes body frame with its origin moved to the toe tip (FootGeometry::tip).
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/model/model.h"

namespace gaitapp {

/// Where the foot touches the ground, the mtp joint, and the flat orientations.
struct FootGeometry {
  int body = -1;                                     // index of calcn_* in Model::bodies()
  int toes = -1;                                     // index of toes_* in Model::bodies()
  int mtp = -1;                                      // coordinate index of the mtp joint
  Eigen::Vector3d heel = Eigen::Vector3d::Zero();    // heel point (foot frame origin), calcn frame, m
  Eigen::Vector3d ball = Eigen::Vector3d::Zero();    // ground point under the mtp joint centre, calcn frame, m
  Eigen::Vector3d mtpCentre = Eigen::Vector3d::Zero();  // mtp joint centre (on its axis), calcn frame, m
  Eigen::Vector3d tip = Eigen::Vector3d::Zero();     // toe tip on the ground (toes frame origin), toes frame, m
  Eigen::Vector3d tipInCalcn = Eigen::Vector3d::Zero();  // the same point in the calcn frame at mtp = 0, m
  Eigen::Vector3d ballInToes = Eigen::Vector3d::Zero();  // ball point in the toes frame, m
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   // n: mtp axis in ground when flat, unit, signed so that
                                                     // a positive rotation about n raises the heel (n.z < 0)
  double mtpSign = 1;                                // mtp coordinate = mtpSign * dorsiflexion phi
  double mtpMin = -M_PI, mtpMax = M_PI;              // mtp coordinate range, rad
  Eigen::Matrix3d R_flat = Eigen::Matrix3d::Identity();       // calcn orientation in ground when flat
  Eigen::Matrix3d R_toes_flat = Eigen::Matrix3d::Identity();  // toes orientation in ground when flat
};

/// Heel point, ball, toe tip and mtp axis of the bundled model's foot: the heel point and the
/// ball are the points of calcn_<side> on the ground (y = 0) under the calcn origin and under
/// the mtp joint centre at the default pose (foot flat, mtp = 0); the toe tip is the ground
/// point toeLength ahead of the ball (ground x). side is "r" or "l". Throws InputError if the
/// bodies or the mtp coordinate are missing or the mtp joint is not a pin.
FootGeometry footGeometryFromModel(const Model& model, const std::string& side, double toeLength = 0.06);

/// One stance phase of one foot: keyframe times and where the heel lands.
struct StancePhase {
  double tIc = 0, tFf = 0, tHr = 0, tTo = 0;  // initial contact, foot flat, heel rise, toe off, s
  double x = 0, z = 0;                        // heel position on the ground when flat, m
};

/// Shape parameters of the foot motion.
struct FootMotionParams {
  double ground = 0.0;      // ground height (ground y), m
  double pitchIc = 0.25;    // foot pitched up (toes up) at initial contact, rad (> 0)
  double pitchTo = -0.6;    // -(mtp dorsiflexion + toe-tip pitch) at toe off (heel up), rad (< 0)
  double mtpTo = 0.1;       // mtp dorsiflexion at toe off, rad, 0..|pitch_to|; the rest is pitched about the toe tip
  double tipRoll = 0.5;     // fraction of HR->TO at its end in which the foot rolls about the toe tip, (0, 1)
  double mtpReturn = 0.5;   // fraction of the swing in which the mtp returns to 0, (0, 1]
  double clearance = 0.06;  // minimum foot clearance: the lowest of heel point, ball and toe tip
                            // above the ground at the heel's apex (and nothing below the ground
                            // in the swing), m (toe_clearance = false: the heel above the higher
                            // end point, the session-2 rule)
  bool toeClearance = true;
  double apexTime = 0.2;    // when the heel passes its apex, fraction of the swing, (0, 1)
  double lS = 0.20;         // lift-off length: forward heel speed at TO = l_s / T_swing, m
  double accelerationBlend = 0;  // > 0: continuous accelerations (C2): the push-off angles are quintics
                                 // from rest and each other acceleration jump of the cubic pieces is
                                 // blended out over this window, s; 0: the cubics (C1), the default
};

/// The kinematic state of one foot at one time (ground frame): the calcn frame, the mtp
/// coordinate, and in push-off (HR..TO) the toes frame, which is then the contact body.
struct FootState {
  Eigen::Vector3d p, v, a;       // heel point position m, velocity m/s, acceleration m/s^2
  Eigen::Matrix3d R;             // orientation of the calcn frame (R_G_calcn)
  Eigen::Vector3d w, alpha;      // angular velocity rad/s, angular acceleration rad/s^2
  double mtp = 0, mtpV = 0, mtpA = 0;  // mtp coordinate, rad, rad/s, rad/s^2
  bool stance = false;           // true between IC and TO
  bool toes = false;             // true in push-off (HR..TO): the toes carry the contact
  Eigen::Vector3d tp, tv, ta;    // toe tip position m, velocity m/s, acceleration m/s^2 (push-off)
  Eigen::Matrix3d tR;            // orientation of the toes frame (push-off)
  Eigen::Vector3d tw, talpha;    // toes angular velocity rad/s, acceleration rad/s^2 (push-off)
};

/// Throws InputError (element "foot.<setting>") for a setting out of its range (pitch signs,
/// mtp_to, tip_roll, apex_time, mtp_return, l_s > 0).
void checkFootMotionParams(const FootMotionParams& params);

/// A foot's trajectory over a sequence of stance phases (time order, alternating with swings).
class FootTrajectory {
 public:
  /// Checks the keyframes (increasing times, pitch signs, a monotone toe-off rotation) and
  /// throws InputError naming the phase and the value otherwise.
  FootTrajectory(FootGeometry geometry, FootMotionParams params, std::vector<StancePhase> phases);

  /// Foot state at t in [first t_ic, last t_to]; outside, throws InputError. No allocation.
  void eval(double t, FootState& out) const;

  const FootGeometry& geometry() const { return geom_; }
  const std::vector<StancePhase>& phases() const { return phases_; }
  const FootMotionParams& params() const { return par_; }
  /// Rate of the rotation that ends the push-off at TO of a phase (the toe-tip pitch, or the mtp
  /// without one), rad/s (> 0 heel up).
  double pitchRateAtToeOff(int phase) const { return rate_to_[phase]; }
  /// Time of the heel's apex in the swing after phase k (t_to + apex_time (next t_ic - t_to)), s.
  double swingApexTime(int k) const {
    return phases_[k].tTo + par_.apexTime * (phases_[k + 1].tIc - phases_[k].tTo);
  }
  /// Time at which the mtp is back at 0 in the swing after phase k, s.
  double swingMtpReturnTime(int k) const {
    return phases_[k].tTo + par_.mtpReturn * (phases_[k + 1].tIc - phases_[k].tTo);
  }
  /// Start of the toe-tip roll of a phase (t_to - tip_roll (t_to - t_hr)), s.
  double tipRollStart(const StancePhase& ph) const { return ph.tTo - par_.tipRoll * (ph.tTo - ph.tHr); }

 private:
  void evalStance(const StancePhase& ph, int k, double t, FootState& out) const;
  void evalSwing(int k, double t, FootState& out) const;
  // Pose and rate of a rigid pitch theta about a ground z-axis through pivot.
  void pitchAbout(const Eigen::Vector3d& pivot, const Eigen::Vector3d& heelFlat, double th, double thd,
                  double thdd, FootState& out) const;
  // Push-off: calcn rotated by phi about the mtp axis, the whole foot by psi about the toe-tip line (-z).
  void pushOff(const Eigen::Vector3d& heelFlat, double phi, double phid, double phidd, double psi, double psid,
               double psidd, FootState& out) const;
  // Lowest of heel point, ball and toe tip minus the heel point's height, swing k at t, m.
  double lowestPointAbove(int k, double t) const;
  // Heel height at mid swing k (the minimum-foot-clearance rule, or the session-2 one), m.
  double swingApex(int k) const;
  // Heel height, rate and acceleration in swing k at t for the apex height `apex` (affine in it).
  void swingHeight(int k, double t, double apex, double& y, double& v, double& a) const;
  // mtp dorsiflexion phi and toe-tip roll psi of phase k at t in [t_hr, t_to].
  void pushOffAngles(const StancePhase& ph, int k, double t, double* phi, double* psi) const;

  FootGeometry geom_;
  FootMotionParams par_;
  std::vector<StancePhase> phases_;
  std::vector<double> rate_to_;      // calcn rotation rate at each TO, rad/s
  std::vector<double> phid_to_, psid_to_;  // mtp and tip-roll rates at each TO, rad/s
  std::vector<double> phidd_to_, psidd_to_;  // their accelerations at each TO, rad/s^2
  double psi_to_ = 0;                // toe-tip pitch at TO, |pitch_to| - mtp_to, rad
  std::vector<double> apex_;         // heel height at the swing apex after phase k, m
  std::vector<FootState> toeOff_;    // foot state at each TO (start of the following swing)
  Eigen::Vector3d heelToBall_;       // ball - heel in ground when flat, m
  Eigen::Vector3d heelToMtp_;        // mtp joint centre - heel in ground when flat, m
  Eigen::Vector3d heelToTip_;        // toe tip - heel in ground when flat, m
};

}  // namespace gaitapp
