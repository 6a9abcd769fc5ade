#pragma once
// Natural quintic smoothing splines in the sense of Woltring's GCVSPL (1986), as used by
// OpenSim's GCVSpline / GCVSplineSet with degree 5 (docs/io.md):
//   minimize  sum_i w_i (y_i - s(x_i))^2 + p * integral (s'''(x))^2 dx
// over natural splines of degree 5 (knots at every x_i; s''' = s'''' = 0 at both ends).
// p = 0 interpolates (OpenSim's default error variance 0). The smoothing parameter can be
// given, or chosen by generalized cross-validation (error variance unknown) or by the
// mean-squared-error criterion (error variance known), as GCVSPL does.
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/io/table.h"

namespace gaitapp {

/// One natural quintic spline. Stores value, slope and curvature at each knot.
class GcvSpline {
 public:
  GcvSpline() = default;

  /// Fit with a given smoothing parameter p >= 0 (0 = interpolation).
  /// x must be strictly increasing, n >= 6; weights (optional) positive.
  static GcvSpline fitWithSmoothing(const Eigen::VectorXd& x, const Eigen::VectorXd& y, double p,
                                    const Eigen::VectorXd& weights = Eigen::VectorXd());

  /// GCVSPL's rule for choosing p: errorVariance == 0 interpolates; > 0 minimizes the
  /// estimated true mean squared error for that variance; < 0 minimizes the generalized
  /// cross-validation function. OpenSim's GCVSplineSet default is errorVariance = 0.
  static GcvSpline fit(const Eigen::VectorXd& x, const Eigen::VectorXd& y, double errorVariance = 0.0);

  /// Derivative `order` (0..4) at x. Outside [x0, xn] the spline continues as the
  /// quadratic its natural end conditions imply.
  double eval(double x, int order = 0) const;

  double smoothing() const { return p_; }             // smoothing parameter p used
  double gcvValue() const { return gcv_; }            // GCV function at p (NaN if not computed)
  double traceInfluence() const { return traceA_; }   // trace of the influence matrix (NaN if not computed)
  const Eigen::VectorXd& knots() const { return x_; }  // n knots

 private:
  friend class GcvSplineSet;
  // The spline of knots x from the solution z (3n: s, d, e per knot) of its system.
  static GcvSpline fromSolution(const Eigen::VectorXd& x, const Eigen::VectorXd& z, double p);
  // Sizes, knot order and p >= 0 (internal invariants).
  static void checkFitInputs(const Eigen::VectorXd& x, const Eigen::VectorXd& y, double p);

  Eigen::VectorXd x_;  // n knots
  Eigen::VectorXd s_;  // n spline values at the knots
  Eigen::VectorXd d_;  // n first derivatives at the knots
  Eigen::VectorXd e_;  // n second derivatives at the knots
  double p_ = 0.0;
  double gcv_ = std::numeric_limits<double>::quiet_NaN();
  double traceA_ = std::numeric_limits<double>::quiet_NaN();
  friend struct GcvSplineFitter;
};

/// One spline per column of a table (OpenSim's GCVSplineSet(5, storage)).
class GcvSplineSet {
 public:
  explicit GcvSplineSet(const Table& table, double errorVariance = 0.0);
  /// Derivative `order` of every column at t, ncol values, into out.
  void eval(double t, int order, Eigen::Ref<Eigen::VectorXd> out) const;
  /// A table of derivative `order` at the given times (labels kept, header inDegrees=no).
  Table evalTable(const Eigen::VectorXd& times, int order) const;
  const GcvSpline& spline(int column) const { return splines_[column]; }
  double minX() const { return minX_; }
  double maxX() const { return maxX_; }

 private:
  Table layout_;  // labels and header of the source (no rows)
  std::vector<GcvSpline> splines_;
  double minX_ = 0, maxX_ = 0;
};

}  // namespace gaitapp
