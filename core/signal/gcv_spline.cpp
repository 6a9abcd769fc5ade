#include "core/signal/gcv_spline.h"

#include <cmath>

#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <SimTKlapack.h>

#include "core/common/error.h"

namespace gaitapp {

namespace {

// Quintic Hermite on one interval: scaled coefficients A_k = a_k h^k (k = 3,4,5) as linear
// combinations of the 6 end unknowns (s0, d0, e0, s1, d1, e1).
Eigen::Matrix<double, 3, 6> hermiteCoefficients(double h) {
  Eigen::Matrix<double, 3, 6> r = Eigen::Matrix<double, 3, 6>::Zero();
  // R0 = s1 - s0 - d0 h - e0 h^2/2
  r(0, 0) = -1; r(0, 1) = -h; r(0, 2) = -0.5 * h * h; r(0, 3) = 1;
  // R1 h = (d1 - d0 - e0 h) h
  r(1, 1) = -h; r(1, 2) = -h * h; r(1, 4) = h;
  // R2 h^2 = (e1 - e0) h^2
  r(2, 2) = -h * h; r(2, 5) = h * h;
  Eigen::Matrix3d c;
  c << 10, -4, 0.5, -15, 7, -1, 6, -3, 0.5;
  return c * r;
}

}  // namespace

/// Builds and solves the 3n x 3n system of the natural quintic smoothing spline. The unknowns
/// are (s_i, d_i, e_i) knot by knot, and so are the equations: at knot i the C3 and C4
/// continuity conditions (at the two ends the natural conditions, third and fourth derivative
/// zero), then its knot condition. An equation of knot i involves the unknowns of knots i-1, i
/// and i+1 only: the matrix has 5 sub- and 5 super-diagonals. Two factorizations of that one
/// system (docs/io.md, "GCV spline"):
///  * Banded: LAPACK's banded LU with partial pivoting (dgbtrf, O(n)), all right-hand sides
///    solved at once (dgbtrs: the same arithmetic per column as one at a time). The
///    interpolation row is 2^20 s_i = 2^20 y_i, exact, and large enough that pivoting takes it
///    for s_i, so s_i = y_i to the bit. A table's splines (GcvSplineSet: the kinematics of `so`,
///    `id`, run-tool) use it.
///  * Sparse: Eigen's SparseLU on the rows in their former order (end conditions, continuity,
///    knot conditions), what every fit used before. GcvSpline::fit keeps it because the gait
///    pipeline's optimizer follows the last bits of the motion's derivatives (sampled_motion.cpp):
///    moving it moved examples/gmed_weakness from 25 iterations to a stop at 11 with an
///    objective 17 % higher. Its rounding is 30x the banded one's in the second derivative
///    (tests/core/signal/gcv_spline_test.cpp).
struct GcvSplineFitter {
  enum class Factorization { Sparse, Banded };
  static constexpr int kl = 5, ku = 5, ldab = 2 * kl + ku + 1;
  static constexpr double kBandedInterpolationRow = 1048576.0;  // 2^20
  const Eigen::VectorXd& x;
  Eigen::VectorXd w;
  double p;
  int n;
  Factorization how;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;  // Sparse
  Eigen::MatrixXd ab;  // Banded: ldab x 3n, LAPACK's band storage of the system, then its LU
  std::vector<int> ipiv;

  GcvSplineFitter(const Eigen::VectorXd& xx, const Eigen::VectorXd& ww, double pp,
                  Factorization f = Factorization::Sparse)
      : x(xx), w(ww), p(pp), n(static_cast<int>(xx.size())), how(f) {
    build();
  }

