#pragma once
// The figure of a gait's curves over one cycle beside a measured walk's (docs/results.md,
// issue 17 criterion 7; `gaitapp compare --figure`): one panel per coordinate, the gait solid,
// the measured walk dashed, over 0-100 % of the cycle (report style, core/report/plots.h).
#include <string>

#include "core/io/table.h"

namespace gaitapp {

/// `curves`: first column percent of the cycle, then pairs of columns "gait:<coordinate>" and
/// "reference:<coordinate>" (deg). Writes pngPath and the same figure as .svg beside it.
/// Throws InputError when the table has no such pair.
void writeCycleCurvesPlot(const Table& curves, const std::string& gaitLabel, const std::string& referenceLabel,
                          const std::string& pngPath);

}  // namespace gaitapp
