#include "core/so/qp_solver.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "max_error.h"
#include "test_support.h"

namespace gaitapp {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Qp {
  VectorXd w, c, b, lb, ub;
  MatrixXd A;
};

// Static-optimization-like problem: nmus muscles (activation in [0,1], each spanning 1-3
// neighbouring coordinates, moment arm x max force 2..180 N m) plus one reserve per
// coordinate; b = A x0 for a random admissible x0, so it is feasible.
Qp soLike(unsigned seed, int m, int nmus, unsigned xSeed = 0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = nmus + m;
  Qp q;
  q.A = MatrixXd::Zero(m, n);
  q.w = VectorXd::Ones(n);
  q.c = VectorXd();
  q.lb = VectorXd::Zero(n);
  q.ub = VectorXd::Ones(n);
  for (int i = 0; i < nmus; ++i) {
    const int j0 = static_cast<int>(u(rng) * m), span = 1 + static_cast<int>(u(rng) * 3);
    for (int j = j0; j < std::min(m, j0 + span); ++j)
      q.A(j, i) = (u(rng) < 0.5 ? -1 : 1) * (2.0 + 178.0 * u(rng));
  }
  for (int j = 0; j < m; ++j) {
    q.A(j, nmus + j) = 10.0;  // reserve, optimal force 10 N m
    q.lb[nmus + j] = j % 3 == 0 ? -kInf : -100.0;
    q.ub[nmus + j] = j % 3 == 0 ? kInf : 100.0;
  }
  if (xSeed) rng.seed(xSeed);
  VectorXd x0(n);
  for (int i = 0; i < n; ++i) x0[i] = i < nmus ? 0.5 * u(rng) : 2.0 * (u(rng) - 0.5);
  q.b = q.A * x0;
  return q;
}

// Dense random problem with a linear term, mixed/infinite/fixed bounds; feasible by design.
Qp randomQp(unsigned seed, int n, int m) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Qp q;
  q.A = MatrixXd::NullaryExpr(m, n, [&] { return u(rng); });
  q.w = VectorXd::NullaryExpr(n, [&] { return 1.25 + 0.75 * u(rng); });
  q.c = VectorXd::NullaryExpr(n, [&] { return u(rng); });
  q.lb.resize(n);
  q.ub.resize(n);
  VectorXd x0(n);
  for (int i = 0; i < n; ++i) {
    q.lb[i] = i % 7 == 3 ? -kInf : -0.2 + 0.2 * u(rng);
    q.ub[i] = i % 11 == 5 ? kInf : 0.4 + 0.3 * u(rng);
    if (i % 13 == 7) q.ub[i] = q.lb[i] = 0.1 * u(rng);  // fixed
    const double lo = std::max(q.lb[i], -1.0), hi = std::min(q.ub[i], 1.0);
    x0[i] = lo + (hi - lo) * 0.5 * (1.0 + u(rng));
  }
  q.b = q.A * x0;
  return q;
}

struct KktErrors {
  double feasibility = 0, stationarity = 0, bounds = 0;
};

// Independent KKT check of (x, lambda): g = W x + c - A'lambda must vanish inside the box,
// be >= 0 at lb and <= 0 at ub (then the bound multipliers are complementary by construction).
KktErrors kkt(const Qp& q, const VectorXd& x, const VectorXd& lambda) {
  KktErrors e;
  e.feasibility = test::maxAbs(q.A * x - q.b);
  VectorXd g = q.w.cwiseProduct(x) - q.A.transpose() * lambda;
  if (q.c.size()) g += q.c;
  // NaN-aware maxima: a NaN x or lambda makes the errors NaN, which every EXPECT_LE fails.
  test::MaxError bounds, stationarity;
  for (int i = 0; i < x.size(); ++i) {
    bounds.add(std::max({0.0, q.lb[i] - x[i], x[i] - q.ub[i]}));
    if (!std::isfinite(x[i])) bounds.add(x[i]);
    double s = std::abs(g[i]);
    if (q.lb[i] == q.ub[i]) s = 0;
    else if (x[i] == q.lb[i]) s = std::max(0.0, -g[i]);
    else if (x[i] == q.ub[i]) s = std::max(0.0, g[i]);
    if (!std::isfinite(g[i])) s = g[i];
    stationarity.add(s / (1.0 + test::maxAbs(lambda)));
  }
  e.bounds = bounds.value();
  e.stationarity = stationarity.value();
  return e;
}

