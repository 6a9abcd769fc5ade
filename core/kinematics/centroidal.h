#pragma once
// Centroidal kinematics of the whole body (Komura et al. A3, eq. 17-18): the COG Jacobian
// J_cog and the angular part of the centroidal momentum matrix A (about the COG), with their
// bias terms Jdot*u, assembled from Simbody's system Jacobian (body-origin spatial Jacobian
// in ground) and its bias. Also the spatial Jacobian of a point frame fixed on a body (the
// foot tasks, eq. 19). All matrices have columns in COORDINATE order (Model::coordinates()),
// not Simbody's mobility order; the bundled model has qdot = u for every coordinate.
#include <vector>

#include <Eigen/Core>
#include <Simbody.h>

#include "core/model/model.h"
#include "core/model/model_data.h"

namespace gaitapp {

/// Per-evaluation buffers and results of the centroidal computation. Sized once from a Model.
struct CentroidalData {
  explicit CentroidalData(const Model& model);

  // Simbody buffers (mobility order).
  SimTK::Matrix_<SimTK::SpatialVec> J;        // nbody x nu: body-origin spatial Jacobian, ground
  SimTK::Vector_<SimTK::SpatialVec> bias;     // nbody: Jdot*u of body origins, rad/s^2 | m/s^2
  std::vector<SimTK::Inertia> centralInertia; // nbody: inertia about the body COM, body frame, kg m^2
  std::vector<int> mobilityToCoord;           // nu: coordinate index of each mobility
  std::vector<std::vector<int>> chain;        // nbody: mobilities that move the body (its path to ground)
  std::vector<const SimTK::MobilizedBody*> mobod;  // nbody: the body's mobilized body (null for ground)
  std::vector<SimTK::Transform> X;            // nbody: body frame in ground X_GB (last computeCentroidal), m
  std::vector<SimTK::Vec3> com;               // nbody: body COM in ground (last computeCentroidal), m
  std::vector<int> bodyOfMobod;               // nbody: Model body index of each MobilizedBodyIndex

  // Results (coordinate order columns).
  Eigen::Vector3d cog;       // COG position in ground, m
  Eigen::Vector3d cogVel;    // COG velocity, m/s
  Eigen::Vector3d angMom;    // angular momentum about the COG, ground axes, kg m^2/s
  Eigen::MatrixXd Jcog;      // 3 x ncoord: d(cog velocity)/du, m per (rad or m)
  Eigen::Vector3d cogBias;   // Jcog_dot * u, m/s^2
  Eigen::MatrixXd A;         // 3 x ncoord: angular centroidal momentum matrix, kg m^2/s per u
  Eigen::Vector3d angBias;   // A_dot * u, N m
};

/// Computes J (system Jacobian; only the entries on each body's chain are written, the others
/// stay zero), bias, COG, J_cog, A and their biases. data.state must be realized to Velocity
/// (setCoordinatesAndSpeeds). No allocation.
void computeCentroidal(const Model& model, const ModelData& data, CentroidalData& c);

/// Spatial Jacobian of a point P fixed on body `body` (index into Model::bodies()), from the
/// system Jacobian already in c.J / c.bias (computeCentroidal first). Writes the 6 x ncoord
/// Jacobian (rows 0-2 angular velocity, rows 3-5 velocity of P, ground) and its bias
/// Jdot*u (6). No allocation when Jp is already 6 x ncoord.
void pointFrameJacobian(const Model& model, const ModelData& data, const CentroidalData& c,
                        int body, const Eigen::Vector3d& pointInBody, Eigen::MatrixXd& Jp,
                        Eigen::Matrix<double, 6, 1>& biasp);

/// Position of P in ground and orientation of the body (R_GB), from data.state (Position).
void pointFramePose(const Model& model, const ModelData& data, int body,
                    const Eigen::Vector3d& pointInBody, Eigen::Vector3d& p, Eigen::Matrix3d& R);

}  // namespace gaitapp
