#include "core/io/table.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/common/error.h"
#include "core/common/version.h"
#include "core/io/atomic_file.h"
#include "core/io/output_folder.h"
#include "core/io/text_fields.h"

namespace gaitapp {

namespace {


std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Splits on any run of tabs and spaces.
std::vector<std::string> splitWhitespace(const std::string& line) {
  std::vector<std::string> out;
  size_t i = 0, n = line.size();
  while (i < n) {
    while (i < n && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    size_t b = i;
    while (i < n && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > b) out.push_back(line.substr(b, i - b));
  }
  return out;
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream is(text);
  std::string line;
  while (std::getline(is, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

std::string readWholeFile(const std::string& path) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw InputError(SourceLoc{path, 0, ""}, "cannot open file for reading: " + ec.message());
  if (std::filesystem::exists(st) && !std::filesystem::is_regular_file(st))
    throw InputError(SourceLoc{path, 0, ""}, "not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLoc{path, 0, ""}, "cannot open file for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Levenshtein distance, for "did you mean" lists.
int editDistance(const std::string& a, const std::string& b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      int sub = prev[j - 1] + (std::tolower(a[i - 1]) == std::tolower(b[j - 1]) ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

// Parses one numeric field [b, e) of a line; NaN, infinities and junk are located errors.
double parseField(const char* b, const char* e, const std::string& path, int line, const std::string& column) {
  double v = 0;
  if (!parseDouble(b, e, v)) {
    const std::string tok(b, e);
    throw InputError(SourceLoc{path, line, ""},
                     "not a number '" + tok + "' in column " + column + " at line " + std::to_string(line));
  }
  if (std::isnan(v)) {
    throw InputError(SourceLoc{path, line, ""},
                     "NaN in column " + column + " at line " + std::to_string(line));
  }
  if (std::isinf(v)) {
    throw InputError(SourceLoc{path, line, ""},
                     "infinite value in column " + column + " at line " + std::to_string(line));
  }
  return v;
}

// Sets labels from a label row, rejecting duplicates.
void setLabels(Table& t, const std::vector<std::string>& all, const std::string& path, int line) {
  if (all.empty()) throw InputError(SourceLoc{path, line, ""}, "empty column label row");
  t.firstLabel = all[0];
  t.labels.assign(all.begin() + 1, all.end());
  for (size_t i = 0; i < all.size(); ++i) {
    if (all[i].empty()) {
      throw InputError(SourceLoc{path, line, ""}, "empty column label in column " + std::to_string(i + 1));
    }
    for (size_t j = 0; j < i; ++j) {
      if (all[i] == all[j]) {
        throw InputError(SourceLoc{path, line, all[i]},
                         "duplicate column label '" + all[i] + "' (columns " + std::to_string(j + 1) +
                             " and " + std::to_string(i + 1) + ")");
      }
    }
  }
}

// The [begin, end) offsets of the fields of a line, split as splitWhitespace splits it.
void whitespaceFields(const std::string& line, std::vector<std::pair<size_t, size_t>>& out) {
  out.clear();
  size_t i = 0, n = line.size();
  while (i < n) {
    while (i < n && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    size_t b = i;
    while (i < n && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > b) out.emplace_back(b, i);
  }
}

// Parses data rows lines[first..] into the table, checking field counts and time order.
void parseRows(Table& t, const std::vector<std::string>& lines, size_t first, bool tabs,
               bool requireIncreasing, const std::string& path) {
  const size_t nfield = t.labels.size() + 1;
  std::vector<double> values;
  std::vector<int> rowLines;
  std::vector<std::pair<size_t, size_t>> spans;  // the fields in place (tab- or whitespace-separated)
  values.reserve(lines.size() > first ? (lines.size() - first) * nfield : 0);
  for (size_t i = first; i < lines.size(); ++i) {
    if (isBlank(lines[i])) continue;
    const int lineNo = static_cast<int>(i) + 1;
    if (tabs) {
      splitTabSpans(lines[i], spans);
    } else {
      whitespaceFields(lines[i], spans);
    }
    const size_t nf = spans.size();
    if (nf != nfield) {
      throw InputError(SourceLoc{path, lineNo, ""},
                       "row has " + std::to_string(nf) + " fields, expected " + std::to_string(nfield) +
                           " (one per column label)");
    }
    const char* text = lines[i].data();
    for (size_t c = 0; c < nfield; ++c) {
      const char* b = text + spans[c].first;
      const char* e = text + spans[c].second;
      values.push_back(parseField(b, e, path, lineNo, c == 0 ? t.firstLabel : t.labels[c - 1]));
    }
    // Time must increase strictly.
    if (requireIncreasing && !rowLines.empty()) {
      double prev = values[values.size() - 2 * nfield];
      double cur = values[values.size() - nfield];
      if (!(cur > prev)) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "%s %.17g at line %d does not increase (previous %.17g at line %d)",
                      t.firstLabel.c_str(), cur, lineNo, prev, rowLines.back());
        throw InputError(SourceLoc{path, lineNo, t.firstLabel}, buf);
      }
    }
    rowLines.push_back(lineNo);
  }
  // Move the flat buffer into time + data.
  const int nrow = static_cast<int>(rowLines.size());
  const int ncol = static_cast<int>(t.labels.size());
  t.time.resize(nrow);
  t.data.resize(nrow, ncol);
  for (int r = 0; r < nrow; ++r) {
    t.time[r] = values[r * nfield];
    for (int c = 0; c < ncol; ++c) t.data(r, c) = values[r * nfield + 1 + c];
  }
  t.lines = std::move(rowLines);
}

std::string baseName(const std::string& path) {
  return path.empty() ? std::string("table") : std::filesystem::path(path).filename().string();
}

std::string fmtG(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

bool Table::inDegrees() const {
  auto it = header.find("inDegrees");
  return it != header.end() && lower(trimBlanks(it->second)) == "yes";
}

int Table::findColumn(const std::string& label) const {
  for (size_t i = 0; i < labels.size(); ++i)
    if (labels[i] == label) return static_cast<int>(i);
  return -1;
}

int Table::columnIndex(const std::string& label) const {
  int i = findColumn(label);
  if (i >= 0) return i;
  // Collect close matches: small edit distance or containment.
  std::vector<std::pair<int, std::string>> close;
  for (const auto& l : labels) {
    int d = editDistance(label, l);
    bool contains = lower(l).find(lower(label)) != std::string::npos ||
                    lower(label).find(lower(l)) != std::string::npos;
    if (d <= std::max<int>(2, static_cast<int>(label.size()) / 3) || contains) close.push_back({d, l});
  }
  std::sort(close.begin(), close.end());
  std::string msg = "no column '" + label + "' in " + (source.empty() ? std::string("table") : source);
  if (!close.empty()) {
    msg += "; close matches:";
    for (size_t k = 0; k < close.size() && k < 5; ++k) msg += " " + close[k].second;
  } else {
    msg += " (" + std::to_string(labels.size()) + " columns)";
  }
  throw InputError(SourceLoc{source, 0, label}, msg);
}

Table parseStorage(const std::string& text, const std::string& path) {
  Table t;
  t.source = path;
  std::vector<std::string> lines = splitLines(text);
  // Header up to endheader.
  size_t end = lines.size();
  for (size_t i = 0; i < lines.size(); ++i) {
    if (trimBlanks(lines[i]) == "endheader") {
      end = i;
      break;
    }
  }
  if (trimBlanks(text).empty()) throw InputError(SourceLoc{path, 1, ""}, "the file is empty");
  if (end == lines.size()) {
    throw InputError(SourceLoc{path, 1, ""}, "missing 'endheader' line (none in its " + std::to_string(lines.size()) +
                                                 " lines; not an OpenSim .sto/.mot file?)");
  }
  for (size_t i = 0; i < end; ++i) {
    std::string l = trimBlanks(lines[i]);
    if (l.empty()) continue;
    size_t eq = l.find('=');
    if (eq != std::string::npos && l.find(' ') > eq) {
      t.header[trimBlanks(l.substr(0, eq))] = trimBlanks(l.substr(eq + 1));
    } else if (i == 0) {
      t.name = l;
    } else {
      t.comments.push_back(l);
    }
  }
  // Label row: first non-blank line after endheader.
  size_t li = end + 1;
  while (li < lines.size() && isBlank(lines[li])) ++li;
  if (li == lines.size()) throw InputError(SourceLoc{path, static_cast<int>(end) + 1, ""}, "no column labels after endheader");
  setLabels(t, splitWhitespace(lines[li]), path, static_cast<int>(li) + 1);
  t.labelLine = static_cast<int>(li) + 1;
  parseRows(t, lines, li + 1, false, true, path);
  return t;
}

Table readStorage(const std::string& path) { return parseStorage(readWholeFile(path), path); }

Table parseTsv(const std::string& text, const std::string& path, bool requireIncreasing) {
  Table t;
  t.source = path;
  std::vector<std::string> lines = splitLines(text);
  size_t i = 0;
  // Comment lines, then the header row.
  for (; i < lines.size(); ++i) {
    std::string l = trimBlanks(lines[i]);
    if (l.empty()) continue;
    if (l[0] == '#') {
      t.comments.push_back(trimBlanks(l.substr(1)));
      continue;
    }
    break;
  }
  if (i == lines.size())
    throw InputError(SourceLoc{path, std::max<int>(1, static_cast<int>(lines.size())), ""},
                     lines.empty() ? "the file is empty" : "no header row (only comments or blank lines)");
  setLabels(t, splitTabs(lines[i]), path, static_cast<int>(i) + 1);
  t.labelLine = static_cast<int>(i) + 1;
  parseRows(t, lines, i + 1, true, requireIncreasing, path);
  return t;
}

Table readTsv(const std::string& path, bool requireIncreasing) {
  return parseTsv(readWholeFile(path), path, requireIncreasing);
}

std::string formatDouble(double value) {
  char buf[40];
  char* end = buf;
  for (int prec = 15; prec <= 17; ++prec) {
    end = formatG(buf, value, prec);
    double back = 0;
    if (parseDouble(std::string(buf, end), back) && back == value) break;
  }
  return std::string(buf, end);
}

void requireRows(const Table& table, int minRows, const std::string& what) {
  if (table.nrow() >= minRows) return;
  throw InputError(SourceLoc{table.source, table.labelLine, ""},
                   what + " file has " + std::to_string(table.nrow()) + " data row" + (table.nrow() == 1 ? "" : "s") +
                       " after its column labels; at least " + std::to_string(minRows) + " needed");
}

void requireTimeSeries(const Table& table, int minRows, const std::string& what) {
  if (lower(table.firstLabel) != "time")
    throw InputError(SourceLoc{table.source, table.labelLine, table.firstLabel},
                     what + " file: the first column must be 'time', got '" + table.firstLabel + "'");
  requireRows(table, minRows, what);
}

void requireFiniteTable(const Table& table, const std::string& path) {
  GAITAPP_DEMAND(table.data.rows() == table.nrow() && table.data.cols() == table.ncol(),
                 "table data shape does not match time and labels");
  for (int r = 0; r < table.nrow(); ++r) {
    const double key = std::isfinite(table.time[r]) ? table.time[r] : 0.0;
    if (!std::isfinite(table.time[r]))
      throw NumericalError("writing " + committedPath(path), key, "column " + table.firstLabel,
                           "row " + std::to_string(r + 1) + " is " + formatDouble(table.time[r]) +
                               "; the file is not written");
    for (int c = 0; c < table.ncol(); ++c)
      if (!std::isfinite(table.data(r, c)))
        throw NumericalError("writing " + committedPath(path), key, "column " + table.labels[c],
                             formatDouble(table.data(r, c)) + " at " + table.firstLabel + " " + formatDouble(key) +
                                 " (row " + std::to_string(r + 1) + "); the file is not written");
  }
}

namespace {

// The content of an OpenSim storage file.
void putStorage(const Table& table, const std::string& path, std::ostream& os) {
  // Header in OpenSim version=1 form.
  os << (table.name.empty() ? baseName(path) : table.name) << "\n";
  os << "version=1\n";
  os << "nRows=" << table.nrow() << "\n";
  os << "nColumns=" << table.ncol() + 1 << "\n";
  os << "inDegrees=" << (table.inDegrees() ? "yes" : "no") << "\n";
  os << "gaitapp_version=" << version() << " (git " << gitRevision() << ")\n";  // which gaitapp wrote it
  for (const auto& kv : table.header) {
    if (kv.first == "version" || kv.first == "nRows" || kv.first == "nColumns" || kv.first == "inDegrees" ||
        kv.first == "gaitapp_version")
      continue;
    os << kv.first << "=" << kv.second << "\n";
  }
  for (const auto& c : table.comments) os << c << "\n";
  os << "endheader\n";
  os << table.firstLabel;
  for (const auto& l : table.labels) os << "\t" << l;
  os << "\n";
  // Rows with 17 significant digits: formatG (std::to_chars) writes what printf's %.17g
  // writes (the standard defines it so; checked on 3e6 doubles), several times faster, one
  // write per row.
  std::string row;
  char buf[40];
  for (int r = 0; r < table.nrow(); ++r) {
    row.assign(buf, formatG(buf, table.time[r], 17));
    for (int c = 0; c < table.ncol(); ++c) {
      row += '\t';
      row.append(buf, formatG(buf, table.data(r, c), 17));
    }
    row += '\n';
    os.write(row.data(), static_cast<std::streamsize>(row.size()));
  }
}

}  // namespace

void writeStorage(const Table& table, const std::string& path) {
  requireFiniteTable(table, path);
  writeFileAtomically(path, [&](std::ostream& os) { putStorage(table, path, os); });
}

void writeStorage(const Table& table, const std::string& path, AtomicFileSet& files) {
  requireFiniteTable(table, path);
  files.write(path, [&](std::ostream& os) { putStorage(table, path, os); });
}

void writeTsv(const Table& table, const std::string& path) {
  requireFiniteTable(table, path);
  writeFileAtomically(path, [&](std::ostream& os) {
    for (const auto& c : table.comments) os << "# " << c << "\n";
    os << table.firstLabel;
    for (const auto& l : table.labels) os << "\t" << l;
    os << "\n";
    for (int r = 0; r < table.nrow(); ++r) {
      os << formatDouble(table.time[r]);
      for (int c = 0; c < table.ncol(); ++c) os << "\t" << formatDouble(table.data(r, c));
      os << "\n";
    }
  });
}

void requireTimeRange(const Table& table, double t0, double t1, const std::string& what) {
  const double eps = 1e-9;
  bool ok = table.nrow() > 0 && t0 >= table.time[0] - eps && t1 <= table.time[table.nrow() - 1] + eps;
  if (ok) return;
  std::string range = table.nrow() > 0 ? fmtG(table.time[0]) + "\u2013" + fmtG(table.time[table.nrow() - 1]) + " s"
                                       : std::string("(no rows)");
  throw InputError(SourceLoc{table.source, 0, ""}, what + " " + fmtG(t0) + "\u2013" + fmtG(t1) +
                                                       " s is not covered by " + baseName(table.source) + " " +
                                                       range);
}

namespace {
// Interval index k with time[k] <= t < time[k+1], clamped to [0, nrow-2].
int findInterval(const Eigen::VectorXd& time, double t) {
  const int n = static_cast<int>(time.size());
  auto it = std::upper_bound(time.data(), time.data() + n, t);
  int k = static_cast<int>(it - time.data()) - 1;
  return std::clamp(k, 0, n - 2);
}
}  // namespace

void interpolateLinear(const Table& table, double t, Eigen::Ref<Eigen::VectorXd> out) {
  GAITAPP_DEMAND(out.size() == table.ncol(), "output size must equal ncol");
  GAITAPP_DEMAND(table.nrow() >= 1, "interpolating an empty table");
  if (table.ncol() == 0) return;  // only a time column: nothing to interpolate
  if (table.nrow() == 1) {
    out = table.data.row(0).transpose();
    return;
  }
  t = std::clamp(t, table.time[0], table.time[table.nrow() - 1]);
  int k = findInterval(table.time, t);
  double s = (t - table.time[k]) / (table.time[k + 1] - table.time[k]);
  out = ((1.0 - s) * table.data.row(k) + s * table.data.row(k + 1)).transpose();
}

Eigen::MatrixXd naturalCubicSecondDerivs(const Table& table) {
  const int n = table.nrow(), nc = table.ncol();
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, nc);
  if (n < 3 || nc == 0) return m;
  // Tridiagonal system for interior second derivatives (Thomas algorithm), M0 = Mn-1 = 0.
  Eigen::VectorXd diag(n), upper(n);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, nc);
  for (int i = 1; i < n - 1; ++i) {
    double h0 = table.time[i] - table.time[i - 1], h1 = table.time[i + 1] - table.time[i];
    diag[i] = 2.0 * (h0 + h1);
    upper[i] = h1;
    rhs.row(i) = 6.0 * ((table.data.row(i + 1) - table.data.row(i)) / h1 - (table.data.row(i) - table.data.row(i - 1)) / h0);
    if (i > 1) {
      double w = h0 / diag[i - 1];
      diag[i] -= w * upper[i - 1];
      rhs.row(i) -= w * rhs.row(i - 1);
    }
  }
  for (int i = n - 2; i >= 1; --i) {
    Eigen::RowVectorXd r = rhs.row(i);
    if (i < n - 2) r -= upper[i] * m.row(i + 1);
    m.row(i) = r / diag[i];
  }
  return m;
}

void interpolateCubic(const Table& table, const Eigen::MatrixXd& m, double t, Eigen::Ref<Eigen::VectorXd> out) {
  GAITAPP_DEMAND(out.size() == table.ncol(), "output size must equal ncol");
  if (table.nrow() < 3 || table.ncol() == 0) {
    interpolateLinear(table, t, out);
    return;
  }
  t = std::clamp(t, table.time[0], table.time[table.nrow() - 1]);
  int k = findInterval(table.time, t);
  double h = table.time[k + 1] - table.time[k];
  double a = (table.time[k + 1] - t) / h, b = (t - table.time[k]) / h;
  out = (a * table.data.row(k) + b * table.data.row(k + 1) +
         ((a * a * a - a) * m.row(k) + (b * b * b - b) * m.row(k + 1)) * (h * h / 6.0))
            .transpose();
}

Table resampleTable(const Table& table, const Eigen::VectorXd& times, Interp method) {
  Table out = table;
  out.lines.clear();
  out.time = times;
  out.data.resize(times.size(), table.ncol());
  Eigen::MatrixXd m;
  if (method == Interp::NaturalCubic) m = naturalCubicSecondDerivs(table);
  Eigen::VectorXd row(table.ncol());
  for (int r = 0; r < times.size(); ++r) {
    if (method == Interp::Linear) interpolateLinear(table, times[r], row);
    else interpolateCubic(table, m, times[r], row);
    out.data.row(r) = row.transpose();
  }
  return out;
}

}  // namespace gaitapp