const QpStatus& solve(BoxEqualityQp& s, const Qp& q, VectorXd& x) {
  return s.solve(q.w, q.c, q.A, q.b, q.lb, q.ub, x);
}

double objective(const Qp& q, const VectorXd& x) {
  return 0.5 * x.dot(q.w.cwiseProduct(x)) + (q.c.size() ? q.c.dot(x) : 0.0);
}

// Brute force over all 3^n patterns (lb / free / ub) for tiny n. For each pattern the free
// part solves min f s.t. A_F x_F = P(b - A_B x_B) (projection onto range A_F); among the
// in-bounds candidates keep the smallest residual, then the smallest objective.
VectorXd bruteForce(const Qp& q) {
  const int n = static_cast<int>(q.w.size()), m = static_cast<int>(q.b.size());
  int total = 1;
  for (int i = 0; i < n; ++i) total *= 3;
  VectorXd best;
  double bestRes = kInf, bestObj = kInf;
  for (int code = 0; code < total; ++code) {
    VectorXd x(n);
    std::vector<int> fr;
    bool ok = true;
    for (int i = 0, c = code; i < n; ++i, c /= 3) {
      const int s = c % 3;
      if (s == 1 && q.lb[i] < q.ub[i]) fr.push_back(i), x[i] = 0;
      else if (s == 1) ok = false;  // a fixed variable is never free: skip duplicate
      else x[i] = s == 0 ? q.lb[i] : q.ub[i];
      if (!std::isfinite(x[i])) ok = false;
    }
    if (!ok) continue;
    const int nf = static_cast<int>(fr.size());
    // Substitute x_F = W^-1/2 y - W^-1 c: min |y|^2 s.t. A_F W^-1/2 y = rhs + A_F W^-1 c.
    VectorXd rhs = q.b - q.A * x;
    MatrixXd As(m, nf);
    for (int k = 0; k < nf; ++k) {
      const int i = fr[k];
      As.col(k) = q.A.col(i) / std::sqrt(q.w[i]);
      if (q.c.size()) rhs += q.A.col(i) * q.c[i] / q.w[i];
    }
    if (nf > 0) {
      VectorXd y = As.completeOrthogonalDecomposition().solve(rhs);
      for (int k = 0; k < nf; ++k) {
        const int i = fr[k];
        x[i] = y[k] / std::sqrt(q.w[i]) - (q.c.size() ? q.c[i] / q.w[i] : 0.0);
        if (x[i] < q.lb[i] - 1e-12 || x[i] > q.ub[i] + 1e-12) ok = false;
      }
    }
    if (!ok) continue;
    const double res = (q.A * x - q.b).norm(), obj = objective(q, x);
    if (res < bestRes - 1e-9 || (res < bestRes + 1e-9 && obj < bestObj)) {
      bestRes = std::min(res, bestRes);
      bestObj = obj;
      best = x;
    }
  }
  return best;
}

