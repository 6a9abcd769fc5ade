#include "core/gait/walk_comparison.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/common/error.h"
#include "core/common/properties.h"
#include "core/io/text_fields.h"

namespace gaitapp {

namespace {

constexpr double kDeg = 180.0 / M_PI;

// Time at fraction s of the cycle.
double cycleTime(const GaitEvents& e, double s) { return e.cycleStart + s * (e.cycleEnd - e.cycleStart); }

// A burst "a-b" in % (a <= b, both in [0, 100]).
std::pair<double, double> parseBurst(const std::string& text, const SourceLoc& loc) {
  const auto dash = text.find('-');
  if (dash == std::string::npos) throw InputError(loc, "EMG burst '" + text + "' is not FROM-TO (%)");
  const double a = parseDouble(trimBlanks(text.substr(0, dash)), loc), b = parseDouble(trimBlanks(text.substr(dash + 1)), loc);
  if (!(a >= 0 && b <= 100 && a <= b)) throw InputError(loc, "EMG burst '" + text + "' must satisfy 0 <= FROM <= TO <= 100");
  return {a, b};
}

}  // namespace

Eigen::MatrixXd normalizedCycle(const WalkRecord& r, const GaitEvents& e, const std::vector<std::string>& coordinates,
                                int n) {
  const WalkRecord u = unrollPeriodic(r, 3);
  Eigen::MatrixXd out(n, coordinates.size());
  for (size_t k = 0; k < coordinates.size(); ++k) {
    const int c = u.coordinateIndex(coordinates[k]);
    if (c < 0) throw InputError("cycle curves: the walk has no coordinate '" + coordinates[k] + "'");
    for (int i = 0; i < n; ++i)
      out(i, k) = interpolateAt(u.time, u.q, c, cycleTime(e, double(i) / (n - 1))) * (u.rotational[c] ? kDeg : 1.0);
  }
  return out;
}

double rmsDifference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return std::sqrt((a - b).squaredNorm() / static_cast<double>(a.size()));
}

double pearsonR(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const Eigen::ArrayXd da = a.array() - a.mean(), db = b.array() - b.mean();
  const double den = std::sqrt((da * da).sum() * (db * db).sum());
  return den > 0 ? (da * db).sum() / den : 0.0;
}

std::vector<EmgGroup> readEmgTiming(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(SourceLoc{path, 0, ""}, "cannot open the EMG timing table");
  std::vector<EmgGroup> out;
  std::string line;
  bool header = false;
  for (int ln = 1; std::getline(in, line); ++ln) {
    if (trimBlanks(line).empty() || trimBlanks(line)[0] == '#') continue;
    const std::vector<std::string> f = splitTabs(line);
    const SourceLoc loc{path, ln, f.empty() ? "" : trimBlanks(f[0])};
    if (!header) {
      if (f.size() < 3 || trimBlanks(f[0]) != "group" || trimBlanks(f[1]) != "muscles" || trimBlanks(f[2]) != "on_off")
        throw InputError(loc, "expected the header 'group<TAB>muscles<TAB>on_off'");
      header = true;
      continue;
    }
    if (f.size() != 3) throw InputError(loc, "expected 3 tab-separated fields, got " + std::to_string(f.size()));
    EmgGroup g;
    g.name = trimBlanks(f[0]);
    g.line = ln;
    std::istringstream ms(f[1]);
    for (std::string m; ms >> m;) g.muscles.push_back(m);
    if (g.muscles.empty()) throw InputError(loc, "group '" + g.name + "' names no muscle");
    std::istringstream bs(f[2]);
    for (std::string b; std::getline(bs, b, ';');)
      if (!trimBlanks(b).empty()) g.on.push_back(parseBurst(trimBlanks(b), loc));
    out.push_back(g);
  }
  if (out.empty()) throw InputError(SourceLoc{path, 0, ""}, "the EMG timing table has no group");
  return out;
}

double emgTimingAgreement(const WalkRecord& r, const GaitEvents& e, const EmgGroup& g, double onFraction) {
  if (r.activation.cols() != static_cast<Eigen::Index>(r.muscles.size()) || r.muscles.empty())
    throw InputError("EMG timing: the walk has no muscle activations");
  const WalkRecord u = unrollPeriodic(r, 3);
  std::vector<int> cols;
  for (const std::string& m : g.muscles) {
    const int c = u.muscleIndex(m);
    if (c < 0) throw InputError("EMG timing: group '" + g.name + "': the walk has no muscle '" + m + "'");
    cols.push_back(c);
  }
  constexpr int kBins = 100;
  Eigen::VectorXd a = Eigen::VectorXd::Zero(kBins);
  for (int i = 0; i < kBins; ++i) {
    const double t = cycleTime(e, (i + 0.5) / kBins);
    for (int c : cols) a[i] += interpolateAt(u.time, u.activation, c, t) / cols.size();
  }
  const double threshold = onFraction * a.maxCoeff();
  int agree = 0;
  for (int i = 0; i < kBins; ++i) {
    const double p = 100.0 * (i + 0.5) / kBins;
    bool perry = false;
    for (const auto& [lo, hi] : g.on) perry = perry || (p >= lo && p <= hi);
    agree += (a[i] > threshold) == perry;
  }
  return double(agree) / kBins;
}

WalkComparison compareWalks(const WalkRecord& walk, const WalkMetrics& m, const WalkRecord* reference,
                            const std::vector<EmgGroup>& emg) {
  WalkComparison c;
  if (reference) {
    c.hasReference = true;
    c.reference = measureWalk(*reference);
    const std::vector<std::string> names = {"hip_flexion_r", "knee_angle_r", "ankle_angle_r"};
    const Eigen::MatrixXd a = normalizedCycle(walk, m.events, names);
    const Eigen::MatrixXd b = normalizedCycle(*reference, c.reference.events, names);
    for (size_t k = 0; k < names.size(); ++k) {
      CurveComparison cc;
      cc.coordinate = names[k];
      cc.rms = rmsDifference(a.col(k), b.col(k));
      cc.r = pearsonR(a.col(k), b.col(k));
      cc.min = a.col(k).minCoeff(), cc.max = a.col(k).maxCoeff();
      cc.refMin = b.col(k).minCoeff(), cc.refMax = b.col(k).maxCoeff();
      c.curves.push_back(cc);
    }
    auto ratio = [](double x, double ref) { return ref > 0 ? x / ref : -1.0; };
    c.pelvisListRatio = ratio(m.pelvisListRange, c.reference.pelvisListRange);
    c.pelvisTiltRatio = ratio(m.pelvisTiltRange, c.reference.pelvisTiltRange);
    c.pelvisRotationRatio = ratio(m.pelvisRotationRange, c.reference.pelvisRotationRange);
    if (m.frontalAngularMomentumP2P >= 0) c.frontalAngularMomentumRatio = ratio(m.frontalAngularMomentumP2P, c.reference.frontalAngularMomentumP2P);
  }
  if (!emg.empty()) {
    double sum = 0;
    for (const EmgGroup& g : emg) {
      c.emgAgreement.emplace_back(g.name, emgTimingAgreement(walk, m.events, g));
      sum += c.emgAgreement.back().second;
    }
    c.emgAgreementMean = sum / emg.size();
  }
  return c;
}

}  // namespace gaitapp
