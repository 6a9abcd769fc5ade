#include "core/so/qp_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/common/error.h"

namespace gaitapp {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// A residual component outside range(M) larger than this fraction of ||r|| needs a null step.
constexpr double kNullFraction = 1e-8;
// Relative tolerance of the sign and bound checks that accept a least-squares polish.
constexpr double kPolishTol = 1e-8;
// |A'd|_i below this times ||a_i|| ||d|| counts as zero in the line search.
constexpr double kRateTol = 1e-12;
// Relative size below which a row is dependent in the polish's QR.
constexpr double kQrRankTol = 1e-11;
// Penalty continuation of the least-squares phase: 1/rho = tau * scaleM.
constexpr double kPenaltyTaus[] = {1e-4, 1e-7, 1e-10};

// Householder reflector H = I - beta v v' with H x = alpha e1; overwrites x by v.
template <typename Seg>
double householder(Seg&& x, double& alpha) {
  const double norm = x.norm();
  if (norm == 0.0) {
    alpha = 0.0;
    return 0.0;
  }
  alpha = x[0] > 0.0 ? -norm : norm;
  const double beta = 1.0 / (alpha * (alpha - x[0]));
  x[0] -= alpha;
  return beta;
}

std::string sizeMsg(const char* what, Eigen::Index expected, Eigen::Index got) {
  return std::string("BoxEqualityQp: ") + what + ": expected " + std::to_string(expected) +
         ", got " + std::to_string(got);
}
}  // namespace

struct BoxEqualityQp::Problem {
  const Eigen::Ref<const Eigen::VectorXd>& w;
  const Eigen::Ref<const Eigen::VectorXd>& c;
  const Eigen::Ref<const Eigen::MatrixXd>& A;
  const Eigen::Ref<const Eigen::VectorXd>& b;
  const Eigen::Ref<const Eigen::VectorXd>& lb;
  const Eigen::Ref<const Eigen::VectorXd>& ub;
  bool hasC;
  double ci(int i) const { return hasC ? c[i] : 0.0; }
};

BoxEqualityQp::BoxEqualityQp(int n, int m, QpOptions options)
    : n_(n), m_(m), opt_(options), lambda_(Eigen::VectorXd::Zero(m)), lambdaPen_(m), r_(m), d_(m), nu_(m),
      tm_(m), tm2_(m), z_(n), x_(n), q_(n), tn_(n), xc_(n), colNorm_(n), viol_(n), rdiag_(m), beta_(m), state_(n, 0), newState_(n, 0), G_(m, n), M_(m, m),
      L_(m, m), QB_(n, m), perm_(m), events_(2 * static_cast<size_t>(n)) {
  GAITAPP_DEMAND(n > 0 && m > 0, "BoxEqualityQp needs n > 0 and m > 0");
  status_.shortfall = Eigen::VectorXd::Zero(m);
}

// Multipliers that best explain x: least squares of W_F x_F + c_F = A_F' lambda on the
// components of x strictly inside their bounds.
void BoxEqualityQp::fitMultipliers(const Problem& p, const Eigen::VectorXd& x) {
  lambda_.setZero();
  if (!x.allFinite()) return;
  tm_.setZero();
  for (int i = 0; i < n_; ++i) {
    const bool inside = p.lb[i] < x[i] && x[i] < p.ub[i];
    state_[i] = inside ? 0 : -1;
    if (inside) tm_ += p.A.col(i) * (x[i] + p.ci(i) / p.w[i]);
  }
  buildNormalMatrix(p, 0.0);
  if (factorPivoted() == 0) return;
  solveBasic(tm_, lambda_, nu_);
}