TEST(BoxEqualityQp, RandomProblemsSatisfyKkt) {
  KktErrors worst;
  int maxIt = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    const int n = 20 + static_cast<int>(seed % 5) * 20, m = 5 + static_cast<int>(seed % 4) * 5;
    const Qp q = randomQp(seed, n, m);
    BoxEqualityQp s(n, m);
    VectorXd x = VectorXd::Zero(n);
    const QpStatus& st = solve(s, q, x);
    ASSERT_TRUE(st.converged()) << "seed " << seed << " code " << static_cast<int>(st.code);
    const KktErrors e = kkt(q, x, s.multipliers());
    EXPECT_LE(e.feasibility, 1e-9) << "seed " << seed;
    EXPECT_LE(e.stationarity, 1e-9) << "seed " << seed;
    EXPECT_LE(e.bounds, 0.0) << "seed " << seed;
    worst.feasibility = std::max(worst.feasibility, e.feasibility);
    worst.stationarity = std::max(worst.stationarity, e.stationarity);
    maxIt = std::max(maxIt, st.iterations);
  }
  std::printf("[qp] 40 random QPs: max |Ax-b| %.2e, max stationarity %.2e, max iterations %d\n",
              worst.feasibility, worst.stationarity, maxIt);
}

TEST(BoxEqualityQp, SoLikeProblemsSatisfyKkt) {
  KktErrors worst;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const Qp q = soLike(seed, 23, 75);
    BoxEqualityQp s(98, 23);
    VectorXd x = VectorXd::Zero(98);
    ASSERT_TRUE(solve(s, q, x).converged()) << "seed " << seed;
    const KktErrors e = kkt(q, x, s.multipliers());
    EXPECT_LE(e.feasibility, 1e-9 * (1 + test::maxAbs(q.b))) << "seed " << seed;
    EXPECT_LE(e.stationarity, 1e-9) << "seed " << seed;
    worst.feasibility = std::max(worst.feasibility, e.feasibility);
    worst.stationarity = std::max(worst.stationarity, e.stationarity);
  }
  std::printf("[qp] 20 SO-like QPs (n=98, m=23): max |Ax-b| %.2e N m, max stationarity %.2e\n",
              worst.feasibility, worst.stationarity);
}

TEST(BoxEqualityQp, MatchesBruteForceOnTinyProblems) {
  double worst = 0;
  for (unsigned seed = 1; seed <= 30; ++seed) {
    const Qp q = randomQp(100 + seed, 7, 1 + static_cast<int>(seed % 3));
    BoxEqualityQp s(7, static_cast<int>(q.b.size()));
    VectorXd x = VectorXd::Zero(7);
    ASSERT_TRUE(solve(s, q, x).converged()) << "seed " << seed;
    const VectorXd ref = bruteForce(q);
    ASSERT_EQ(ref.size(), 7);
    EXPECT_LE(test::maxAbs(x - ref), 1e-9) << "seed " << seed;
    worst = std::max(worst, test::maxAbs(x - ref));
  }
  std::printf("[qp] 30 tiny QPs vs brute force over active sets: max |x - x_ref| %.2e\n", worst);
}

// Three coordinates with private actuators plus one coordinate that nothing spans.
Qp shortOfStrength() {
  Qp q;
  q.A = MatrixXd::Zero(4, 8);
  q.A(0, 0) = 5, q.A(0, 1) = -3, q.A(0, 2) = 4;
  q.A(1, 3) = q.A(1, 4) = q.A(1, 5) = 10;  // capacity 30 N m
  q.A(2, 6) = 2, q.A(2, 7) = -2;
  q.w = VectorXd::Ones(8);
  q.lb = VectorXd::Zero(8);
  q.ub = VectorXd::Ones(8);
  q.b = Eigen::Vector4d(2.0, 42.3, -1.0, 0.0);
  return q;
}

TEST(BoxEqualityQp, InfeasibleReportsShortfallOnTheRightRow) {
  const Qp q = shortOfStrength();
  BoxEqualityQp s(8, 4);
  VectorXd x = VectorXd::Zero(8);
  const QpStatus& st = solve(s, q, x);
  ASSERT_EQ(st.code, QpStatus::Code::Infeasible);
  EXPECT_NEAR(st.shortfall[1], 12.3, 1e-9);
  EXPECT_NEAR(st.shortfall[0], 0.0, 1e-9);
  EXPECT_NEAR(st.shortfall[2], 0.0, 1e-9);
  EXPECT_NEAR(st.equalityResidual, 12.3, 1e-9);
  // Among least-squares compromises, the minimum-norm one on the feasible rows.
  EXPECT_LE(test::maxAbs(x - bruteForce(q)), 1e-9);
}

