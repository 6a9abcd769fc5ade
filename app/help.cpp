// The help texts of every command (app/help.h): built into the `gaitapp` executable itself,
// so that `gaitapp --help` and `gaitapp COMMAND --help` load no gaitapp library.
#include "app/help.h"

#include <cstdio>
#include <map>

#include "core/common/version.h"

namespace gaitapp::app {

const char* const kPluginsHelp =
    "usage: gaitapp plugins [--plugin FILE]...\n\n"
    "Lists every muscle model, objective and planner, builtin or loaded from a plugin\n"
    "library, with its parameters (meaning, unit, default, bounds) and where it came from.\n"
    "Libraries are loaded from --plugin FILE (any command accepts it) and from every\n"
    "lib*.so exporting gaitapp_register_plugin in the colon-separated directories of\n"
    "GAITAPP_PLUGIN_PATH. See docs/plugins.md.\n";

namespace {

const char* const kSweepHelp =
    "usage: gaitapp sweep SWEEP.xml [--out DIR] [--threads N] [--study-threads N] [--retry-failed]\n"
    "                    [--report] [--bench]\n"
    "       mpirun -np N gaitapp sweep SWEEP.xml ...   (across machines; built with MPI)\n\n"
    "Runs every study of a sweep (schema in docs/sweep.md: a base study and axes - weakened\n"
    "muscle groups, strength k, models, study settings - whose product is the set of studies).\n"
    "Each study runs in its own process into DIR/<id>/ (the study file, log.txt, its outputs);\n"
    "DIR/sweep.tsv has one row per study (axes, headline numbers, status, error, wall time),\n"
    "rewritten after every study; with a k axis, DIR/strength.png plots the gait against k.\n"
    "A rerun skips studies with complete results and keeps failed ones unless --retry-failed.\n"
    "  --out DIR           output folder (default: the sweep's <output>)\n"
    "  --threads N         threads in all (default: the machine's cores): min(N, studies) run\n"
    "                      at once, each with N / running optimizer threads (at least 1)\n"
    "  --study-threads N   optimizer threads per study (MPI: per rank; default 1)\n"
    "  --retry-failed      rerun the studies that failed before\n"
    "  --report            each study also writes its report (video, figures)\n"
    "  --bench             run the sweep from scratch with 1 thread and with N, print studies\n"
    "                      per minute and the speed-up (into DIR/bench_1, DIR/bench_N)\n"
    "Exit status 0 all studies ok, 3 some failed (see sweep.tsv), 130 after Ctrl-C.\n";

const char* const kRunToolHelp =
    "usage: gaitapp run-tool SETUP.xml [SETUP2.xml ...] [--model MODEL.osim]\n\n"
    "Runs an OpenSim 4.x setup file as `opensim-cmd run-tool` does: InverseKinematicsTool (marker IK\n"
    "from a .trc), InverseDynamicsTool, AnalyzeTool with StaticOptimization, Kinematics and\n"
    "MuscleAnalysis (lengths, moment arms and moments, fiber and tendon states; Thelen2003Muscle).\n"
    "Relative paths are relative to the setup file; results go\n"
    "to its results_directory with OpenSim's file names and columns. Every element is honoured or\n"
    "refused with one line naming file, line and element (docs/run_tool.md).\n"
    "Several setups run in order in one process, each whole before the next is read (a chain: IK,\n"
    "then ID and AnalyzeTool on its .mot), as `run-tool A && run-tool B` would; the first that fails\n"
    "ends the run.\n"
    "  --model FILE   use this model instead of the setup's model_file\n"
    "Exit status 3 when static optimization could not meet some frames or a muscle's fiber could not\n"
    "be put in equilibrium (listed).\n";
const char* const kPrintSetupHelp =
    "usage: gaitapp print-setup TOOL\n\n"
    "Writes a template setup file (every element run-tool honours, with comments) to stdout, as\n"
    "`opensim-cmd print-xml` does. TOOL: InverseKinematicsTool, InverseDynamicsTool, AnalyzeTool.\n";

const char* const kCompareHelp =
    "usage: gaitapp compare GAITFOLDER [--model M] [--reference IK.mot --reference-loads GRF.xml\n"
    "                       [--reference-model M.osim]] [--emg TIMING.tsv] [--markdown] [--json FILE]\n"
    "                       [--curves FILE.tsv] [--figure FILE.png]\n\n"
    "Measures a gait folder of a study (normal/ or pathological/: motion.mot, com.sto,\n"
    "angular_momentum.sto, joint_torques.sto, muscle_forces.sto, activations.sto; the cycle time\n"
    "and speed from ../summary.json) over its right-heel-strike cycle, the events taken from the\n"
    "vertical ground forces (20 N), and prints the criteria of a human normal gait (issue 17:\n"
    "cycle closure, knee flexion, cadence, speed, curves against a measured walk, pelvis ranges,\n"
    "angular momentum, SO force smoothness, EMG timing, early-swing hip moment) with value, goal\n"
    "and whether it is met (docs/gait_metrics.md).\n"
    "  --model FILE            the gait's model (default: the study's, from ../summary.json)\n"
    "  --reference FILE        a measured walk's coordinates (e.g. OpenSim IK .mot)\n"
    "  --reference-loads XML   its ground forces (OpenSim ExternalLoads; forces on *_r / *_l bodies)\n"
    "  --reference-model FILE  the measured subject's model (angular momentum; default --model)\n"
    "  --emg FILE              EMG on/off table (group, muscles, bursts in %; docs/gait_metrics.md)\n"
    "  --markdown              the table as markdown (docs/results.md)\n"
    "  --curves FILE.tsv       both cycles' hip, knee, ankle and pelvis curves, 0-100 % (needs --reference)\n"
    "  --figure FILE.png       the same as a figure (and FILE.svg; needs --reference)\n"
    "  --json FILE             also write the measures, the comparison and the criteria\n";

struct CommandHelp {
  std::string summary;
  std::string help;
};

const std::map<std::string, CommandHelp>& commandHelp() {
  static const std::map<std::string, CommandHelp> table = {
      {"inspect",
       {"show a model's bodies, joints, coordinates, muscles and totals",
        "usage: gaitapp inspect MODEL.osim\n\n"
        "Loads an OpenSim 4 model and prints its bodies (mass, joint, parent), joints, coordinates\n"
        "(type, range, default, locked), muscles (type, F0, optimal fiber and tendon slack\n"
        "lengths), constraints, forces kept but not simulated, builder warnings, the total mass\n"
        "and the number of unlocked degrees of freedom.\n"}},
      {"paths",
       {"muscle lengths and moment arms at poses",
        "usage: gaitapp paths --model MODEL.osim --poses POSES.tsv --out DIR\n\n"
        "  --model FILE   OpenSim 4 model\n"
        "  --poses FILE   TSV: '#' comments, a header 'pose_id <coordinate>...', one row per pose\n"
        "                 (rad or m). Unlocked independent coordinates must all be present.\n"
        "  --out DIR      writes DIR/lengths.tsv (pose_id muscle length) and\n"
        "                 DIR/moment_arms.tsv (pose_id muscle coordinate moment_arm, |r| > 1e-6),\n"
        "                 with r = -dL/dq (OpenSim's definition), full double precision.\n"}},
      {"id",
       {"inverse dynamics (generalized forces) from states or motion files",
        "usage: gaitapp id --model M --states STATES.tsv --out TAU.tsv\n"
        "       gaitapp id --model M --coordinates FILE [--speeds F --accelerations F]\n"
        "                  [--external-loads XML] [--lowpass HZ] [--start T] [--end T] --out FILE.sto\n\n"
        "  --states FILE         TSV with state_id, q_<coord>, u_<coord>, udot_<coord>; writes\n"
        "                        state_id and tau_<coord> (N m or N)\n"
        "  --coordinates FILE    .mot/.sto of coordinates (degrees if its header says inDegrees=yes)\n"
        "  --speeds, --accelerations FILE   explicit u and udot (otherwise OpenSim's pipeline:\n"
        "                        pad, optional low-pass, quintic spline derivatives)\n"
        "  --external-loads XML  OpenSim ExternalLoads (ground reaction forces)\n"
        "  --lowpass HZ          zero-phase 3rd-order Butterworth low-pass of the coordinates\n"
        "  --out FILE            OpenSim InverseDynamics columns <coord>_moment / <coord>_force\n"}},
      {"so",
       {"static optimization: muscle forces from a motion (OpenSim-compatible files)",
        "usage: gaitapp so --model M --coordinates FILE [--speeds F --accelerations F] [--lowpass HZ]\n"
        "                  [--external-loads XML] [--actuators XML] [--activation-exponent P]\n"
        "                  [--include-passive] [--tendon rigid|compliant] [--start T] [--end T] --out DIR\n\n"
        "Per frame: minimize sum a^P over muscles and actuator controls subject to the\n"
        "inverse-dynamics torques of every unlocked coordinate and the activation/control bounds.\n"
        "Muscle force = a * (rigid-tendon force at full activation) as OpenSim does;\n"
        "--include-passive adds the passive fiber force (the paper's F_min..F_max bounds).\n"
        "--tendon compliant puts every muscle whose model has a compliant tendon\n"
        "(Millard2012EquilibriumMuscle with ignore_tendon_compliance false) in fiber-tendon\n"
        "equilibrium at each frame (passive fiber force included; the rest get passive + a * max),\n"
        "and also writes _fiber_length.sto. Default rigid (OpenSim's StaticOptimization).\n"
        "  --actuators XML   OpenSim ForceSet of CoordinateActuator/PointActuator/TorqueActuator\n"
        "  --out DIR         writes DIR/<model>_StaticOptimization_activation.sto and _force.sto\n"
        "Frames that cannot be met are reported (time, coordinate, shortfall); exit status 3.\n"}},
      {"centroidal",
       {"whole-body COG and angular momentum about it along a motion",
        "usage: gaitapp centroidal --model M --coordinates FILE [--speeds F --accelerations F]\n"
        "                          [--lowpass HZ] [--start T] [--end T] --out FILE.sto\n\n"
        "Writes cog_x/y/z (m), cog_vx/vy/vz (m/s) and the angular momentum about the COG L_x/y/z\n"
        "(kg m^2/s, ground axes: x forward, y up, z right; L_x is the frontal-plane component)\n"
        "for each frame, e.g. of a measured walk to compare with a planned gait.\n"}},
      {"run-tool", {"run an OpenSim setup file (IK, ID, AnalyzeTool: SO, Kinematics, MuscleAnalysis)", kRunToolHelp}},
      {"print-setup", {"write a template OpenSim setup file for run-tool", kPrintSetupHelp}},
      {"compare", {"measure a gait folder against the criteria of a human normal gait", kCompareHelp}},
      {"sweep", {"run many studies: the product of a sweep file's axes (threads or MPI)", kSweepHelp}},
      {"plugins", {"list muscle models, objectives and planners", kPluginsHelp}},
      {"render",
       {"offscreen MP4 of any motion on a model (frontal and sagittal views)",
        "usage: gaitapp render --model M --motion FILE.mot [--forces FILE.sto] --out FILE.mp4\n"
        "                      [--geometry DIR] [--width 1280] [--height 720] [--fps 30] [--samples 1]\n\n"
        "Renders the motion (an OpenSim .mot/.sto of coordinates, degrees or radians per its\n"
        "header) offscreen (OSMesa), frontal and sagittal views, to an H.264 MP4 (in-process\n"
        "libavcodec). --forces colours each muscle by force / F0 (e.g. muscle_forces.sto or an\n"
        "OpenSim StaticOptimization force file). Edges are antialiased by FXAA; --samples 4\n"
        "uses 4x MSAA instead (slower). --geometry DIR draws the bones as the model's .vtp meshes\n"
        "from DIR (e.g. OpenSim's Geometry folder; VTK XML PolyData, ascii or binary, zlib\n"
        "compressed or not); without it, analytic shapes. Progress goes to stderr: one line\n"
        "rewritten in place on a terminal, a plain line per tenth of the frames otherwise.\n"}},
  };
  return table;
}

const char* const kStudyHelp =
    "usage: gaitapp STUDY.xml [--out DIR] [--threads N] [--no-report] [--plugin FILE]\n\n"
    "Runs a study (schema in docs/study.md): plans a normal gait with the study's planner and\n"
    "parameters, generates the whole-body motion, splits the ground reaction between the feet,\n"
    "computes joint torques and muscle forces, and writes <out>/normal/ and <out>/summary.json.\n"
    "With <weakness> and <optimizer>, also searches the pathological gait (<out>/pathological/).\n"
    "  --out DIR     output folder (default: the study's <output>, relative to the study file)\n"
    "  --threads N   threads for the optimization (default: the machine's cores)\n"
    "  --no-report   skip the video, figures and index.html (<out>/report/)\n"
    "Exit status 130 after Ctrl-C (143 after SIGTERM): during the optimization it stops early and\n"
    "the files hold the best so far; at any other point the output folder is left as it was.\n";

void printHelp() {
  std::printf("%s - musculoskeletal gait simulator (Komura et al. EIPM method)\n\n", versionLine().c_str());
  std::printf("usage: gaitapp STUDY.xml [--out DIR] [--threads N]   run a study (gaitapp STUDY.xml --help)\n");
  std::printf("       gaitapp COMMAND [options]   (gaitapp COMMAND --help for details)\n\n");
  for (const auto& [name, c] : commandHelp()) std::printf("  %-12s %s\n", name.c_str(), c.summary.c_str());
}

bool isHelp(const std::string& a) { return a == "--help" || a == "-h"; }

}  // namespace

bool isStudyFile(const std::string& arg) { return arg.size() > 4 && arg.compare(arg.size() - 4, 4, ".xml") == 0; }

bool isCommand(const std::string& name) { return commandHelp().count(name) > 0; }

std::optional<int> printHelpIfAsked(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    printHelp();
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version" || args[0] == "version") {
    std::printf("%s\n", versionLine().c_str());
    return 0;
  }
  bool asked = false;
  for (size_t i = 1; i < args.size(); ++i) asked = asked || isHelp(args[i]);
  if (isStudyFile(args[0])) asked = asked || isHelp(args[0]);
  if (!asked) return std::nullopt;
  if (isStudyFile(args[0])) {
    std::printf("%s", kStudyHelp);
    return 0;
  }
  auto it = commandHelp().find(args[0]);
  if (it == commandHelp().end()) return std::nullopt;  // an unknown command: its error comes later
  std::printf("%s", it->second.help.c_str());
  return 0;
}

}  // namespace gaitapp::app
