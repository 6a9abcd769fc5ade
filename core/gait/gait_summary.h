#pragma once
// The headline numbers of one gait (summary.json's `normal` / `pathological` objects;
// every field is documented in docs/study.md).
#include <nlohmann/json.hpp>

#include "core/gait/gait_result.h"
#include "core/model/model.h"

namespace gaitapp {

/// Builds the summary object of a gait. Ranges are over the reported cycle.
nlohmann::ordered_json summarizeGait(const Model& model, const GaitResult& r);

/// The `metrics` block (core/gait/gait_metrics.h, docs/gait_metrics.md): the measures of the
/// reported cycle from its ground forces, or {"error": why} when it has no complete step.
nlohmann::ordered_json gaitMetricsBlock(const Model& model, const GaitResult& r);

/// Integral over the cycle of a muscle's force (trapezoid), N s.
double forceIntegral(const GaitResult& r, int muscle);

/// Peak-to-peak of the frontal angular momentum (about the anterior axis), kg m^2/s.
double frontalAngularMomentumP2P(const GaitResult& r);

}  // namespace gaitapp