TEST(BoxEqualityQp, UnspannedCoordinateIsInfeasible) {
  Qp q = shortOfStrength();
  q.b = Eigen::Vector4d(2.0, 20.0, -1.0, 7.5);
  BoxEqualityQp s(8, 4);
  VectorXd x = VectorXd::Zero(8);
  const QpStatus& st = solve(s, q, x);
  ASSERT_EQ(st.code, QpStatus::Code::Infeasible);
  EXPECT_NEAR(st.shortfall[3], 7.5, 1e-12);
  EXPECT_NEAR(test::maxAbs(st.shortfall.head(3)), 0.0, 1e-9);
  EXPECT_LE(test::maxAbs(x - bruteForce(q)), 1e-9);
  // The same zero row with b = 0 is fine: rank-deficient but consistent.
  q.b[3] = 0.0;
  EXPECT_TRUE(solve(s, q, x).converged());
  EXPECT_LE(kkt(q, x, s.multipliers()).feasibility, 1e-12);
}

TEST(BoxEqualityQp, InfeasibleTinyMatchesBruteForceShortfall) {
  double worst = 0;
  int checked = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    Qp q = randomQp(300 + seed, 7, 2 + static_cast<int>(seed % 2));
    q.c.resize(0);
    q.lb = q.lb.cwiseMax(-0.3);  // finite box
    q.ub = q.ub.cwiseMin(0.8);
    q.b *= 4.0;  // beyond what the box allows
    BoxEqualityQp s(7, static_cast<int>(q.b.size()));
    VectorXd x = VectorXd::Zero(7);
    const QpStatus& st = solve(s, q, x);
    const VectorXd ref = bruteForce(q);
    const VectorXd refShort = q.b - q.A * ref;
    if (refShort.norm() < 1e-9) continue;  // happened to stay feasible
    ASSERT_EQ(st.code, QpStatus::Code::Infeasible) << "seed " << seed;
    EXPECT_LE(test::maxAbs(st.shortfall - refShort), 1e-9) << "seed " << seed;
    EXPECT_LE(test::maxAbs(x - ref), 1e-8) << "seed " << seed;
    worst = std::max(worst, test::maxAbs(st.shortfall - refShort));
    ++checked;
  }
  EXPECT_GE(checked, 15);
  std::printf("[qp] %d infeasible tiny QPs: max shortfall error vs brute force %.2e\n", checked,
              worst);
}

// Optimality of x for min ||A x - b||^2 over the box, from r = b - A x alone: A'r must
// vanish on interior components, be <= 0 at lb and >= 0 at ub. Returns the worst violation
// relative to ||a_i|| ||r||.
double leastSquaresKkt(const Qp& q, const VectorXd& x) {
  const VectorXd r = q.b - q.A * x;
  const VectorXd g = q.A.transpose() * r;
  test::MaxError worst;
  for (int i = 0; i < x.size(); ++i) {
    double e = std::abs(g[i]);
    if (q.lb[i] == q.ub[i]) e = 0;
    else if (x[i] == q.lb[i]) e = std::max(0.0, g[i]);
    else if (x[i] == q.ub[i]) e = std::max(0.0, -g[i]);
    if (!std::isfinite(g[i])) e = g[i];
    worst.add(e / (1e-300 + q.A.col(i).norm() * r.norm()));
  }
  return worst.value();  // NaN when any component was non-finite
}

