#pragma once
// A sweep file (`gaitapp sweep SWEEP.xml`, schema in docs/sweep.md): a base study plus axes
// to vary (weakened muscle groups, strength fraction k, models, any study setting). The
// product of the axes is the set of studies. Parsed into this plain spec; paths are resolved
// relative to the sweep file.
#include <string>
#include <vector>

#include "core/common/error.h"

namespace gaitapp {

/// One value of an axis: `label` names it in study ids and sweep.tsv, `text` is what goes
/// into the study (muscle patterns, k, a model path, a setting's text).
struct SweepAxisValue {
  std::string label;
  std::string text;
};

struct SweepAxis {
  enum class Kind { Muscles, Strength, Model, Setting };
  Kind kind = Kind::Setting;
  std::string name;   // column in sweep.tsv: "muscles", "k", "model", or the setting path with '.'
  std::string path;   // Setting: element path inside <GaitStudy>, e.g. "planner/step_length"
  std::vector<SweepAxisValue> values;  // >= 1
  bool continuation = false;  // Strength only: studies along k run in order of decreasing k, each
                              // starting from the previous k's optimum p (docs/sweep.md)
  SourceLoc loc;
};

struct SweepSpec {
  std::string name;
  std::string file;            // the sweep file
  std::string baseStudyFile;   // resolved
  std::string outputDir;       // resolved; default out/<name> beside the sweep file
  int threads = 0;             // 0: the machine's cores; --threads overrides
  std::vector<SweepAxis> axes; // document order; the first varies slowest
  SourceLoc loc;               // the <GaitSweep> element
};

/// Reads a sweep file. Throws InputError naming the file, line and element for malformed
/// XML, unknown elements, empty axes, bad numbers (k outside [0, 1], a range that never
/// reaches its end), duplicate axes and a missing base study.
SweepSpec readSweep(const std::string& path);

/// The same from XML text already in memory; `path` names it in errors and anchors the
/// relative paths (base study, models, output). Used by the fuzz target.
SweepSpec parseSweep(const std::string& xmlText, const std::string& path);

/// A number as it appears in labels and studies: shortest of %.6g (0.8, 1, 0.05).
std::string sweepNumber(double v);

}  // namespace gaitapp
