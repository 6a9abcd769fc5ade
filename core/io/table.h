#pragma once
// A time-indexed numeric table: the in-memory form of OpenSim .sto/.mot files and of the
// project's TSV files (docs/io.md). Column 0 of the file (time, pose_id, ...) is kept
// apart in `time`; the remaining columns are `data`.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>

namespace gaitapp {

class AtomicFileSet;  // core/io/atomic_file.h

/// A table of samples. nrow = time.size(), ncol = labels.size().
struct Table {
  std::string name;                           // first header line of a .sto (e.g. "Coordinates")
  std::string source;                         // file it was read from ("" if built in memory)
  std::string firstLabel = "time";            // label of the first (independent) column
  std::vector<std::string> labels;            // ncol data column labels (first column excluded)
  Eigen::VectorXd time;                       // nrow values of the first column (s for time)
  Eigen::MatrixXd data;                       // nrow x ncol samples
  std::map<std::string, std::string> header;  // key=value header lines (inDegrees, version, ...)
  std::vector<std::string> comments;          // free header lines (.sto) or '#' lines (TSV)
  std::vector<int> lines;                     // nrow 1-based file line of each row (empty if none)
  int labelLine = 0;                          // 1-based file line of the column label row (0: in memory)

  int nrow() const { return static_cast<int>(time.size()); }
  int ncol() const { return static_cast<int>(labels.size()); }
  /// True when header "inDegrees" is "yes" (case-insensitive).
  bool inDegrees() const;
  /// Index of the data column `label`; throws InputError naming the file and close matches.
  int columnIndex(const std::string& label) const;
  /// Index of `label` or -1.
  int findColumn(const std::string& label) const;
  /// Column `label` as a vector (nrow).
  Eigen::VectorXd column(const std::string& label) const { return data.col(columnIndex(label)); }
};

/// Reads an OpenSim storage (.sto or .mot): header lines up to "endheader" (key=value
/// lines go to `header`, others to `comments`; the first line is the name), then a label
/// row and numeric rows separated by tabs or spaces. Throws InputError with file:line
/// and column for: missing endheader, wrong field count, non-number, NaN, duplicate label,
/// non-increasing time.
Table readStorage(const std::string& path);

/// Reads the project's TSV layout: '#' comment lines, one tab-separated header row, then
/// tab-separated numeric rows. The first column need not increase (pose_id may repeat);
/// pass requireIncreasing = true for time series.
Table readTsv(const std::string& path, bool requireIncreasing = false);

/// Parses storage text already in memory (used by readStorage; `path` names it in errors).
Table parseStorage(const std::string& text, const std::string& path);
/// Parses TSV text already in memory.
Table parseTsv(const std::string& text, const std::string& path, bool requireIncreasing);

/// Throws InputError at the label row of a file read as a time series unless its first column
/// is labelled "time" (any case) and it has at least minRows data rows; `what` names the
/// file's role ("coordinates", "--forces"). User input must not reach the interpolation with
/// no rows (an internal check) or a pose_id column where times are meant.
void requireTimeSeries(const Table& table, int minRows, const std::string& what);
/// The same for a table of any first column (poses, states): at least minRows data rows.
void requireRows(const Table& table, int minRows, const std::string& what);

/// Throws NumericalError("writing <file>", row key, "column <label>", ...) unless every value
/// of the table is finite: no output file holds a NaN or an infinity (docs/errors.md).
void requireFiniteTable(const Table& table, const std::string& path);

/// Writes an OpenSim version=1 storage (name, version, nRows, nColumns, inDegrees,
/// comments, endheader, labels) with 17 significant digits, atomically. Refuses a table
/// with a non-finite value (requireFiniteTable) before the file is created.
void writeStorage(const Table& table, const std::string& path);
/// The same as one file of a run's set: renamed into place by files.commit() (atomic_file.h).
void writeStorage(const Table& table, const std::string& path, AtomicFileSet& files);
/// Writes a TSV ('#' comments, header row, rows) with shortest round-trip doubles, atomically;
/// refuses non-finite values as writeStorage does.
void writeTsv(const Table& table, const std::string& path);

/// Formats a double as the shortest decimal string that reads back to the same value.
std::string formatDouble(double value);

/// Throws InputError unless [t0, t1] lies within the table's time range, e.g.
/// "motion 0.5–1.9 s is not covered by grf.mot 0.6–1.8 s". `what` names the request.
void requireTimeRange(const Table& table, double t0, double t1, const std::string& what);

/// How to interpolate between rows.
enum class Interp { Linear, NaturalCubic };

/// Interpolates every column at time t (clamped to the table's range), writing ncol values
/// into `out`. Natural cubic needs the second derivatives from naturalCubicSecondDerivs.
void interpolateLinear(const Table& table, double t, Eigen::Ref<Eigen::VectorXd> out);

/// Second derivatives (nrow x ncol) of the natural cubic spline through each column.
Eigen::MatrixXd naturalCubicSecondDerivs(const Table& table);

/// Natural cubic spline value of every column at t (clamped), given naturalCubicSecondDerivs.
void interpolateCubic(const Table& table, const Eigen::MatrixXd& secondDerivs, double t,
                      Eigen::Ref<Eigen::VectorXd> out);

/// A table sampled at the given times with the chosen interpolation (row lines cleared).
Table resampleTable(const Table& table, const Eigen::VectorXd& times, Interp method);

}  // namespace gaitapp