TEST(BoxEqualityQp, InfeasibleSoLikeIsLeastSquaresOptimal) {
  double worst = 0;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    Qp q = soLike(seed, 23, 75);
    q.lb.tail(23).setConstant(-1.0);  // weak reserves
    q.ub.tail(23).setConstant(1.0);
    const int row = static_cast<int>(seed) % 23;
    q.b[row] += (seed % 2 ? 1 : -1) * 5000.0;  // far beyond the strength of the model
    BoxEqualityQp s(98, 23);
    VectorXd x = VectorXd::Zero(98);
    const QpStatus& st = solve(s, q, x);
    ASSERT_EQ(st.code, QpStatus::Code::Infeasible) << "seed " << seed;
    const double e = leastSquaresKkt(q, x);
    EXPECT_LE(e, 1e-9) << "seed " << seed;
    EXPECT_NEAR(st.equalityResidual, (q.b - q.A * x).norm(), 1e-9);
    // The short row carries the largest shortfall, of the sign of the request.
    Eigen::Index big;
    st.shortfall.cwiseAbs().maxCoeff(&big);
    EXPECT_EQ(big, row) << "seed " << seed;
    EXPECT_GT(st.shortfall[row] * (seed % 2 ? 1 : -1), 0.0);
    worst = std::max(worst, e);
  }
  std::printf("[qp] infeasible SO-like: max least-squares KKT violation %.2e\n", worst);
}

TEST(BoxEqualityQp, MixedProblemsStress) {
  // Random sizes and kinds, some scaled beyond the box, some with a zero or duplicated row.
  int infeasible = 0;
  double worstKkt = 0, worstLs = 0;
  for (unsigned seed = 1; seed <= 300; ++seed) {
    std::mt19937 rng(seed * 7919);
    int n = 3 + static_cast<int>(rng() % 120);
    const int m = 1 + static_cast<int>(rng() % std::min(n, 30));
    Qp q = seed % 2 ? randomQp(seed, n, m) : soLike(seed, m, std::max(1, n - m));
    n = static_cast<int>(q.w.size());
    if (seed % 5 == 0) q.b *= 3.0 + static_cast<double>(rng() % 10);
    if (seed % 7 == 0) q.A.row(rng() % m).setZero();
    if (seed % 11 == 0 && m > 1) q.A.row(0) = q.A.row(m - 1), q.b[0] = q.b[m - 1];
    BoxEqualityQp s(n, m);
    VectorXd x = VectorXd::Zero(n);
    const QpStatus& st = solve(s, q, x);
    ASSERT_NE(st.code, QpStatus::Code::IterationLimit) << "seed " << seed;
    if (st.code == QpStatus::Code::Infeasible) {
      ++infeasible;
      const double e = leastSquaresKkt(q, x);
      EXPECT_LE(e, 1e-9) << "seed " << seed;
      worstLs = std::max(worstLs, e);
      continue;
    }
    const KktErrors e = kkt(q, x, s.multipliers());
    const double rel = e.feasibility / (1 + test::maxAbs(q.b));
    EXPECT_LE(rel, 1e-9) << "seed " << seed;
    EXPECT_LE(e.stationarity, 1e-9) << "seed " << seed;
    worstKkt = std::max({worstKkt, rel, e.stationarity});
  }
  EXPECT_GT(infeasible, 20);
  std::printf("[qp] 300 mixed problems (%d infeasible): max KKT %.2e, max LS KKT %.2e\n",
              infeasible, worstKkt, worstLs);
}

TEST(BoxEqualityQp, IterationLimitKeepsBoundsAndReportsResidual) {
  QpOptions opt;
  opt.maxIterations = 1;
  const Qp q = soLike(5, 23, 75);
  BoxEqualityQp s(98, 23, opt);
  VectorXd x = VectorXd::Zero(98);
  const QpStatus& st = solve(s, q, x);
  ASSERT_EQ(st.code, QpStatus::Code::IterationLimit);
  EXPECT_LE(st.iterations, 1 + 3 * 1 + 3 * 2);  // phase A, 3 penalty stages, 3 polishes
  EXPECT_TRUE(((x - q.lb).array() >= 0).all() && ((q.ub - x).array() >= 0).all());
  EXPECT_NEAR(st.equalityResidual, (q.A * x - q.b).norm(), 1e-9);
  EXPECT_GT(st.equalityResidual, 1e-6);
  EXPECT_EQ(test::maxAbs(st.shortfall), 0.0);
}