// Primal point of the current multipliers and the dual gradient there.
void BoxEqualityQp::evaluate(const Problem& p, double invRho) {
  z_.noalias() = p.A.transpose() * lambda_;
  for (int i = 0; i < n_; ++i) {
    const double lo = p.lb[i], hi = p.ub[i];
    const double zi = (z_[i] - p.ci(i)) / p.w[i];
    z_[i] = zi;
    if (lo == hi) {
      state_[i] = 2;
      x_[i] = lo;
    } else if (zi <= lo) {
      state_[i] = -1;
      x_[i] = lo;
    } else if (zi >= hi) {
      state_[i] = 1;
      x_[i] = hi;
    } else {
      state_[i] = 0;
      x_[i] = zi;
    }
  }
  r_ = p.b;
  r_.noalias() -= p.A * x_;
  if (invRho > 0.0) r_ -= invRho * lambda_;
}

// M = A_F W_F^-1 A_F' + shift I over the free set, full symmetric storage.
void BoxEqualityQp::buildNormalMatrix(const Problem& p, double shift) {
  int nf = 0;
  for (int i = 0; i < n_; ++i)
    if (state_[i] == 0) G_.col(nf++) = p.A.col(i) / std::sqrt(p.w[i]);
  M_.setZero();
  if (nf > 0) M_.selfadjointView<Eigen::Lower>().rankUpdate(G_.leftCols(nf));
  for (int j = 0; j < m_; ++j) {
    M_(j, j) += shift;
    for (int i = j + 1; i < m_; ++i) M_(j, i) = M_(i, j);
  }
}

// Cholesky with diagonal pivoting, P'MP = L L', stopping at the numerical rank. Only the lower
// triangle is kept (the trailing block is symmetric: its upper half was the same numbers).
int BoxEqualityQp::factorPivoted() {
  L_ = M_;
  for (int j = 0; j < m_; ++j) perm_[j] = j;
  const double thresh = opt_.rankTolerance * std::max(scaleM_, M_.diagonal().maxCoeff());
  int j = 0;
  for (; j < m_; ++j) {
    // Largest remaining diagonal becomes the pivot.
    int piv = j;
    for (int i = j + 1; i < m_; ++i)
      if (L_(i, i) > L_(piv, piv)) piv = i;
    if (!(L_(piv, piv) > thresh)) break;
    if (piv != j) {
      // Rows j and piv of the columns done; the symmetric swap of j and piv in the lower
      // triangle of the trailing block (LAPACK's dsyswapr).
      for (int c = 0; c < j; ++c) std::swap(L_(j, c), L_(piv, c));
      std::swap(L_(j, j), L_(piv, piv));
      for (int i = j + 1; i < piv; ++i) std::swap(L_(i, j), L_(piv, i));
      for (int i = piv + 1; i < m_; ++i) std::swap(L_(i, j), L_(i, piv));
      std::swap(perm_[j], perm_[piv]);
    }
    // Column j of L and the Schur complement of the trailing block, its lower triangle.
    const double djj = std::sqrt(L_(j, j));
    L_(j, j) = djj;
    const int rem = m_ - j - 1;
    if (rem == 0) continue;
    L_.col(j).tail(rem) /= djj;
    for (int c = j + 1; c < m_; ++c) L_.col(c).tail(m_ - c) -= L_.col(j).tail(m_ - c) * L_(c, j);
  }
  rank_ = j;
  return rank_;
}

