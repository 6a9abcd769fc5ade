#pragma once
// The data that flows out of one evaluation of the gait pipeline (plan -> whole-body motion
// -> ground-force split -> inverse dynamics -> static optimization) to the objectives, the
// summary, the output files and the report. Time series are sampled at the study's rate
// over one gait cycle; every matrix has one row per frame.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/dynamics/motion.h"

namespace gaitapp {

/// A ground wrench on one body over the frames, as OpenSim's ExternalForce states it.
struct BodyWrenches {
  Eigen::MatrixXd force;   // nframe x 3, N, ground frame
  Eigen::MatrixXd point;   // nframe x 3, application point on the ground (its COP), m
  Eigen::MatrixXd torque;  // nframe x 3, about the point, N m, ground frame
};

/// The ground reaction on one foot: force, centre of pressure and free vertical moment.
struct FootLoads {
  Eigen::MatrixXd force;      // nframe x 3, N, ground frame (on the body)
  Eigen::MatrixXd cop;        // nframe x 3, centre of pressure on the ground, m (0 in swing)
  Eigen::VectorXd freeMoment; // nframe, free moment about the vertical through the COP, N m
  std::array<BodyWrenches, 2> bodies;  // the same by body: calcn, toes (FootLoad::bodies)
};

struct GaitResult {
  // The parameters that produced it.
  std::vector<std::string> parameterNames;  // np
  Eigen::VectorXd p;                        // np

  // Planned gait.
  double cycleTime = 0;      // s
  double speed = 0;          // m/s
  double stepLength = 0;     // m
  double stepWidth = 0;      // m
  double stanceFraction = 0; // -

  // Kinematics (coordinate order) and the centroidal quantities, planned and achieved.
  Motion motion;                              // q, u, udot: nframe x ncoord
  std::vector<std::array<bool, 2>> stance;    // nframe: right, left foot on the ground
  Eigen::MatrixXd cogPlan, cog;               // nframe x 3, m
  Eigen::MatrixXd zmpPlan;                    // nframe x 3, m
  Eigen::MatrixXd angMomPlan, angMom;         // nframe x 3, about the COG, kg m^2/s
  double kneeFlexionSign = -1;                // knee flexion = sign x knee_angle_* (gait2392 -1,
                                              // Rajagopal +1; kneeFlexionSignOf)
  Eigen::VectorXd thoraxTilt;                 // nframe, lateral tilt of the torso from
                                              // vertical in the frontal plane, rad, positive
                                              // toward the right (ground +z)

  // Dynamics.
  std::array<FootLoads, 2> feet;              // right, left
  Eigen::MatrixXd tau;                        // nframe x ncoord, N m or N
  std::vector<std::string> muscleNames;       // nmuscle
  Eigen::VectorXd maxIsometricForce;          // nmuscle, N (after any weakening)
  Eigen::MatrixXd muscleForce;                // nframe x nmuscle, N
  Eigen::MatrixXd activation;                 // nframe x nmuscle, -
  std::vector<std::string> drivenCoordinates; // nrow: the coordinates the muscles drive
  Eigen::MatrixXd reserve;                    // nframe x nrow, reserve torque the muscles
                                              // could not supply, N m

  // Quality.
  double comMaxError = 0;              // max |COG - planned|, m
  double angMomMaxRelError = 0;        // max |L - planned - (0, 0, offset)| / max |planned|, -
  double sagittalMomentumOffset = 0;   // mean of L_z - planned L_z over the cycle (the free constant), kg m^2/s
  double stanceFootMaxSlip = 0;        // m
  double maxPelvisResidualForce = 0;   // N
  double maxPelvisResidualMoment = 0;  // N m
  std::vector<std::string> warnings;   // infeasible frames etc., one line each
  double wallSeconds = 0;              // time of this evaluation, s

  int nframe() const { return motion.nframe(); }
  double dt() const { return nframe() > 1 ? motion.time[1] - motion.time[0] : 0.0; }
};

}  // namespace gaitapp