TEST(BoxEqualityQp, SeedsMultipliersFromXWithoutWarmState) {
  const Qp a = soLike(42, 23, 75, 1), b = soLike(42, 23, 75, 3);
  BoxEqualityQp s(98, 23);
  VectorXd xa = VectorXd::Zero(98);
  ASSERT_TRUE(solve(s, a, xa).converged());
  VectorXd x0 = VectorXd::Zero(98), xs = xa;
  BoxEqualityQp fresh(98, 23), seeded(98, 23);
  const int itCold = solve(fresh, b, x0).iterations;
  const int itSeeded = solve(seeded, b, xs).iterations;
  ASSERT_TRUE(fresh.status().converged() && seeded.status().converged());
  EXPECT_LE(test::maxAbs(x0 - xs), 1e-9);
  // Seeding from the neighbouring frame's x helps (or at least does not hurt).
  EXPECT_LE(itSeeded, itCold);
  std::printf("[qp] seeded from x: %d iterations, from zero: %d\n", itSeeded, itCold);
}

TEST(BoxEqualityQp, DegenerateDuplicateColumnsAndFixedBounds) {
  Qp q = randomQp(7, 7, 2);
  q.A.col(4) = q.A.col(1);  // duplicate actuator
  q.w[4] = q.w[1];
  q.c[4] = q.c[1];
  q.lb[4] = q.lb[1];
  q.ub[4] = q.ub[1];
  q.lb[2] = q.ub[2] = 0.05;  // fixed
  q.A.row(1) = q.A.row(0);   // duplicate coordinate, consistent b
  q.b[1] = q.b[0];
  BoxEqualityQp s(7, 2);
  VectorXd x = VectorXd::Zero(7);
  ASSERT_TRUE(solve(s, q, x).converged());
  EXPECT_EQ(x[2], 0.05);
  EXPECT_NEAR(x[4], x[1], 1e-12);
  EXPECT_LE(test::maxAbs(x - bruteForce(q)), 1e-9);
  const KktErrors e = kkt(q, x, s.multipliers());
  EXPECT_LE(e.feasibility, 1e-12);
  EXPECT_LE(e.stationarity, 1e-12);
}

TEST(BoxEqualityQp, WeakActiveBoundIsNotCycled) {
  // min x0^2 + x1^2 s.t. x0 + x1 = 0, x >= 0: the solution sits on both bounds with zero
  // multipliers (fully degenerate).
  Qp q;
  q.A = MatrixXd::Ones(1, 2);
  q.w = VectorXd::Ones(2);
  q.lb = VectorXd::Zero(2);
  q.ub = VectorXd::Ones(2);
  q.b = VectorXd::Zero(1);
  BoxEqualityQp s(2, 1);
  VectorXd x = VectorXd::Constant(2, 0.3);
  const QpStatus& st = solve(s, q, x);
  ASSERT_TRUE(st.converged());
  EXPECT_EQ(test::maxAbs(x), 0.0);
  EXPECT_LE(st.iterations, 3);
}

// A gait-like sequence: b(t) moves smoothly.
std::vector<Qp> frames(int count) {
  std::vector<Qp> out;
  const Qp base = soLike(42, 23, 75, 1), alt = soLike(42, 23, 75, 2);
  for (int k = 0; k < count; ++k) {
    // A convex combination of two feasible right-hand sides stays feasible.
    Qp q = base;
    const double s = 0.5 + 0.5 * std::sin(0.1 * k);
    q.b = s * base.b + (1 - s) * alt.b;
    out.push_back(q);
  }
  return out;
}