// Basic solution out of M out = rhs on the factored rank, and the null-space direction
// nu = N N' rhs (N spans null(M)); nu'rhs = ||N'rhs||^2 measures rhs outside range(M).
void BoxEqualityQp::solveBasic(const Eigen::VectorXd& rhs, Eigen::VectorXd& out,
                               Eigen::VectorXd& nullDir) {
  const int k = rank_, nk = m_ - rank_;
  for (int i = 0; i < m_; ++i) tm_[i] = rhs[perm_[i]];
  const auto L11 = L_.topLeftCorner(k, k).triangularView<Eigen::Lower>();
  // y1 = L11^-1 rhs1, e2 = rhs2 - L21 y1, out1 = L11^-T y1.
  L11.solveInPlace(tm_.head(k));
  if (nk > 0) tm_.tail(nk).noalias() -= L_.bottomLeftCorner(nk, k) * tm_.head(k);
  tm2_.head(k) = tm_.head(k);
  L11.transpose().solveInPlace(tm2_.head(k));
  out.setZero();
  for (int i = 0; i < k; ++i) out[perm_[i]] = tm2_[i];
  nullDir.setZero();
  if (nk == 0) return;
  // nu = P [-L11^-T L21' e2; e2].
  tm2_.head(k).noalias() = L_.bottomLeftCorner(nk, k).transpose() * tm_.tail(nk);
  L11.transpose().solveInPlace(tm2_.head(k));
  for (int i = 0; i < k; ++i) nullDir[perm_[i]] = -tm2_[i];
  for (int i = 0; i < nk; ++i) nullDir[perm_[k + i]] = tm_[k + i];
}

// Exact maximization of the concave piecewise quadratic t -> g(lambda + t d) over t >= 0.
// Its derivative is piecewise linear and decreasing; walk its breakpoints in order.
// Returns false when it stays positive for all t (an unbounded ray: A x = b is infeasible).
bool BoxEqualityQp::lineSearch(const Problem& p, double invRho, double& tOut) {
  q_.noalias() = p.A.transpose() * d_;
  double val = d_.dot(r_);
  tOut = 0.0;
  if (!(val > 0.0)) return true;
  const double dd = d_.squaredNorm(), dn = std::sqrt(dd);
  // Initial slope from the variables free just after t = 0, and the later events.
  double slope = -invRho * dd;
  int nfree = 0, ne = 0;
  for (int i = 0; i < n_; ++i) {
    if (state_[i] == 2) continue;
    const double v = q_[i] / p.w[i], zi = z_[i], lo = p.lb[i], hi = p.ub[i];
    const double curv = q_[i] * v;
    // A rate at roundoff level (d orthogonal to column i) would give spurious far breakpoints.
    if (std::abs(q_[i]) <= kRateTol * colNorm_[i] * dn) {
      continue;
    } else if (v > 0.0) {
      if (zi >= lo && zi < hi) slope -= curv, ++nfree;
      if (zi < lo) events_[ne++] = {(lo - zi) / v, -curv};
      if (zi < hi && hi < kInf) events_[ne++] = {(hi - zi) / v, curv};
    } else {
      if (zi > lo && zi <= hi) slope -= curv, ++nfree;
      if (zi > hi) events_[ne++] = {(hi - zi) / v, -curv};
      if (zi > lo && lo > -kInf) events_[ne++] = {(lo - zi) / v, curv};
    }
  }
  std::sort(events_.begin(), events_.begin() + ne);
  double t = 0.0;
  for (int e = 0; e < ne; ++e) {
    const double te = events_[e].first;
    const double ve = val + slope * (te - t);
    if (ve <= 0.0) break;
    t = te;
    val = ve;
    slope += events_[e].second;
    nfree += events_[e].second < 0.0 ? 1 : -1;
    if (nfree == 0) slope = -invRho * dd;
  }
  if (slope < 0.0) {
    tOut = t + val / -slope;
    return true;
  }
  // Flat to within tolerance: the maximum is the last breakpoint.
  tOut = t;
  const double scale = 1.0 + p.b.lpNorm<Eigen::Infinity>();
  return val <= opt_.feasibilityTolerance * scale * std::sqrt(dd);
}

BoxEqualityQp::Step BoxEqualityQp::newtonStep(const Problem& p, double invRho) {
  buildNormalMatrix(p, invRho);
  factorPivoted();
  solveBasic(r_, d_, nu_);
  // A residual the free set cannot span: move along null(M) instead (frees bounded variables
  // or proves infeasibility).
  const double nullGain = nu_.dot(r_);
  if (rank_ < m_ && nullGain > kNullFraction * kNullFraction * r_.squaredNorm()) d_ = nu_;
  double t = 0.0;
  if (!lineSearch(p, invRho, t)) return Step::Unbounded;
  if (!(t > 0.0) || !std::isfinite(t)) return Step::Stalled;
  // A step lost in the roundoff of lambda makes no progress.
  if (t * d_.lpNorm<Eigen::Infinity>() <= 1e-15 * lambda_.lpNorm<Eigen::Infinity>())
    return Step::Stalled;
  lambda_ += t * d_;
  return Step::Moved;
}