  // The system's entries, emit(row, column, value) with rows in knot order (3i + 0..2); an
  // entry may come more than once (to be summed, in the order given). Row scalings keep the
  // third/fourth/fifth-derivative rows comparable.
  template <typename Emit>
  void entries(double interpolationRow, Emit&& emit) const {
    const double hbar = (x[n - 1] - x[0]) / (n - 1);
    // Adds coef * (derivative `order` of interval k at side `right`) to row r.
    auto addDeriv = [&](int r, int k, int order, bool right, double scale) {
      const double h = x[k + 1] - x[k];
      Eigen::Matrix<double, 3, 6> a = hermiteCoefficients(h);
      Eigen::Matrix<double, 1, 6> c = Eigen::Matrix<double, 1, 6>::Zero();
      if (order == 3 && right) c = (6 * a.row(0) + 24 * a.row(1) + 60 * a.row(2)) / (h * h * h);
      if (order == 3 && !right) c = 6 * a.row(0) / (h * h * h);
      if (order == 4 && right) c = (24 * a.row(1) + 120 * a.row(2)) / (h * h * h * h);
      if (order == 4 && !right) c = 24 * a.row(1) / (h * h * h * h);
      if (order == 5) c = 120 * a.row(2) / (h * h * h * h * h);
      for (int j = 0; j < 6; ++j) emit(r, 3 * k + j, scale * c(j));
    };
    const double s3 = hbar * hbar * hbar, s4 = s3 * hbar, s5 = s4 * hbar;
    for (int i = 0; i < n; ++i) {
      const int row = 3 * i;
      if (i == 0) {  // natural end conditions: third and fourth derivatives zero
        addDeriv(row, 0, 3, false, s3);
        addDeriv(row + 1, 0, 4, false, s4);
      } else if (i == n - 1) {
        addDeriv(row, n - 2, 3, true, s3);
        addDeriv(row + 1, n - 2, 4, true, s4);
      } else {  // C3 and C4 continuity at interior knots
        addDeriv(row, i - 1, 3, true, s3);
        addDeriv(row, i, 3, false, -s3);
        addDeriv(row + 1, i - 1, 4, true, s4);
        addDeriv(row + 1, i, 4, false, -s4);
      }
      // Knot condition: interpolation (p = 0) or the fifth-derivative jump
      // p * (s5(x_i+) - s5(x_i-)) = -w_i (y_i - s_i), scaled by hbar^5 / p.
      if (p == 0.0) {
        emit(row + 2, 3 * i, interpolationRow);
        continue;
      }
      const double sc = s5 / p;
      if (i < n - 1) addDeriv(row + 2, i, 5, false, s5);
      if (i > 0) addDeriv(row + 2, i - 1, 5, false, -s5);
      emit(row + 2, 3 * i, -w[i] * sc);
    }
  }

  // The sparse path's row of knot-ordered row r: end conditions, continuity, knot conditions.
  int sparseRow(int r) const {
    const int i = r / 3, t = r % 3;
    if (t == 2) return 2 * (n - 2) + 4 + i;
    if (i == 0) return t;
    if (i == n - 1) return 2 + t;
    return 4 + 2 * (i - 1) + t;
  }

  void build() {
    const int size = 3 * n;
    if (how == Factorization::Sparse) {
      std::vector<Eigen::Triplet<double>> trip;
      trip.reserve(static_cast<size_t>(n) * 40);
      entries(1.0, [&](int r, int c, double v) { trip.emplace_back(sparseRow(r), c, v); });
      Eigen::SparseMatrix<double> M(size, size);
      M.setFromTriplets(trip.begin(), trip.end());
      lu.compute(M);
      GAITAPP_DEMAND(lu.info() == Eigen::Success, "spline system factorization failed");
      return;
    }
    ab.setZero(ldab, size);
    // A(r, c) lives at ab(kl + ku + r - c, c) (dgbtrf's layout, 0-based).
    entries(kBandedInterpolationRow, [&](int r, int c, double v) {
      GAITAPP_DEMAND(c - r <= ku && r - c <= kl, "spline system entry outside its band");
      ab(kl + ku + r - c, c) += v;
    });
    ipiv.resize(size);
    int info = 0;
    dgbtrf_(size, size, kl, ku, ab.data(), ldab, ipiv.data(), info);
    GAITAPP_DEMAND(info == 0, "spline system factorization failed");
  }

  // The solutions (3n x m: s, d, e per knot) for the data columns Y (n x m).
  Eigen::MatrixXd solve(const Eigen::Ref<const Eigen::MatrixXd>& y) const {
    const double hbar = (x[n - 1] - x[0]) / (n - 1);
    const double s5 = std::pow(hbar, 5);
    const bool banded = how == Factorization::Banded;
    const double interpolationRow = banded ? kBandedInterpolationRow : 1.0;
    Eigen::MatrixXd z = Eigen::MatrixXd::Zero(3 * n, y.cols());
    for (int j = 0; j < y.cols(); ++j)
      for (int i = 0; i < n; ++i)
        z(banded ? 3 * i + 2 : sparseRow(3 * i + 2), j) =
            (p == 0.0) ? interpolationRow * y(i, j) : -w[i] * y(i, j) * s5 / p;
    if (!banded) {
      for (int j = 0; j < z.cols(); ++j) z.col(j) = lu.solve(z.col(j).eval());
      return z;
    }
    const int size = 3 * n, nrhs = static_cast<int>(z.cols());
    int info = 0;
    // dgbtrs reads the factors only (its prototype lacks the const).
    dgbtrs_('N', size, kl, ku, nrhs, const_cast<double*>(ab.data()), ldab, ipiv.data(), z.data(), size, info);
    GAITAPP_DEMAND(info == 0, "spline system solve failed");
    return z;
  }

