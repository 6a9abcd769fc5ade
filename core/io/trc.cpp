#include "core/io/trc.h"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "core/common/error.h"
#include "core/io/text_fields.h"
#include "core/io/xml_util.h"

namespace gaitapp {

namespace {

// Tab-separated fields, each trimmed, without trailing empty ones.
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out = splitTabs(line);
  while (!out.empty() && out.back().empty()) out.pop_back();
  return out;
}

std::vector<std::string> nonEmpty(const std::vector<std::string>& v) {
  std::vector<std::string> out;
  for (const auto& s : v)
    if (!s.empty()) out.push_back(s);
  return out;
}

double number(const std::string& tok, const std::string& path, int line, const std::string& what) {
  double v = 0;
  if (!parseDouble(tok, v) || !std::isfinite(v))
    throw InputError(SourceLoc{path, line, what}, "not a finite number '" + tok + "'");
  return v;
}

}  // namespace

int MarkerTrajectories::markerIndex(const std::string& name) const {
  for (int i = 0; i < nmarker(); ++i)
    if (names[i] == name) return i;
  return -1;
}

int MarkerTrajectories::nearestRow(double t) const {
  int best = 0;
  for (int r = 1; r < nframe(); ++r)
    if (std::abs(time[r] - t) < std::abs(time[best] - t)) best = r;
  return best;
}

MarkerTrajectories parseTrc(const std::string& text, const std::string& path) {
  std::vector<std::string> lines;
  {
    std::istringstream is(text);
    std::string l;
    while (std::getline(is, l)) {
      if (!l.empty() && l.back() == '\r') l.pop_back();
      lines.push_back(l);
    }
  }
  auto at = [&](int i, const char* what) -> const std::string& {
    if (i >= static_cast<int>(lines.size()))
      throw InputError(SourceLoc{path, i + 1, what}, std::string("file ends before the ") + what + " line");
    return lines[i];
  };
  MarkerTrajectories m;
  m.source = path;
  std::vector<std::string> first = nonEmpty(fields(at(0, "PathFileType")));
  if (first.empty() || first[0].rfind("PathFileType", 0) != 0)
    throw InputError(SourceLoc{path, 1, "PathFileType"}, "not a .trc file (the first line must start with PathFileType)");
  std::vector<std::string> keys = nonEmpty(fields(at(1, "header keys")));
  std::vector<std::string> values = nonEmpty(fields(at(2, "header values")));
  if (keys.size() != values.size())
    throw InputError(SourceLoc{path, 3, "header values"}, std::to_string(keys.size()) + " header keys on line 2 but " +
                                                               std::to_string(values.size()) + " values");
  int numMarkers = -1;
  for (size_t i = 0; i < keys.size(); ++i) {
    if (keys[i] == "NumMarkers") numMarkers = static_cast<int>(number(values[i], path, 3, "NumMarkers"));
    if (keys[i] == "DataRate") m.dataRate = number(values[i], path, 3, "DataRate");
    if (keys[i] == "Units") m.units = values[i];
  }
  if (numMarkers < 0) throw InputError(SourceLoc{path, 2, "NumMarkers"}, "the header has no NumMarkers");
  double scale = 1;
  if (m.units == "mm") scale = 1e-3;
  else if (m.units == "cm") scale = 1e-2;
  else if (m.units == "m" || m.units.empty()) scale = 1;
  else throw InputError(SourceLoc{path, 3, "Units"}, "unknown units '" + m.units + "' (expected mm, cm or m)");

  std::vector<std::string> labels = nonEmpty(fields(at(3, "Frame# Time")));
  if (labels.size() < 2 || labels[0] != "Frame#" || labels[1] != "Time")
    throw InputError(SourceLoc{path, 4, "Frame#"}, "the label line must start with Frame# and Time");
  m.names.assign(labels.begin() + 2, labels.end());
  if (m.nmarker() != numMarkers)
    throw InputError(SourceLoc{path, 4, "NumMarkers"}, "NumMarkers is " + std::to_string(numMarkers) + " but " +
                                                           std::to_string(m.nmarker()) + " marker names follow");
  for (int i = 0; i < m.nmarker(); ++i)
    for (int j = 0; j < i; ++j)
      if (m.names[i] == m.names[j]) throw InputError(SourceLoc{path, 4, m.names[i]}, "duplicate marker name");
  std::vector<std::string> xyz = nonEmpty(fields(at(4, "X1 Y1 Z1")));
  if (static_cast<int>(xyz.size()) != 3 * numMarkers)
    throw InputError(SourceLoc{path, 5, "X1"}, "expected " + std::to_string(3 * numMarkers) +
                                                   " coordinate labels (X1 Y1 Z1 ...), got " + std::to_string(xyz.size()));

  std::vector<std::vector<double>> rows;
  std::vector<double> times;
  std::vector<std::pair<size_t, size_t>> spans;
  size_t i = 5;
  while (i < lines.size() && isBlank(lines[i])) ++i;  // blank lines before the data
  const size_t expected = 2 + 3 * static_cast<size_t>(numMarkers);
  for (; i < lines.size(); ++i) {
    const int ln = static_cast<int>(i) + 1;
    const std::string& line = lines[i];
    if (isBlank(line)) break;  // a blank line ends the data, as in OpenSim
    // The fields in place (fields() without the copies): trailing empty ones dropped.
    splitTabSpans(line, spans);
    while (!spans.empty() && spans.back().first == spans.back().second) spans.pop_back();
    if (spans.size() > expected || spans.size() < 2)
      throw InputError(SourceLoc{path, ln, ""}, "expected " + std::to_string(expected) + " fields, got " + std::to_string(spans.size()));
    spans.resize(expected, {0, 0});  // trailing empty fields: missing markers
    auto empty = [&](size_t k) { return spans[k].first == spans[k].second; };
    auto value = [&](size_t k, const std::string& what) {
      double v = 0;
      const char* b = line.data() + spans[k].first;
      if (parseDouble(b, line.data() + spans[k].second, v) && std::isfinite(v)) return v;
      return number(line.substr(spans[k].first, spans[k].second - spans[k].first), path, ln, what);  // its error
    };
    const double t = value(1, "Time");
    if (!times.empty() && !(t > times.back()))
      throw InputError(SourceLoc{path, ln, "Time"}, "time does not increase");
    std::vector<double> r(3 * numMarkers, std::numeric_limits<double>::quiet_NaN());
    for (int k = 0; k < numMarkers; ++k) {
      const size_t c = 2 + 3 * static_cast<size_t>(k);
      if (empty(c) && empty(c + 1) && empty(c + 2)) continue;
      for (int d = 0; d < 3; ++d) {
        if (empty(c + d))
          throw InputError(SourceLoc{path, ln, m.names[k]}, "marker has some but not all of x, y, z");
        r[3 * k + d] = scale * value(c + d, m.names[k]);
      }
    }
    rows.push_back(std::move(r));
    times.push_back(t);
    m.lines.push_back(ln);
  }
  if (rows.empty()) throw InputError(SourceLoc{path, static_cast<int>(i) + 1, ""}, "no data rows");
  m.time = Eigen::Map<Eigen::VectorXd>(times.data(), times.size());
  m.xyz.resize(rows.size(), 3 * numMarkers);
  for (size_t r = 0; r < rows.size(); ++r)
    for (int c = 0; c < 3 * numMarkers; ++c) m.xyz(r, c) = rows[r][c];
  return m;
}

MarkerTrajectories readTrc(const std::string& path) { return parseTrc(xml::readFile(path), path); }

}  // namespace gaitapp