// Size of the terms that make up A x - b: 1 + ||b||_inf + max_j sum_i |A_ji x_i|. The
// residual cannot be resolved below rounding of this.
double BoxEqualityQp::residualScale(const Problem& p) {
  tm2_.setZero();
  for (int i = 0; i < n_; ++i) tm2_ += p.A.col(i).cwiseAbs() * std::abs(x_[i]);
  return 1.0 + p.b.lpNorm<Eigen::Infinity>() + tm2_.maxCoeff();
}

// Newton iterations from lambda_ until the dual gradient is below tol x residualScale(). Leaves z_, x_,
// state_, r_ consistent with lambda_.
BoxEqualityQp::Step BoxEqualityQp::runNewton(const Problem& p, double invRho, int maxIter,
                                             int& iterations) {
  for (int it = 0;; ++it) {
    evaluate(p, invRho);
    const double rn = r_.lpNorm<Eigen::Infinity>();
    if (rn <= opt_.feasibilityTolerance * (1.0 + p.b.lpNorm<Eigen::Infinity>()) ||
        rn <= opt_.feasibilityTolerance * residualScale(p))
      return Step::Converged;
    if (it >= maxIter) return Step::Limit;
    ++iterations;
    const Step s = newtonStep(p, invRho);
    if (s == Step::Unbounded || s == Step::Stalled) return s;
  }
}

