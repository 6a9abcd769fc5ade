#pragma once
// The figure of a strength sweep: the resulting gait's trunk lateral tilt range, frontal
// angular momentum peak-to-peak and weakened muscles' force integral against k, one curve per
// combination of the other axes (report style, core/report/plots.h).
#include <string>

namespace gaitapp {

/// Reads sweepTsv (written by SweepBook) and, when it has a `k` column and at least two
/// rows with status ok, writes pngPath (and the same figure as .svg beside it). Returns
/// false (writing nothing) otherwise. Trunk panel: the healthy limit 6 deg as a dashed line.
bool writeStrengthPlot(const std::string& sweepTsv, const std::string& pngPath);

/// The robustness figure (core/sweep/feasibility_thresholds.h): per group a bar from k = 0 up
/// to the strength below which no feasible gait was found (a full-height grey bar: none
/// feasible), and each study's k as a dot (green feasible, red infeasible, black failed).
/// Writes pngPath and the .svg beside it; false (nothing written) without a k, status and
/// feasibility column or any row.
bool writeThresholdPlot(const std::string& sweepTsv, const std::string& pngPath);

}  // namespace gaitapp
