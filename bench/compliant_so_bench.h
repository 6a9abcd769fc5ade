#pragma once
// Static optimization on Rajagopal2016's walk with rigid and with compliant tendons, per frame,
// in the same run (bench/compliant_so_bench.cpp).
#include <string>

#include "core/common/registry.h"

namespace gaitapp {

/// `ref`: the reference folder (opensim46; Rajagopal2016 and its walk in ../opensim-models).
/// Prints the time per frame of both and their ratio; skips when the files are absent.
void benchCompliantSo(const std::string& ref, const Registry& registry);

}  // namespace gaitapp
