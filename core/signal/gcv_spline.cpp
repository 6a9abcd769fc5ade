#include "core/signal/gcv_spline.h"

#include <cmath>

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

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

/// Builds and solves the banded system of the natural quintic smoothing spline.
struct GcvSplineFitter {
  const Eigen::VectorXd& x;
  Eigen::VectorXd w;
  double p;
  int n;
  Eigen::SparseMatrix<double> M;  // 3n x 3n system
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;

  GcvSplineFitter(const Eigen::VectorXd& xx, const Eigen::VectorXd& ww, double pp)
      : x(xx), w(ww), p(pp), n(static_cast<int>(xx.size())) {
    build();
  }

  // Row scalings keep the third/fourth/fifth-derivative rows comparable.
  void build() {
    const double hbar = (x[n - 1] - x[0]) / (n - 1);
    std::vector<Eigen::Triplet<double>> trip;
    trip.reserve(static_cast<size_t>(n) * 40);
    int row = 0;
    // Adds coef * (derivative `order` of interval k at side `right`) to row.
    auto addDeriv = [&](int r, int k, int order, bool right, double scale) {
      const double h = x[k + 1] - x[k];
      Eigen::Matrix<double, 3, 6> a = hermiteCoefficients(h);
      Eigen::Matrix<double, 1, 6> c = Eigen::Matrix<double, 1, 6>::Zero();
      if (order == 3 && right) c = (6 * a.row(0) + 24 * a.row(1) + 60 * a.row(2)) / (h * h * h);
      if (order == 3 && !right) c = 6 * a.row(0) / (h * h * h);
      if (order == 4 && right) c = (24 * a.row(1) + 120 * a.row(2)) / (h * h * h * h);
      if (order == 4 && !right) c = 24 * a.row(1) / (h * h * h * h);
      if (order == 5) c = 120 * a.row(2) / (h * h * h * h * h);
      for (int j = 0; j < 6; ++j) trip.emplace_back(r, 3 * k + j, scale * c(j));
    };
    const double s3 = hbar * hbar * hbar, s4 = s3 * hbar, s5 = s4 * hbar;
    // Natural end conditions: s''' = s'''' = 0 at both ends.
    addDeriv(row++, 0, 3, false, s3);
    addDeriv(row++, 0, 4, false, s4);
    addDeriv(row++, n - 2, 3, true, s3);
    addDeriv(row++, n - 2, 4, true, s4);
    // C3 and C4 continuity at interior knots.
    for (int i = 1; i < n - 1; ++i) {
      addDeriv(row, i - 1, 3, true, s3);
      addDeriv(row++, i, 3, false, -s3);
      addDeriv(row, i - 1, 4, true, s4);
      addDeriv(row++, i, 4, false, -s4);
    }
    // Knot conditions: interpolation (p = 0) or the fifth-derivative jump
    // p * (s5(x_i+) - s5(x_i-)) = -w_i (y_i - s_i).
    for (int i = 0; i < n; ++i) {
      if (p == 0.0) {
        trip.emplace_back(row++, 3 * i, 1.0);
        continue;
      }
      const double sc = s5 / p;  // rows scaled by hbar^5 / p... expressed as below
      if (i < n - 1) addDeriv(row, i, 5, false, s5);
      if (i > 0) addDeriv(row, i - 1, 5, false, -s5);
      trip.emplace_back(row++, 3 * i, -w[i] * sc);
    }
    GAITAPP_DEMAND(row == 3 * n, "spline system is not square");
    M.resize(3 * n, 3 * n);
    M.setFromTriplets(trip.begin(), trip.end());
    lu.compute(M);
    GAITAPP_DEMAND(lu.info() == Eigen::Success, "spline system factorization failed");
  }

  // Right-hand side for data y.
  Eigen::VectorXd rhs(const Eigen::VectorXd& y) const {
    const double hbar = (x[n - 1] - x[0]) / (n - 1);
    const double s5 = std::pow(hbar, 5);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(3 * n);
    for (int i = 0; i < n; ++i) b[2 * (n - 2) + 4 + i] = (p == 0.0) ? y[i] : -w[i] * y[i] * s5 / p;
    return b;
  }

  Eigen::VectorXd solve(const Eigen::VectorXd& y) { return lu.solve(rhs(y)); }

  // Trace of the influence matrix dS/dy, one solve per data point.
  double traceInfluence() {
    double tr = 0;
    Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < n; ++i) {
      e[i] = 1.0;
      tr += solve(e)[3 * i];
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
  return fromSolution(x, f.solve(y), p);
}

GcvSpline GcvSpline::fit(const Eigen::VectorXd& x, const Eigen::VectorXd& y, double errorVariance) {
  if (errorVariance == 0.0) return fitWithSmoothing(x, y, 0.0);
  const int n = static_cast<int>(x.size());
  const Eigen::VectorXd w = Eigen::VectorXd::Ones(n);
  // Criterion at log p: GCV (variance unknown) or estimated true MSE (variance known).
  auto criterion = [&](double logp, double* trace) {
    GcvSplineFitter f(x, w, std::exp(logp));
    Eigen::VectorXd z = f.solve(y);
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
    // Interpolating splines on one time column share one system: factorized once, solved per
    // column (the same numbers as fitting each column alone).
    for (int c = 0; c < table.ncol(); ++c) GcvSpline::checkFitInputs(table.time, table.data.col(c), 0.0);
    GcvSplineFitter f(table.time, Eigen::VectorXd::Ones(table.nrow()), 0.0);
    for (int c = 0; c < table.ncol(); ++c)
      splines_.push_back(GcvSpline::fromSolution(table.time, f.solve(table.data.col(c)), 0.0));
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
