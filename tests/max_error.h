#pragma once
// One NaN-aware way to compare: the largest error over many samples, where it was, and
// whether any sample was NaN or infinite. `std::max(worst, x)` and `if (x > worst)` both
// ignore a NaN x, so a regression that returns NaN for some samples would pass them; here a
// non-finite sample, or no sample at all, makes every comparison fail and says where.
#include <cmath>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>

#include <Eigen/Core>
#include <gtest/gtest.h>
#include "tests/max_error.h"

namespace gaitapp::test {

class MaxError {
 public:
  /// Adds |err|. `where` (a string, or a callable returning one, called only when this
  /// sample becomes the one reported) names the sample.
  void add(double err) { addWith(err, [] { return std::string(); }); }
  void add(double err, std::string_view where) {
    addWith(err, [&] { return std::string(where); });
  }
  template <class F, class = decltype(std::declval<F&>()())>
  void add(double err, F&& where) { addWith(err, where); }

  /// The largest |error|; NaN when a sample was non-finite or there was none, so that
  /// EXPECT_LE(e.value(), tol) fails then too.
  double value() const { return (count_ == 0 || nonFinite_) ? std::nan("") : max_; }
  bool finite() const { return count_ > 0 && !nonFinite_; }
  long count() const { return count_; }
  /// The sample reported: the first non-finite one, else the largest.
  const std::string& where() const { return where_; }

  /// Success when there were samples, all finite, the largest <= tol.
  ::testing::AssertionResult within(double tol) const {
    if (count_ == 0) return ::testing::AssertionFailure() << "no samples were compared";
    if (nonFinite_)
      return ::testing::AssertionFailure() << "non-finite error (" << firstBad_ << ") at " << label();
    if (!(max_ <= tol))
      return ::testing::AssertionFailure() << "max error " << max_ << " > " << tol << " at " << label()
                                           << " (" << count_ << " samples)";
    return ::testing::AssertionSuccess() << "max error " << max_ << " at " << label();
  }

  friend std::ostream& operator<<(std::ostream& os, const MaxError& e) {
    if (e.count_ == 0) return os << "(no samples)";
    if (e.nonFinite_) return os << "non-finite (" << e.firstBad_ << ") at " << e.label();
    return os << e.max_ << " at " << e.label() << " (" << e.count_ << " samples)";
  }

 private:
  template <class F>
  void addWith(double err, F&& where) {
    ++count_;
    if (nonFinite_) return;
    if (!std::isfinite(err)) {
      nonFinite_ = true;
      firstBad_ = err;
      where_ = where();
      return;
    }
    const double a = std::abs(err);
    if (count_ == 1 || a > max_) {
      max_ = a;
      where_ = where();
    }
  }
  std::string label() const { return where_.empty() ? std::string("(unnamed sample)") : where_; }

  double max_ = 0;
  double firstBad_ = 0;
  bool nonFinite_ = false;
  long count_ = 0;
  std::string where_;
};

/// max |m(i, j)|, or NaN when any entry is NaN or infinite (Eigen's maxCoeff and lpNorm may
/// skip a NaN), so that EXPECT_LE(maxAbs(a - b), tol) fails on it.
template <class Derived>
double maxAbs(const Eigen::DenseBase<Derived>& m) {
  const auto e = m.derived().eval();
  if (!e.allFinite()) return std::nan("");
  return e.size() == 0 ? 0.0 : static_cast<double>(e.cwiseAbs().maxCoeff());
}

}  // namespace gaitapp::test