// Exact least-squares compromise for the free/bound pattern state_: x_B at its bounds,
// A_F x_F = projection of b - A_B x_B onto range(A_F), minimum objective among those.
// Writes x_ (x_F unclipped), lambda_, z_ = A'lambda and tm_ = r = b - A x.
bool BoxEqualityQp::solvePattern(const Problem& p) {
  // x_B at its bounds; h = b - A_B x_B + A_F W_F^-1 c_F.
  for (int i = 0; i < n_; ++i) {
    tn_[i] = state_[i] == 0 ? 0.0 : state_[i] == 1 ? p.ub[i] : p.lb[i];
    x_[i] = tn_[i];
  }
  tm_ = p.b;
  tm_.noalias() -= p.A * tn_;
  for (int i = 0; i < n_; ++i)
    if (state_[i] == 0 && p.hasC) tm_ += p.A.col(i) * (p.c[i] / p.w[i]);
  // The free set's scaled columns as rows: B = (A_F W_F^-1/2)' (nf x m). Substituting
  // x_F = W_F^-1/2 u - W_F^-1 c_F, the pattern problem is u = pinv(B') h (least squares, then
  // minimum norm), solved by orthogonal factorizations only (no normal equations):
  // B P = Q1 R (column pivoting, rank k), then R' v = P'h in the least-squares sense by a
  // second QR, u = Q1 [v; 0]. The multipliers solve R11 (P'lambda)_1 = v.
  int nf = 0;
  for (int i = 0; i < n_; ++i)
    if (state_[i] == 0) QB_.row(nf++) = p.A.col(i).transpose() / std::sqrt(p.w[i]);
  // Row j of the equations counts as dependent once what is left of it after the previous
  // pivots is below kQrRankTol of its own size (row-scale invariant).
  for (int j = 0; j < m_; ++j) perm_[j] = j, rdiag_[j] = QB_.col(j).head(nf).squaredNorm();
  int k = 0;
  for (; k < std::min(nf, m_); ++k) {
    int piv = -1;
    double best = 0.0;
    for (int j = k; j < m_; ++j) {
      const double nj = QB_.col(j).segment(k, nf - k).squaredNorm();
      if (nj > kQrRankTol * kQrRankTol * rdiag_[j] && nj > best) best = nj, piv = j;
    }
    if (piv < 0) break;
    if (piv != k) {
      QB_.col(k).head(nf).swap(QB_.col(piv).head(nf));
      std::swap(perm_[k], perm_[piv]);
      std::swap(rdiag_[k], rdiag_[piv]);
    }
    auto v = QB_.col(k).segment(k, nf - k);
    beta_[k] = householder(v, rdiag_[k]);
    for (int j = k + 1; j < m_; ++j) {
      auto col = QB_.col(j).segment(k, nf - k);
      col -= (beta_[k] * v.dot(col)) * v;
    }
  }
  lambda_.setZero();
  if (k > 0) {
    // C = R' (m x k) and t = P'h; QR of C, then v = R2^-1 (Q2't)_1.
    for (int j = 0; j < k; ++j)
      for (int c = 0; c < m_; ++c) L_(c, j) = c < j ? 0.0 : c == j ? rdiag_[j] : QB_(j, c);
    for (int i = 0; i < m_; ++i) tm2_[i] = tm_[perm_[i]];
    for (int j = 0; j < k; ++j) {
      auto v = L_.col(j).segment(j, m_ - j);
      double alpha = 0.0;
      const double beta = householder(v, alpha);
      for (int c = j + 1; c < k; ++c) {
        auto col = L_.col(c).segment(j, m_ - j);
        col -= (beta * v.dot(col)) * v;
      }
      auto t = tm2_.segment(j, m_ - j);
      t -= (beta * v.dot(t)) * v;
      d_[j] = alpha;  // diagonal of R2
    }
    for (int j = k - 1; j >= 0; --j) {
      double sum = tm2_[j];
      for (int c = j + 1; c < k; ++c) sum -= L_(j, c) * tm2_[c];
      tm2_[j] = sum / d_[j];
    }
    // u = Q1 [v; 0] in q_ (first nf entries).
    q_.head(nf).setZero();
    q_.head(k) = tm2_.head(k);
    for (int j = k - 1; j >= 0; --j) {
      const auto v = QB_.col(j).segment(j, nf - j);
      auto u = q_.segment(j, nf - j);
      u -= (beta_[j] * v.dot(u)) * v;
    }
    // lambda: R11 y = v, lambda = P [y; 0].
    for (int j = k - 1; j >= 0; --j) {
      double sum = tm2_[j];
      for (int c = j + 1; c < k; ++c) sum -= QB_(j, c) * d_[c];
      d_[j] = sum / rdiag_[j];
    }
    for (int j = 0; j < k; ++j) lambda_[perm_[j]] = d_[j];
  } else {
    q_.head(nf).setZero();
  }
  // x_F from u; z = A'lambda for the bound multipliers.
  z_.noalias() = p.A.transpose() * lambda_;
  for (int i = 0, f = 0; i < n_; ++i)
    if (state_[i] == 0) x_[i] = q_[f++] / std::sqrt(p.w[i]) - p.ci(i) / p.w[i];
  tm_ = p.b;
  tm_.noalias() -= p.A * x_;
  return true;
}

