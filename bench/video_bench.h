#pragma once
#include <string>
// Benchmark of the report video (issue 7): render, encode and both at 1280x720 on the real
// report layout (bench/video_bench.cpp).

namespace gaitapp::bench {

/// Prints render-only, encode-only and render + encode frame rates, with the goal and the
/// ratios against baselines measured in the same run. only = "render" / "encode": the report's
/// default render mode / x264 preset alone, repeated (for profiling).
void benchVideo(const std::string& only = "");

}  // namespace gaitapp::bench
