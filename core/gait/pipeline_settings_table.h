#pragma once
// The numeric settings of the gait pipeline (a study's <pipeline>, docs/study.md), declared
// once: each with its dotted key, meaning, unit, the range that a variable's value and bounds
// must stay in, whether the outer optimization may vary it, and the field it sets. A new
// setting is one line in pipeline_settings_table.cpp.
#include <string>
#include <vector>

#include "core/gait/gait_pipeline.h"

namespace gaitapp {

struct PipelineSettingDef {
  const char* key;      // dotted key under <pipeline>, e.g. "foot.pitch_to"
  const char* meaning;  // one line
  const char* unit;     // SI or "-"
  double lower, upper;  // range of a variable's value and bounds (inclusive)
  // May be an optimization variable: only settings that GaitPipeline::evaluate reads (not
  // those its workspace is built from: foot.half_width, contact, reserves).
  bool variable;
  double& (*field)(PipelineSettings&);
};

/// Every numeric <pipeline> setting, in documentation order.
const std::vector<PipelineSettingDef>& pipelineSettingTable();

/// The entry of `key`, or nullptr.
const PipelineSettingDef* findPipelineSetting(const std::string& key);

}  // namespace gaitapp