TEST(BoxEqualityQp, WarmStartMatchesColdInFewerIterations) {
  const std::vector<Qp> seq = frames(40);
  BoxEqualityQp warm(98, 23), cold(98, 23);
  VectorXd xw = VectorXd::Zero(98), xc(98);
  int itWarm = 0, itCold = 0;
  test::MaxError worst;
  for (const Qp& q : seq) {
    itWarm += solve(warm, q, xw).iterations;
    ASSERT_TRUE(warm.status().converged());
    xc.setZero();
    cold.resetWarmStart();
    itCold += solve(cold, q, xc).iterations;
    ASSERT_TRUE(cold.status().converged());
    worst.add(test::maxAbs(xw - xc));
  }
  EXPECT_TRUE(worst.within(1e-9));
  EXPECT_LT(itWarm, itCold);
  std::printf("[qp] 40 frames: iterations warm %d, cold %d; max |x_warm - x_cold| %.2e\n",
              itWarm, itCold, worst.value());
}

TEST(BoxEqualityQp, SolveDoesNotAllocate) {
  GAITAPP_REQUIRE_ALLOCATION_COUNTER();
  const std::vector<Qp> seq = frames(5);
  BoxEqualityQp s(98, 23);
  VectorXd x = VectorXd::Zero(98);
  const Qp bad = shortOfStrength();
  BoxEqualityQp sb(8, 4);
  VectorXd xb = VectorXd::Zero(8);
  test::startCountingAllocations();
  for (const Qp& q : seq) solve(s, q, x);  // cold then warm
  s.resetWarmStart();
  solve(s, seq[0], x);
  solve(sb, bad, xb);  // infeasible path
  EXPECT_EQ(test::stopCountingAllocations(), 0);
  EXPECT_TRUE(s.status().converged());
  EXPECT_EQ(sb.status().code, QpStatus::Code::Infeasible);
  // The counter does see allocations.
  test::startCountingAllocations();
  { VectorXd v(1000); v.setZero(); }
  EXPECT_GT(test::stopCountingAllocations(), 0);
}

TEST(BoxEqualityQp, PrintsTimings) {
  // Timings are printed, not asserted (the machine is shared).
  using Clock = std::chrono::steady_clock;
  const std::vector<Qp> seq = frames(200);
  BoxEqualityQp s(98, 23);
  VectorXd x = VectorXd::Zero(98);
  solve(s, seq[0], x);
  // Best of 5 passes over the frames (the machine is shared, so take the least disturbed).
  double warmUs = kInf, coldUs = kInf;
  int it = 0, itWarm = 0;
  for (int pass = 0; pass < 5; ++pass) {
    auto t0 = Clock::now();
    itWarm = 0;
    for (const Qp& q : seq) itWarm += solve(s, q, x).iterations;
    warmUs = std::min(warmUs, std::chrono::duration<double, std::micro>(Clock::now() - t0).count() /
                                  seq.size());
    t0 = Clock::now();
    it = 0;
    for (const Qp& q : seq) {
      s.resetWarmStart();
      x.setZero();
      it += solve(s, q, x).iterations;
    }
    coldUs = std::min(coldUs, std::chrono::duration<double, std::micro>(Clock::now() - t0).count() /
                                  seq.size());
  }
  // An infeasible SO-like frame: one coordinate asks for 50x what was feasible.
  Qp bad = seq[0];
  bad.ub.tail(23).setConstant(1.0);
  bad.lb.tail(23).setConstant(-1.0);
  bad.b[5] *= 50.0;
  double badUs = kInf;
  int itBad = 0;
  for (int pass = 0; pass < 5; ++pass) {
    const auto t0 = Clock::now();
    for (int k = 0; k < 4; ++k) {
      s.resetWarmStart();
      x.setZero();
      itBad = solve(s, bad, x).iterations;
    }
    badUs = std::min(badUs, std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / 4);
  }
  EXPECT_EQ(s.status().code, QpStatus::Code::Infeasible);
  std::printf("[qp] n=98 m=23: warm %.1f us/solve (%.2f iterations), cold %.1f us/solve (%.2f "
              "iterations), infeasible cold %.1f us/solve (%.1f iterations)\n",
              warmUs, static_cast<double>(itWarm) / seq.size(), coldUs,
              static_cast<double>(it) / seq.size(), badUs, static_cast<double>(itBad));
  SUCCEED();
}

}  // namespace
}  // namespace gaitapp
