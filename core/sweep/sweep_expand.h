#pragma once
// Expanding a sweep into its studies: the product of the axes, each combination applied to
// a copy of the base study's XML. Each study gets a stable id (a readable slug of its axis
// values plus a short hash of them) and is written as a complete study file of its own.
#include <string>
#include <vector>

#include "core/sweep/sweep_spec.h"

namespace gaitapp {

struct SweepStudy {
  int index = 0;                     // position in the product (first axis slowest)
  std::string id;                    // e.g. "gmed_k0.8-3f2a9c1b": folder name under the sweep's output
  std::vector<std::string> labels;   // naxis: each axis's value label
  std::vector<std::string> weakenedPatterns;  // the weakness muscle patterns (kept when k = 1
                                              // removes the weakness, for the force columns)
  std::string studyXml;              // the complete study file (absolute paths, no <output>)
};

/// The studies of a sweep, in product order. How values apply (docs/sweep.md):
///  * muscles: <weakness><muscles> (a <weakness> with mode deactivate is added if the base has none);
///  * k: 1 -> no weakness, no optimization (the healthy gait); 0 < k < 1 -> mode weaken with
///    strength k; 0 -> mode deactivate (the paper's experiment). Needs a weakness.
///  * model: <model> (empty: the bundled model);  setting: the element at its path (created).
/// Throws InputError at the sweep's axis for an axis the base study cannot take (k without
/// any weakness).
std::vector<SweepStudy> expandSweep(const SweepSpec& spec);

/// 16 hex digits of FNV-1a 64 of a text (stable across machines and runs).
std::string stableHash(const std::string& text);

}  // namespace gaitapp
