#pragma once
// Whole-study benchmark: the GMED study through the gaitapp command (bench/study_bench.cpp).

namespace gaitapp {

/// Runs examples/gmed_weakness with 1 thread and with every core; prints wall times, goal
/// status and the speed-up.
void benchGmedStudy();

}  // namespace gaitapp
