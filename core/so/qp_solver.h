#pragma once
// Dense box- and equality-constrained QP with a diagonal Hessian, the per-frame problem of
// static optimization (docs/static_optimization.md, "The QP solver"):
//
//   minimize   1/2 sum_i w_i x_i^2 + c'x      (w_i > 0)
//   subject to A x = b,  lb <= x <= ub.
//
// (The minimizer of sum w_i x_i^2 is the same as of 1/2 sum w_i x_i^2 when c = 0.)
// Solved by a semismooth Newton method on the dual of the equality constraints; when no x in
// the box satisfies A x = b it returns the x that minimizes ||A x - b|| within the box (and,
// among those, the objective) and reports the per-row shortfall b - A x.
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace gaitapp {

/// Outcome of BoxEqualityQp::solve.
struct QpStatus {
  enum class Code {
    Converged,       // KKT conditions hold, A x = b to tolerance
    Infeasible,      // no x in the box has A x = b; x is the least-squares compromise
    IterationLimit,  // iteration cap reached; x is within bounds but A x = b is not met
  };
  Code code = Code::IterationLimit;
  int iterations = 0;             // Newton iterations (all phases) + least-squares polish steps
  double equalityResidual = 0.0;  // ||A x - b||_2 at the returned x, units of b
  Eigen::VectorXd shortfall;      // (m) b - A x per equality row when Infeasible, else 0; units of b

  bool converged() const { return code == Code::Converged; }
};

/// Solver settings. The feasibility tolerance is relative to the size of the terms of A x - b,
/// 1 + ||b||_inf + max_j sum_i |A_ji x_i|.
struct QpOptions {
  int maxIterations = 100;  // Newton iterations per phase (twice that for the polish steps)
  double feasibilityTolerance = 1e-12;  // ||A x - b||_inf <= tol * scale means feasible
  double rankTolerance = 1e-12;         // pivots below tol * max pivot count as zero
};

/// Workspace for one problem size: everything solve() needs is allocated here once.
/// Keeps the dual multipliers of the last solve as the warm start of the next one (the
/// multipliers determine the active set), so successive frames usually take 1-3 iterations.
class BoxEqualityQp {
 public:
  /// n actuators (unknowns), m equality rows (driven coordinates).
  explicit BoxEqualityQp(int n, int m, QpOptions options = {});

  /// Solves the QP. w, lb, ub: (n); c: (n) or empty (no linear term); A: (m x n); b: (m).
  /// Bounds may be +-infinity; lb == ub fixes a variable. xInout: (n) on return the
  /// solution, always within bounds. On entry it seeds the multipliers when there is no
  /// warm start from a previous solve (first call, after resetWarmStart() or after an
  /// infeasible frame). Inputs must be finite (the caller reports NaNs with frame context).
  /// No heap allocation.
  const QpStatus& solve(const Eigen::Ref<const Eigen::VectorXd>& w,
                        const Eigen::Ref<const Eigen::VectorXd>& c,
                        const Eigen::Ref<const Eigen::MatrixXd>& A,
                        const Eigen::Ref<const Eigen::VectorXd>& b,
                        const Eigen::Ref<const Eigen::VectorXd>& lb,
                        const Eigen::Ref<const Eigen::VectorXd>& ub, Eigen::VectorXd& xInout);

  /// Forget the multipliers of the previous solve (next solve starts from xInout).
  void resetWarmStart() { haveDual_ = false; }

  /// Multipliers lambda of A x = b at the last solution: w.*x + c - A'lambda is the bound
  /// multiplier (>= 0 at lb, <= 0 at ub, 0 strictly inside). For an infeasible problem
  /// these belong to the second stage (A x = A x_ls).
  const Eigen::VectorXd& multipliers() const { return lambda_; }
  const QpStatus& status() const { return status_; }
  int n() const { return n_; }
  int m() const { return m_; }

 private:
  struct Problem;  // the inputs of one solve, as references
  enum class Step { Converged, Moved, Unbounded, Stalled, Limit };

  void fitMultipliers(const Problem& p, const Eigen::VectorXd& x);
  void evaluate(const Problem& p, double invRho);
  void buildNormalMatrix(const Problem& p, double shift);
  int factorPivoted();
  void solveBasic(const Eigen::VectorXd& rhs, Eigen::VectorXd& out, Eigen::VectorXd& nullDir);
  bool lineSearch(const Problem& p, double invRho, double& tOut);
  Step newtonStep(const Problem& p, double invRho);
  double residualScale(const Problem& p);
  Step runNewton(const Problem& p, double invRho, int maxIter, int& iterations);
  bool solvePattern(const Problem& p);
  int patternViolations(const Problem& p);
  bool polishLeastSquares(const Problem& p, int& iterations);
  void finish(const Problem& p, QpStatus::Code code);

  int n_, m_;
  QpOptions opt_;
  bool haveDual_ = false;
  double scaleM_ = 1.0;  // max_j sum_i A_ji^2 / w_i, for regularization (units of b^2/obj)

  Eigen::VectorXd lambda_;  // (m) multipliers of A x = b
  Eigen::VectorXd lambdaPen_;  // (m) multipliers of the last penalty stage
  Eigen::VectorXd r_;       // (m) dual gradient b - A x - invRho lambda
  Eigen::VectorXd d_;       // (m) search direction in lambda
  Eigen::VectorXd nu_;      // (m) direction in the null space of the normal matrix
  Eigen::VectorXd tm_;      // (m) scratch
  Eigen::VectorXd tm2_;     // (m) scratch
  Eigen::VectorXd z_;       // (n) unclipped primal W^-1 (A'lambda - c)
  Eigen::VectorXd x_;       // (n) clipped primal
  Eigen::VectorXd q_;       // (n) A'd
  Eigen::VectorXd tn_;      // (n) scratch
  Eigen::VectorXd xc_;      // (n) current point of the least-squares polish
  Eigen::VectorXd colNorm_;  // (n) ||A.col(i)||_2, units of b
  Eigen::VectorXd viol_;    // (n) relative optimality violation in the polish
  Eigen::VectorXd rdiag_;   // (m) diagonal of R in the polish's QR
  Eigen::VectorXd beta_;    // (m) Householder coefficients of the polish's QR
  std::vector<char> state_;  // (n) -1 at lb, 0 free, +1 at ub, 2 fixed (lb == ub)
  std::vector<char> newState_;  // (n) repaired pattern in the polish
  Eigen::MatrixXd G_;       // (m x n) scaled free columns A_F W_F^-1/2
  Eigen::MatrixXd M_;       // (m x m) normal matrix A_F W_F^-1 A_F' (+ shift)
  Eigen::MatrixXd L_;       // (m x m) pivoted Cholesky factor of M_ (full storage)
  Eigen::MatrixXd QB_;      // (n x m) Householder QR of (A_F W_F^-1/2)' in the polish
  std::vector<int> perm_;   // (m) pivot order: row k of L_ is row perm_[k] of M_
  int rank_ = 0;
  std::vector<std::pair<double, double>> events_;        // (2n) line-search breakpoints
  QpStatus status_;
};

}  // namespace gaitapp
