#pragma once
#include "core/common/registry.h"

namespace gaitapp {
/// Registers `reserve_penalty` (the paper's alpha: the torque the muscles cannot supply,
/// refs [12, 13]) and `muscle_capacity_penalty` (the same on the coordinates the weakened
/// muscles cross, for weakness mode `weaken`) and `pelvis_residual_penalty` (the pelvis residuals: what
/// the ground cannot supply). docs/optimization.md.
void registerReserveObjectives(Registry& registry);
}  // namespace gaitapp