  // Trace of the influence matrix dS/dy, one solve per data point.
  double traceInfluence() const {
    double tr = 0;
    Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < n; ++i) {
      e[i] = 1.0;
      tr += solve(e)(3 * i, 0);
      e[i] = 0.0;
    }
    return tr;
  }
};

void GcvSpline::checkFitInputs(const Eigen::VectorXd& x, const Eigen::VectorXd& y, double p) {
  const int n = static_cast<int>(x.size());
  GAITAPP_DEMAND(y.size() == n, "spline x and y sizes differ");
  GAITAPP_DEMAND(n >= 6, "a quintic spline needs at least 6 points");
  GAITAPP_DEMAND(p >= 0.0, "smoothing parameter must be non-negative");
  for (int i = 1; i < n; ++i) GAITAPP_DEMAND(x[i] > x[i - 1], "spline knots must increase strictly");
}

GcvSpline GcvSpline::fromSolution(const Eigen::VectorXd& x, const Eigen::VectorXd& z, double p) {
  const int n = static_cast<int>(x.size());
  GcvSpline s;
  s.x_ = x;
  s.s_.resize(n);
  s.d_.resize(n);
  s.e_.resize(n);
  for (int i = 0; i < n; ++i) {
    s.s_[i] = z[3 * i];
    s.d_[i] = z[3 * i + 1];
    s.e_[i] = z[3 * i + 2];
  }
  s.p_ = p;
  return s;
}

GcvSpline GcvSpline::fitWithSmoothing(const Eigen::VectorXd& x, const Eigen::VectorXd& y, double p,
                                      const Eigen::VectorXd& weights) {
  checkFitInputs(x, y, p);
  const int n = static_cast<int>(x.size());
  Eigen::VectorXd w = weights.size() == n ? weights : Eigen::VectorXd::Ones(n);
  GcvSplineFitter f(x, w, p);
  return fromSolution(x, f.solve(y).col(0), p);
}

GcvSpline GcvSpline::fit(const Eigen::VectorXd& x, const Eigen::VectorXd& y, double errorVariance) {
  if (errorVariance == 0.0) return fitWithSmoothing(x, y, 0.0);
  const int n = static_cast<int>(x.size());
  const Eigen::VectorXd w = Eigen::VectorXd::Ones(n);
  // Criterion at log p: GCV (variance unknown) or estimated true MSE (variance known).
  auto criterion = [&](double logp, double* trace) {
    GcvSplineFitter f(x, w, std::exp(logp));
    const Eigen::VectorXd z = f.solve(y).col(0);
    double rss = 0;
    for (int i = 0; i < n; ++i) rss += (y[i] - z[3 * i]) * (y[i] - z[3 * i]);
    double trA = f.traceInfluence();
    if (trace) *trace = trA;
    double dof = n - trA;
    if (errorVariance < 0) return (rss / n) / ((dof / n) * (dof / n));
    return rss / n + 2.0 * errorVariance * trA / n - errorVariance;
  };
  // Coarse scan over log p around the natural scale h^5, then golden-section refinement.
  const double hbar = (x[n - 1] - x[0]) / (n - 1);
  const double center = 5.0 * std::log(hbar);
  double best = center, bestV = criterion(center, nullptr);
  const double step = std::log(10.0);
  for (int k = -12; k <= 12; ++k) {
    double lp = center + k * step, v = criterion(lp, nullptr);
    if (v < bestV) bestV = v, best = lp;
  }
  double a = best - step, b = best + step;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = criterion(c, nullptr), fd = criterion(d, nullptr);
  while (b - a > 1e-6) {
    if (fc < fd) b = d, d = c, fd = fc, c = b - g * (b - a), fc = criterion(c, nullptr);
    else a = c, c = d, fc = fd, d = a + g * (b - a), fd = criterion(d, nullptr);
  }
  const double logp = 0.5 * (a + b);
  GcvSpline s = fitWithSmoothing(x, y, std::exp(logp));
  s.gcv_ = criterion(logp, &s.traceA_);
  return s;
}

