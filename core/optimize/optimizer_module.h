#pragma once
// The optimizer library's entry point (libgaitapp_optimize.so: core/optimize/ipopt_optimizer.cpp,
// linking Ipopt with MUMPS and SCOTCH). libgaitapp_core.so does not link it: optimizeGait
// (core/optimize/outer_optimizer.h) loads it with dlopen on its first call, as reportModule()
// does the report library (docs/architecture.md), so that the commands that do not optimize
// load about 8 libraries and 7,500 symbol relocations less.
#include "core/optimize/outer_optimizer.h"

namespace gaitapp {

struct OptimizerModule {
  int version = 0;  // kOptimizerModuleVersion of the library
  /// The Ipopt driver behind optimizeGait (same arguments and result).
  OptimizationResult (*optimizeGait)(const std::vector<PlanParameter>& parameters, const CompositeObjective& objective,
                                     const GaitEvaluator& evaluate, const OuterOptions& options,
                                     const OuterConstraints& constraints) = nullptr;
};

constexpr int kOptimizerModuleVersion = 1;

/// The optimizer library, loaded on first use from the folder of libgaitapp_core.so (then the
/// loader's search path). Throws InternalError naming the library and the loader's message
/// when it cannot be loaded. A process that will load Open MPI calls it first (sweep_run.cpp:
/// libdmumps_seq's own MPI_* stubs must not bind to Open MPI's).
const OptimizerModule& optimizerModule();

}  // namespace gaitapp

/// The symbol the optimizer library exports (core/optimize/ipopt_optimizer.cpp).
extern "C" const gaitapp::OptimizerModule* gaitapp_optimizer_module();
