#pragma once
// A study file (`gaitapp study.xml`, schema in docs/study.md): which model, which planner
// with which parameters, how the pipeline samples and solves, what is weakened, which
// objectives, how the outer optimization runs, and where the results go. Parsed into this
// plain spec; paths are resolved relative to the study file.
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/common/properties.h"

namespace gaitapp {

struct ObjectiveSpec {
  std::string type;       // registered objective name
  double weight = 1;      // multiplies the objective
  PropertyMap properties; // its own settings
  SourceLoc loc;
};

struct WeaknessSpec {
  std::vector<std::string> patterns;  // muscle names or glob patterns (glut_med*_r)
  std::string mode = "deactivate";    // "deactivate" (paper eq. 9) or "weaken"
  double strength = 1;                // weaken: max isometric force x strength, in (0, 1]
  SourceLoc loc;
};

struct OptimizerSpec {
  int maxIterations = 30;
  double tolerance = 1e-4;          // Ipopt relative tolerance
  double objectiveThreshold = -1;   // paper: stop once J < threshold (off if < 0)
  double finiteDifferenceStep = 1e-4;  // relative step for gradients
  int threads = 0;                  // 0: the machine's cores
  SourceLoc loc;
};

struct StudySpec {
  std::string name;
  std::string file;                 // the study file
  std::string modelFile;            // resolved; default the bundled model
  std::string outputDir;            // resolved
  SourceLoc outputLoc;              // the <output> element (file only when the study has none)
  std::vector<std::string> pluginLibraries;  // resolved
  std::string plannerType = "eipm";
  PropertyMap planner;              // the planner's settings and parameters
  SourceLoc plannerLoc;
  double sampleRate = 100;          // Hz, output samples of the generated motion
  int cycles = 1;                   // gait cycles generated
  // Static optimization
  double reserveOptimalForce = 1;   // N m per unit control of each reserve
  double reserveLimitFraction = 0.05;  // reserves above this x peak |tau| are reported
  PropertyMap pipeline;             // pipeline settings (IK gains, foot motion, ...)
  bool hasWeakness = false;
  WeaknessSpec weakness;
  std::vector<ObjectiveSpec> objectives;
  bool optimize = false;            // true when <optimizer> is present
  OptimizerSpec optimizer;
};

/// Reads a study file. Throws InputError naming the file, line and element for malformed
/// XML, unknown elements, bad numbers and missing files.
StudySpec readStudy(const std::string& path);

/// The same from XML text already in memory; `path` names it in errors and anchors the
/// relative paths (model, output, plugins) the study gives. Used by the fuzz target.
StudySpec parseStudy(const std::string& xmlText, const std::string& path);

/// The bundled default model (models/osim/komura2004_29dof86.osim next to the executable's
/// source tree or install prefix).
std::string bundledModelPath();

}  // namespace gaitapp
