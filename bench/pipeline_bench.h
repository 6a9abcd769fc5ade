#pragma once
// Pipeline-evaluation benchmark (issue 5): one GaitPipeline::evaluate of the default study,
// wall and CPU time, with the time of its stages (bench/pipeline_bench.cpp).
#include <string>

#include "core/common/registry.h"

namespace gaitapp {

/// Times one evaluation p -> muscle forces of examples/normal_gait (best of `reps`) against the
/// 50 ms goal, wall and CPU; with `stages`, also the plan, the whole-body IK alone (its CVODE
/// right-hand-side count) and one right-hand side as a ratio of one Simbody realize to
/// Velocity, each measured in the same run. A non-empty `dumpPath` receives the evaluation's
/// numbers at full precision (to compare builds).
void benchPipeline(const Registry& registry, int reps, bool stages, const std::string& dumpPath = "");

}  // namespace gaitapp