// Optimality of the pattern solution for both stages. For each violated condition writes
// its relative size to viol_ and the state that would repair it to newState_; returns the
// index of the largest violation or -1 when the solution is optimal.
int BoxEqualityQp::patternViolations(const Problem& p) {
  // Least-squares gradient A'r, with r = tm_ from solvePattern.
  const double rn = std::max(tm_.norm(), opt_.feasibilityTolerance * residualScale(p));
  tn_.noalias() = p.A.transpose() * tm_;
  int worst = -1;
  for (int i = 0; i < n_; ++i) {
    viol_[i] = 0.0;
    newState_[i] = state_[i];
    if (state_[i] == 2) continue;
    const double ls = tn_[i], lsScale = colNorm_[i] * rn;
    if (state_[i] == 0) {
      // Free: within bounds, least-squares stationary.
      const double xi = x_[i], xs = 1.0 + std::abs(xi);
      if (xi > p.ub[i]) viol_[i] = (xi - p.ub[i]) / xs, newState_[i] = 1;
      if (xi < p.lb[i]) viol_[i] = (p.lb[i] - xi) / xs, newState_[i] = -1;
      viol_[i] = std::max(viol_[i], std::abs(ls) / lsScale);
    } else {
      // On a bound: least squares must not want to leave it; if indifferent, the objective.
      const double dir = state_[i] == 1 ? 1.0 : -1.0;  // direction that leaves the bound
      if (dir * ls < -kPolishTol * lsScale) {
        viol_[i] = -dir * ls / lsScale;
      } else if (dir * ls <= kPolishTol * lsScale) {
        const double mu = p.w[i] * x_[i] + p.ci(i) - z_[i];
        const double muScale =
            1.0 + std::abs(p.w[i] * x_[i]) + std::abs(p.ci(i)) + std::abs(z_[i]);
        viol_[i] = std::max(0.0, dir * mu) / muScale;
      }
      if (viol_[i] > 0.0) newState_[i] = 0;
    }
    if (viol_[i] <= kPolishTol) viol_[i] = 0.0, newState_[i] = state_[i];
    if (viol_[i] > 0.0 && (worst < 0 || viol_[i] > viol_[worst])) worst = i;
  }
  return worst;
}

// Primal active-set method for the lexicographic problem (least squares, then objective),
// started at the penalized solution x_ with its pattern. Each step goes from the current
// point toward the exact solution of its pattern, stopping at the first bound it meets (which
// joins the pattern); at the pattern's solution the most violated bound is released. Along
// every step ||A x - b|| does not increase and, where it stays equal, the objective
// decreases, so no pattern repeats.
bool BoxEqualityQp::polishLeastSquares(const Problem& p, int& iterations) {
  for (int i = 0; i < n_; ++i) xc_[i] = std::min(std::max(x_[i], p.lb[i]), p.ub[i]);
  for (int it = 0; it < 2 * opt_.maxIterations; ++it, ++iterations) {
    if (!solvePattern(p)) return false;
    // Ratio test along xc -> pattern solution.
    double alpha = 1.0;
    int block = -1;
    for (int i = 0; i < n_; ++i) {
      if (state_[i] != 0) continue;
      const double step = x_[i] - xc_[i];
      if (x_[i] > p.ub[i] && step > 0.0 && (p.ub[i] - xc_[i]) < alpha * step)
        alpha = (p.ub[i] - xc_[i]) / step, block = i;
      if (x_[i] < p.lb[i] && step < 0.0 && (p.lb[i] - xc_[i]) > alpha * step)
        alpha = (p.lb[i] - xc_[i]) / step, block = i;
    }
    if (block >= 0) {
      alpha = std::max(alpha, 0.0);
      for (int i = 0; i < n_; ++i)
        if (state_[i] == 0) xc_[i] += alpha * (x_[i] - xc_[i]);
      state_[block] = x_[block] > p.ub[block] ? 1 : -1;
      xc_[block] = state_[block] == 1 ? p.ub[block] : p.lb[block];
      continue;
    }
    // At the pattern's solution: done, or release the most violated bound.
    xc_ = x_;
    const int worst = patternViolations(p);
    if (worst < 0) return true;
    if (state_[worst] == 0) return false;  // free yet not stationary: numerical trouble
    state_[worst] = 0;
  }
  return false;
}

