#pragma once
// The parse stage of a study (docs/architecture.md): a study file (`gaitapp study.xml`,
// schema in docs/study.md) read into this plain spec - which model, which planner with which
// parameters, how the pipeline samples and solves, what is weakened, which objectives, how
// the outer optimization runs, and where the results go. Every value keeps the file and line
// it came from (SourceLoc, or PropertyValue::line in the PropertyMaps) so that compileStudy
// (core/study/study_compile.h) can name them in its errors. Paths are resolved relative to
// the study file.
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/common/properties.h"
#include "core/gait/gait_roles.h"

namespace gaitapp {

struct ObjectiveSpec {
  std::string type;       // registered objective name
  double weight = 1;      // multiplies the objective
  PropertyMap properties; // its own settings
  SourceLoc loc;
};

/// How a <weakness> acts (docs/optimization.md, "Weakness").
enum class WeaknessMode {
  kDeactivate,  // paper eq. 9: full strength in SO; the force integral is minimized
  kWeaken,      // F0 (active and passive force) of the muscles x strength k
};

struct WeaknessSpec {
  std::vector<std::string> patterns;  // muscle names or glob patterns (glut_med*_r)
  WeaknessMode mode = WeaknessMode::kDeactivate;
  double strength = 1;                // weaken: F0 x strength, in (0, 1]
  SourceLoc loc;                      // the <weakness> element
  SourceLoc strengthLoc;              // <strength> (the <weakness> element when absent)
};

struct OptimizerSpec {
  int maxIterations = 30;
  double tolerance = 1e-4;          // Ipopt relative tolerance
  double objectiveThreshold = -1;   // paper: stop once J < threshold (off if < 0)
  double finiteDifferenceStep = 1e-4;  // relative step for gradients
  int threads = 0;                  // 0: the machine's cores
  SourceLoc loc;
};

/// A measured walk the study's gaits are compared with (issue 17 criteria 3-4;
/// docs/gait_metrics.md): its coordinates, ground forces and, optionally, its subject's
/// model and an EMG on/off table. Paths resolved, files checked to exist.
struct ReferenceSpec {
  bool present = false;
  std::string motionFile;   // <motion>: e.g. OpenSim IK .mot
  std::string loadsFile;    // <loads>: OpenSim ExternalLoads .xml
  std::string modelFile;    // <model>: optional ("" = the study's model)
  std::string emgFile;      // <emg>: optional EMG timing table
  SourceLoc loc;            // the <reference> element
};

struct StudySpec {
  std::string name;
  SourceLoc nameLoc;                // the root element, whose name attribute gives it
  std::string file;                 // the study file
  std::string modelFile;            // resolved; default the bundled model
  SourceLoc modelLoc;               // <model> (the root element when absent)
  std::string outputDir;            // resolved
  SourceLoc outputLoc;              // the <output> element (file only when the study has none)
  std::vector<std::string> pluginLibraries;  // resolved
  std::string plannerType = "eipm";
  PropertyMap planner;              // the planner's settings and parameters
  SourceLoc plannerLoc;
  double sampleRate = 100;          // Hz, output samples of the generated motion
  SourceLoc sampleRateLoc;
  int cycles = 1;                   // gait cycles generated
  SourceLoc cyclesLoc;
  // Static optimization
  double reserveOptimalForce = 1;   // N m per unit control of each reserve
  double reserveLimitFraction = 0.05;  // reserves above this x peak |tau| are reported
  SourceLoc staticOptimizationLoc;
  PropertyMap pipeline;             // pipeline settings (IK gains, foot motion, ...)
  bool hasWeakness = false;
  WeaknessSpec weakness;
  std::vector<ObjectiveSpec> objectives;
  bool optimize = false;            // true when <optimizer> is present
  OptimizerSpec optimizer;
  ReferenceSpec reference;          // optional <reference>
  RoleDeclarations roles;           // optional <roles>: parts of the model declared for a role
};

/// Reads a study file. Throws InputError naming the file, line and element for malformed
/// XML, unknown or repeated elements (a second <model>, <planner>, <mode>, bounds, ...), bad
/// numbers and missing files.
StudySpec readStudy(const std::string& path);

/// The same from XML text already in memory; `path` names it in errors and anchors the
/// relative paths (model, output, plugins) the study gives. Used by the fuzz target.
StudySpec parseStudy(const std::string& xmlText, const std::string& path);

/// The folder that holds the bundled models/ and examples/: <prefix>/share/gaitapp when
/// gaitapp runs from an install (found from libgaitapp_core.so's location), else the source
/// tree it was built from.
std::string bundledDataFolder();

/// The bundled default model: bundledDataFolder() + /models/osim/komura2004_29dof86.osim.
std::string bundledModelPath();

}  // namespace gaitapp
