#pragma once
// markers -> IK -> ID -> SO on subject01 through OpenSim setup files, three `gaitapp run-tool`
// processes against OpenSim 4.6 running the same setups in the same run (bench/chain_bench.cpp).
#include <string>

namespace gaitapp {

/// `ref`: the reference folder (opensim46: models/, subject01_walk1/; the IK setup and .trc
/// from ../opensim-models/data/gait2392_pipeline). Prints per step and in all, with ratios.
void benchChain(const std::string& ref, int reps = 7);

}  // namespace gaitapp