const QpStatus& BoxEqualityQp::solve(const Eigen::Ref<const Eigen::VectorXd>& w,
                                     const Eigen::Ref<const Eigen::VectorXd>& c,
                                     const Eigen::Ref<const Eigen::MatrixXd>& A,
                                     const Eigen::Ref<const Eigen::VectorXd>& b,
                                     const Eigen::Ref<const Eigen::VectorXd>& lb,
                                     const Eigen::Ref<const Eigen::VectorXd>& ub,
                                     Eigen::VectorXd& xInout) {
  // Sizes and the invariants the caller must have validated.
  GAITAPP_DEMAND(w.size() == n_, sizeMsg("w", n_, w.size()));
  GAITAPP_DEMAND(c.size() == n_ || c.size() == 0, sizeMsg("c", n_, c.size()));
  GAITAPP_DEMAND(A.rows() == m_ && A.cols() == n_,
                 sizeMsg("A rows", m_, A.rows()) + "; " + sizeMsg("A cols", n_, A.cols()));
  GAITAPP_DEMAND(b.size() == m_, sizeMsg("b", m_, b.size()));
  GAITAPP_DEMAND(lb.size() == n_ && ub.size() == n_, sizeMsg("lb/ub", n_, lb.size()));
  GAITAPP_DEMAND(xInout.size() == n_, sizeMsg("x_inout", n_, xInout.size()));
  GAITAPP_DEMAND((w.array() > 0.0).all(), "BoxEqualityQp: weights must be > 0");
  GAITAPP_DEMAND((lb.array() <= ub.array()).all(), "BoxEqualityQp: needs lb <= ub");
  const Problem p{w, c, A, b, lb, ub, c.size() == n_};

  // Scale of the normal matrix over all actuators, for rank and penalty decisions.
  tm_.setZero();
  for (int i = 0; i < n_; ++i) {
    tm_ += A.col(i).cwiseAbs2() / w[i];
    colNorm_[i] = A.col(i).norm();
  }
  scaleM_ = tm_.maxCoeff() > 0.0 ? tm_.maxCoeff() : 1.0;

  // Phase A: Newton on the dual of A x = b from the warm start.
  if (!haveDual_) fitMultipliers(p, xInout);
  int iterations = 0;
  const Step a = runNewton(p, 0.0, opt_.maxIterations, iterations);
  QpStatus::Code code = QpStatus::Code::Converged;
  if (a != Step::Converged) {
    // Phase B: penalty continuation min f + rho/2 ||A x - b||^2, each stage polished to the
    // exact least-squares compromise of its pattern.
    lambda_.setZero();
    bool polished = false;
    double prevInvRho = 0.0;
    for (double tau : kPenaltyTaus) {
      const double invRho = tau * scaleM_;
      if (prevInvRho > 0.0) lambda_ *= prevInvRho / invRho;
      prevInvRho = invRho;
      runNewton(p, invRho, opt_.maxIterations, iterations);
      lambdaPen_ = lambda_;
      if ((polished = polishLeastSquares(p, iterations))) break;
      lambda_ = lambdaPen_;
    }
    if (!polished) evaluate(p, prevInvRho);
    tm_ = b;
    tm_.noalias() -= A * x_;
    const bool feasible =
        tm_.lpNorm<Eigen::Infinity>() <= opt_.feasibilityTolerance * residualScale(p);
    if (polished)
      code = feasible ? QpStatus::Code::Converged : QpStatus::Code::Infeasible;
    else
      code = a == Step::Unbounded && !feasible ? QpStatus::Code::Infeasible
                                                : QpStatus::Code::IterationLimit;
  }
  status_.iterations = iterations;
  finish(p, code);
  xInout = x_;
  return status_;
}

void BoxEqualityQp::finish(const Problem& p, QpStatus::Code code) {
  status_.code = code;
  status_.shortfall = p.b;
  status_.shortfall.noalias() -= p.A * x_;
  status_.equalityResidual = status_.shortfall.norm();
  if (code != QpStatus::Code::Infeasible) status_.shortfall.setZero();
  haveDual_ = code == QpStatus::Code::Converged;
}

}  // namespace gaitapp
