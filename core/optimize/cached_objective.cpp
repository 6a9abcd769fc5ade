#include "core/optimize/cached_objective.h"

#include <cmath>
#include <limits>
#include <utility>

namespace gaitapp {

namespace {
std::vector<double> keyOf(const Eigen::VectorXd& p) { return std::vector<double>(p.data(), p.data() + p.size()); }
}  // namespace

CachedObjective::CachedObjective(const CompositeObjective& objective, GaitEvaluator evaluator, WorkerPool& pool)
    : objective_(objective), evaluator_(std::move(evaluator)), pool_(pool) {}

std::vector<PointValue> CachedObjective::evaluate(const std::vector<Eigen::VectorXd>& points) {
  // The distinct points not yet cached, in first-seen order.
  std::vector<Eigen::VectorXd> todo;
  std::map<std::vector<double>, int> pending;
  for (const auto& p : points) {
    auto key = keyOf(p);
    if (!cache_.count(key) && !pending.count(key)) {
      pending[key] = static_cast<int>(todo.size());
      todo.push_back(p);
    }
  }
  // Evaluate them in parallel, each into its own slot; pipeline failures become values.
  std::vector<PointValue> values(todo.size());
  std::vector<GaitResult> results(todo.size());
  pool_.run(static_cast<int>(todo.size()), [&](int i, int worker) {
    PointValue& v = values[i];
    auto fail = [&](const std::exception& e, std::string cause) {
      v.failed = true;
      v.error = e.what();
      v.cause = std::move(cause);
      v.exception = std::current_exception();
      v.terms = Eigen::VectorXd::Zero(objective_.nterm());
    };
    try {
      results[i] = evaluator_(todo[i], worker);
      if (results[i].p.size() == 0) results[i].p = todo[i];
      v.objective = objective_.evaluate(results[i], v.terms);
    } catch (const InputError& e) {
      fail(e, "input");
    } catch (const NumericalError& e) {
      fail(e, e.stage() + ": " + e.quantity());
    }
  });
  // Record in point order (independent of which worker ran what).
  for (size_t i = 0; i < todo.size(); ++i) {
    ++evaluations_;
    if (values[i].failed) {
      ++failures_;
      FailureCause& c = causes_[values[i].cause];
      if (c.count++ == 0) c.first = values[i].error;
    } else {
      // Feasible first, then the lowest J (strict <: the first of equals in point order).
      const bool feasible = !feasible_ || feasible_(todo[i], results[i]);
      if (!hasBest_ || (feasible && !bestFeasible_) ||
          (feasible == bestFeasible_ && values[i].objective < bestObjective_)) {
        hasBest_ = true;
        bestFeasible_ = feasible;
        bestObjective_ = values[i].objective;
        best_ = std::move(results[i]);
      }
    }
    cache_.emplace(keyOf(todo[i]), std::move(values[i]));
  }
  std::vector<PointValue> out;
  out.reserve(points.size());
  for (const auto& p : points) {
    out.push_back(cache_.at(keyOf(p)));
    if (out.back().failed) out.back().objective = failureValue_;
  }
  return out;
}

Eigen::VectorXd finiteDifferenceGradient(CachedObjective& J, const Eigen::VectorXd& x, const Eigen::VectorXd& lower,
                                         const Eigen::VectorXd& upper, double relStep, bool central,
                                         int* failedPoints,
                                         const std::function<bool(const Eigen::VectorXd&)>& admissible) {
  const Eigen::Index n = x.size();
  Eigen::VectorXd g = Eigen::VectorXd::Zero(n);
  int failed = 0;
  const PointValue f0 = J.evaluate(x);
  auto shifted = [&](Eigen::Index i, double d) {
    Eigen::VectorXd p = x;
    p[i] = x[i] + d;
    return p;
  };
  auto fits = [&](Eigen::Index i, double d) { return x[i] + d >= lower[i] && x[i] + d <= upper[i]; };
  auto allowed = [&](Eigen::Index i, double d) { return !admissible || admissible(shifted(i, d)); };
  // Step per parameter; forward if it fits below the upper bound, else backward; the other
  // way if that one is not admissible and the other is; halved (up to 2^-20) while neither is
  // (e.g. at a bound, next to a constraint).
  Eigen::VectorXd h(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double range = upper[i] - lower[i];
    const double typical = std::isfinite(range) ? 0.1 * range : 1.0;
    const double step = relStep * std::max(std::abs(x[i]), typical);
    const double room = upper[i] - x[i], roomBelow = x[i] - lower[i];
    if (step <= room) h[i] = step;                  // forward
    else if (step <= roomBelow) h[i] = -step;       // backward, at the upper bound
    else h[i] = room >= roomBelow ? room : -roomBelow;  // range narrower than the step
    for (int k = 0; k <= 20 && h[i] != 0 && !allowed(i, h[i]); ++k) {
      if (fits(i, -h[i]) && allowed(i, -h[i])) h[i] = -h[i];
      else if (k < 20) h[i] *= 0.5;
    }
  }
  // First batch: one point per parameter (two for central differences, where both fit).
  std::vector<Eigen::VectorXd> pts;
  std::vector<Eigen::Index> plusAt(n, -1), minusAt(n, -1);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (h[i] == 0) continue;
    plusAt[i] = static_cast<Eigen::Index>(pts.size());
    pts.push_back(shifted(i, h[i]));
    if (central && fits(i, -h[i]) && allowed(i, -h[i])) {
      minusAt[i] = static_cast<Eigen::Index>(pts.size());
      pts.push_back(shifted(i, -h[i]));
    }
  }
  std::vector<PointValue> v = J.evaluate(pts);
  // Second batch: the other side of each failed one-sided step, where it fits.
  std::vector<Eigen::VectorXd> alt;
  std::vector<Eigen::Index> altAt(n, -1);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (plusAt[i] < 0) continue;
    const bool plusFailed = v[plusAt[i]].failed;
    failed += plusFailed + (minusAt[i] >= 0 && v[minusAt[i]].failed);
    if (plusFailed && minusAt[i] < 0 && fits(i, -h[i]) && allowed(i, -h[i])) {
      altAt[i] = static_cast<Eigen::Index>(alt.size());
      alt.push_back(shifted(i, -h[i]));
    }
  }
  std::vector<PointValue> va = J.evaluate(alt);
  // Differences from the points that succeeded; both sides failed: no information (0).
  for (Eigen::Index i = 0; i < n && !f0.failed; ++i) {
    if (plusAt[i] < 0) continue;
    const double xp = x[i] + h[i], xm = x[i] - h[i];
    const PointValue& p = v[plusAt[i]];
    const PointValue* m = minusAt[i] >= 0 ? &v[minusAt[i]] : (altAt[i] >= 0 ? &va[altAt[i]] : nullptr);
    if (altAt[i] >= 0) failed += m->failed;
    if (!p.failed && m && !m->failed && minusAt[i] >= 0) g[i] = (p.objective - m->objective) / (xp - xm);
    else if (!p.failed) g[i] = (p.objective - f0.objective) / (xp - x[i]);
    else if (m && !m->failed) g[i] = (f0.objective - m->objective) / (x[i] - xm);
  }
  if (failedPoints) *failedPoints = failed;
  return g;
}

}  // namespace gaitapp