double GcvSpline::eval(double x, int order) const {
  const int n = static_cast<int>(x_.size());
  GAITAPP_DEMAND(n >= 2, "evaluating an empty spline");
  GAITAPP_DEMAND(order >= 0 && order <= 4, "spline derivative order must be 0..4");
  // Outside the knots: the quadratic continuation.
  if (x < x_[0] || x > x_[n - 1]) {
    int i = x < x_[0] ? 0 : n - 1;
    double t = x - x_[i];
    if (order == 0) return s_[i] + d_[i] * t + 0.5 * e_[i] * t * t;
    if (order == 1) return d_[i] + e_[i] * t;
    if (order == 2) return e_[i];
    return 0.0;
  }
  // Interval and local quintic.
  int k = static_cast<int>(std::upper_bound(x_.data(), x_.data() + n, x) - x_.data()) - 1;
  k = std::clamp(k, 0, n - 2);
  const double h = x_[k + 1] - x_[k], t = x - x_[k];
  Eigen::Matrix<double, 6, 1> u;
  u << s_[k], d_[k], e_[k], s_[k + 1], d_[k + 1], e_[k + 1];
  Eigen::Vector3d A = hermiteCoefficients(h) * u;
  const double a3 = A[0] / (h * h * h), a4 = A[1] / (h * h * h * h), a5 = A[2] / (h * h * h * h * h);
  switch (order) {
    case 0: return s_[k] + t * (d_[k] + t * (0.5 * e_[k] + t * (a3 + t * (a4 + t * a5))));
    case 1: return d_[k] + t * (e_[k] + t * (3 * a3 + t * (4 * a4 + t * 5 * a5)));
    case 2: return e_[k] + t * (6 * a3 + t * (12 * a4 + t * 20 * a5));
    case 3: return 6 * a3 + t * (24 * a4 + t * 60 * a5);
    default: return 24 * a4 + t * 120 * a5;
  }
}

GcvSplineSet::GcvSplineSet(const Table& table, double errorVariance) : layout_(table) {
  layout_.time.resize(0);
  layout_.data.resize(0, table.ncol());
  layout_.lines.clear();
  if (table.nrow() < 6) {
    throw InputError(SourceLoc{table.source, 0, ""},
                     "a quintic spline needs at least 6 rows, got " + std::to_string(table.nrow()));
  }
  if (errorVariance == 0.0 && table.ncol() > 0) {
    // Interpolating splines on one time column share one system: factorized once (banded LU),
    // all columns solved together.
    for (int c = 0; c < table.ncol(); ++c) GcvSpline::checkFitInputs(table.time, table.data.col(c), 0.0);
    const GcvSplineFitter f(table.time, Eigen::VectorXd::Ones(table.nrow()), 0.0, GcvSplineFitter::Factorization::Banded);
    const Eigen::MatrixXd z = f.solve(table.data);
    for (int c = 0; c < table.ncol(); ++c) splines_.push_back(GcvSpline::fromSolution(table.time, z.col(c), 0.0));
  } else {
    for (int c = 0; c < table.ncol(); ++c) splines_.push_back(GcvSpline::fit(table.time, table.data.col(c), errorVariance));
  }
  minX_ = table.time[0];
  maxX_ = table.time[table.nrow() - 1];
}

void GcvSplineSet::eval(double t, int order, Eigen::Ref<Eigen::VectorXd> out) const {
  GAITAPP_DEMAND(out.size() == static_cast<int>(splines_.size()), "output size must equal ncol");
  for (size_t c = 0; c < splines_.size(); ++c) out[c] = splines_[c].eval(t, order);
}

Table GcvSplineSet::evalTable(const Eigen::VectorXd& times, int order) const {
  Table out = layout_;
  out.header["inDegrees"] = layout_.inDegrees() ? "yes" : "no";
  out.time = times;
  out.data.resize(times.size(), layout_.ncol());
  Eigen::VectorXd row(layout_.ncol());
  for (int r = 0; r < times.size(); ++r) {
    eval(times[r], order, row);
    out.data.row(r) = row.transpose();
  }
  return out;
}

}  // namespace gaitapp
