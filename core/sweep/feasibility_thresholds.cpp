#include "core/sweep/feasibility_thresholds.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "core/io/text_fields.h"

namespace gaitapp {

std::vector<FeasibilityThreshold> feasibilityThresholds(const std::string& text) {
  std::vector<FeasibilityThreshold> out;
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) return out;
  const std::vector<std::string> header = splitTabs(line);
  auto col = [&](const char* name) {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  };
  const int kCol = col("k"), statusCol = col("status"), feasCol = col("feasibility");
  if (kCol < 0 || statusCol < 0 || feasCol < 0) return out;
  while (std::getline(in, line)) {
    const std::vector<std::string> c = splitTabs(line);
    if (c.size() != header.size()) continue;
    // The group: the other axes (between id and status, except k).
    std::string key;
    for (int i = 1; i < statusCol; ++i)
      if (i != kCol) key += (key.empty() ? "" : " ") + c[i];
    auto it = std::find_if(out.begin(), out.end(), [&](const FeasibilityThreshold& t) { return t.group == key; });
    if (it == out.end()) it = out.insert(out.end(), FeasibilityThreshold{key});
    const double k = std::atof(c[kCol].c_str());
    if (c[statusCol] != "ok") {
      ++it->failed;
      it->studies.emplace_back(k, -1);
    } else if (c[feasCol] == "feasible") {
      it->threshold = it->feasible ? std::min(it->threshold, k) : k;
      ++it->feasible;
      it->studies.emplace_back(k, 1);
    } else {
      ++it->infeasible;
      it->studies.emplace_back(k, 0);
    }
  }
  for (FeasibilityThreshold& t : out) std::sort(t.studies.rbegin(), t.studies.rend());
  return out;
}

std::string thresholdsTsv(const std::vector<FeasibilityThreshold>& thresholds) {
  std::string s = "group\tthreshold_k\tfeasible\tinfeasible\tfailed\n";
  for (const FeasibilityThreshold& t : thresholds) {
    char k[32] = "none", b[160];
    if (t.feasible) std::snprintf(k, sizeof k, "%g", t.threshold);
    std::snprintf(b, sizeof b, "\t%s\t%d\t%d\t%d\n", k, t.feasible, t.infeasible, t.failed);
    s += (t.group.empty() ? "-" : t.group) + b;
  }
  return s;
}

}  // namespace gaitapp
