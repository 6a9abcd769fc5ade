#pragma once
// Expanding a sweep into its studies: the product of the axes, each combination applied to
// a copy of the base study's XML. Each study gets a stable id (a readable slug of its axis
// values plus a short hash of them) and is written as a complete study file of its own.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/study/study_summary.h"
#include "core/sweep/sweep_spec.h"

namespace gaitapp {

struct SweepStudy {
  int index = 0;                     // position in the product (first axis slowest)
  std::string id;                    // e.g. "gmed_k0.8-3f2a9c1b": folder name under the sweep's output
  std::vector<std::string> labels;   // naxis: each axis's value label
  std::vector<std::string> weakenedPatterns;  // the weakness muscle patterns (kept when k = 1
                                              // removes the weakness, for the force columns)
  std::string studyXml;              // the complete study file (absolute paths, no <output>); with
                                     // a predecessor, before seeding (the base study's initial p)
  int predecessor = -1;              // continuation: index of the previous (next larger) k's study,
                                     // whose optimum p seeds this one (seededStudyXml); -1: none
};

/// Strength a continuation study uses for k = 0 (mode weaken): small enough that the weakened
/// muscles' torque goes to the reserves, and the continuous end of the chain (docs/sweep.md).
constexpr double kContinuationZeroStrength = 1e-3;

/// A planner parameter p_i by name with its value (as in summary.json optimization.p_final).
using NamedParameters = std::vector<std::pair<std::string, double>>;

/// The studies of a sweep, in product order. How values apply (docs/sweep.md):
///  * muscles: <weakness><muscles> (a <weakness> with mode deactivate is added if the base has none);
///  * k: 1 -> no weakness, no optimization (the healthy gait); 0 < k < 1 -> mode weaken with
///    strength k; 0 -> mode deactivate (the paper's experiment). Needs a weakness.
///    With continuation: every k is optimized, mode weaken with strength k (k = 0:
///    kContinuationZeroStrength), and each study but the first of its chain has a predecessor.
///  * model: <model> (empty: the bundled model);  setting: the element at its path (created).
/// Throws InputError at the sweep's axis for an axis the base study cannot take (k without
/// any weakness).
std::vector<SweepStudy> expandSweep(const SweepSpec& spec);

/// The study file with its <planner>'s parameter values replaced by p (17 significant digits:
/// the values round-trip exactly), each clamped into <planner><bounds><name> when the study
/// gives that bound. An empty p returns the file unchanged.
std::string seededStudyXml(const std::string& studyXml, const NamedParameters& p);

/// optimization.p_final of a study's summary; empty when it has none (or no summary).
NamedParameters finalParameters(const std::optional<StudySummary>& summary);

/// 16 hex digits of FNV-1a 64 of a text (stable across machines and runs).
std::string stableHash(const std::string& text);

}  // namespace gaitapp
