#pragma once
// Motion-capture marker trajectories: the .trc format (OpenSim's TRCFileAdapter layout).
#include <string>
#include <vector>

#include <Eigen/Core>

namespace gaitapp {

/// Marker positions in metres (the file's Units converted), NaN where a marker is missing.
struct MarkerTrajectories {
  std::string source;               // file it was read from
  std::vector<std::string> names;   // nmarker, file order
  Eigen::VectorXd time;             // nframe, s
  Eigen::MatrixXd xyz;              // nframe x 3 nmarker: x, y, z of marker k in columns 3k..3k+2
  std::vector<int> lines;           // nframe: 1-based file line of each row
  double dataRate = 0;              // DataRate of the header, Hz
  std::string units;                // Units of the file (mm, cm, m)

  int nframe() const { return static_cast<int>(time.size()); }
  int nmarker() const { return static_cast<int>(names.size()); }
  /// Index of a marker by name or -1.
  int markerIndex(const std::string& name) const;
  /// Row whose time is nearest t (the earlier on a tie), as OpenSim's getNearestRowIndexForTime.
  int nearestRow(double t) const;
};

/// Reads a .trc: "PathFileType" line, the DataRate/CameraRate/NumFrames/NumMarkers/Units/...
/// key and value lines, "Frame# Time name..." and "X1 Y1 Z1 ..." label lines, then rows of
/// frame, time and 3 values per marker (all three empty: missing). Throws InputError with
/// file:line for a missing or wrong header line, a marker count that differs from NumMarkers,
/// a row of the wrong length, a non-number, unknown units or time that does not increase.
MarkerTrajectories readTrc(const std::string& path);
/// Parses .trc text already in memory (`path` names it in errors).
MarkerTrajectories parseTrc(const std::string& text, const std::string& path);

}  // namespace gaitapp
