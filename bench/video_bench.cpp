// Report video benchmark at 1280x720 on the real report layout: the default study's
// (examples/gmed_weakness) gait at its parameters p0 and a second one at the middle of the
// parameter bounds (no optimization run: the frames cost the same), 4 views and the plot
// strip. Measured in the same run, so that the ratios compare across machines:
//   render only (no AA, FXAA, 4x MSAA), encode only (RGB -> yuv420p + x264 of pre-rendered
//   frames), render then encode on one thread (the serial baseline), and the report's path
//   (render and encode pipelined, core/report/gait_video.h), and the CPU-time bound against the goal.
#include "bench/video_bench.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>

#include "core/gait/gait_pipeline.h"
#include "core/render/mp4_writer.h"
#include "core/report/gait_video.h"
#include "core/study/study_compile.h"
#include "plugins/builtin/register_builtins.h"

namespace gaitapp::bench {

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
// CPU time of the whole process (all threads), s.
double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

// Best wall-clock and best CPU time (all threads) of repeated runs of `frames` frames.
struct Timing {
  int frames = 0;
  double wall = 1e300, cpu = 1e300;  // s
  double fps() const { return frames / wall; }
};
Timing best(int reps, int frames, const std::function<void()>& run) {
  Timing t;
  t.frames = frames;
  for (int r = 0; r < reps; ++r) {
    const auto w0 = Clock::now();
    const double c0 = cpuSeconds();
    run();
    t.wall = std::min(t.wall, secondsSince(w0));
    t.cpu = std::min(t.cpu, cpuSeconds() - c0);
  }
  return t;
}

// The 1-minute load average (other work on the machine slows the wall-clock rates).
std::string loadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string s;
  in >> s;
  return s.empty() ? "?" : s;
}

constexpr double kGoalFps = 60;

// One result: frame rate (wall clock), CPU time per frame (all threads; on an idle machine
// with C cores the rate is at most C / that), the goal, extras.
void line(const char* what, const Timing& t, bool goal, const std::string& extra = "") {
  const double framesPerSecond = t.fps();
  std::printf("%-40s %7.1f fps %7.2f ms/frame  cpu %6.2f ms/frame", what, framesPerSecond, 1000 / framesPerSecond,
              1000 * t.cpu / t.frames);
  if (goal) std::printf("   goal %5.1f fps  %s", kGoalFps, framesPerSecond >= kGoalFps ? "met " : "MISSED");
  std::printf("%s\n", extra.c_str());
}

// The two gaits: the study's parameters p0, and the middle of the parameter bounds (p0 again
// if that evaluation fails).
struct Gaits {
  GaitResult normal, weak;
};
Gaits studyGaits(const Model& model, const StudySpec& study, const Registry& registry) {
  auto planner = makeStudyPlanner(study, model, registry);
  GaitPipeline healthy(model, *planner, makePipelineSettings(study, {}));
  PipelineWorkspace ws(healthy);
  const auto& params = planner->parameters();
  Eigen::VectorXd p0(params.size()), mid(params.size());
  for (size_t i = 0; i < params.size(); ++i) {
    p0[i] = params[i].value;
    const bool bounded = params[i].lower > -1e299 && params[i].upper < 1e299;
    mid[i] = bounded ? 0.5 * (params[i].lower + params[i].upper) : p0[i];
  }
  Gaits g;
  g.normal = healthy.evaluate(p0, ws);
  try {
    g.weak = healthy.evaluate(mid, ws);
  } catch (const std::exception&) {
    g.weak = g.normal;
  }
  return g;
}

}  // namespace

void benchVideo(const std::string& only) {
  Registry registry;
  registerBuiltins(registry);
  const StudySpec study = readStudy(std::string(GAITAPP_SOURCE_DIR) + "/examples/gmed_weakness/study.xml");
  auto model = loadModel(study.modelFile, registry);
  const Gaits gaits = studyGaits(*model, study, registry);
  GaitPair pair;
  pair.normal = &gaits.normal;
  pair.pathological = &gaits.weak;
  const GaitVideoText text{study.name, {"glut_med1_r", "glut_med2_r", "glut_med3_r"}, {{"speed", "1", "1"}}};
  ReportOptions o;  // the report's defaults: 1280 x 720, 24 fps, its antialiasing and preset
  o.titleSeconds = 0;
  o.seconds = 2;
  const int reps = 3;
  const std::string dir = (std::filesystem::temp_directory_path() / ("gaitapp_bench_video_" + std::to_string(getpid()))).string();
  std::filesystem::create_directories(dir);
  std::printf("report video, %dx%d, %d walking frames of examples/gmed_weakness (best of %d), x264 %s crf %d threads %d, "
              "load average %s\n",
              o.width, o.height, static_cast<int>(o.seconds * o.fps), reps, o.preset.c_str(), o.crf, o.encoderThreads,
              loadAverage().c_str());

  // Render only, per antialiasing mode; keeps the default mode's frames for the encoder.
  std::vector<Image> frames;
  double renderDefault = 0;
  struct Mode {
    const char* name;
    int samples;
    bool fxaa;
  };
  for (const Mode& mode : {Mode{"no AA", 1, false}, Mode{"FXAA", 1, true}, Mode{"4x MSAA", 4, false}}) {
    const bool isDefault = mode.samples == o.samples && mode.fxaa == o.fxaa;
    if ((only == "render" || only == "encode") && !isDefault) continue;
    ReportOptions ro = o;
    ro.samples = mode.samples;
    ro.fxaa = mode.fxaa;
    GaitVideoFrames video(*model, pair, text, ro);
    Image frame;
    video.draw(0, frame);  // warm-up: shader compilation
    const Timing t = best(only == "render" ? 10 : reps, video.frames(), [&] {
      for (int f = 0; f < video.frames(); ++f) video.draw(f, frame);
    });
    if (isDefault) {
      renderDefault = t.fps();
      for (int f = 0; f < video.frames(); ++f) {
        video.draw(f, frame);
        frames.push_back(frame);
      }
    }
    char what[96], extra[96];
    std::snprintf(what, sizeof what, "render only, %s%s", mode.name, isDefault ? " (report default)" : "");
    std::snprintf(extra, sizeof extra, "   %ld triangles, %d draws", video.stats().triangles, video.stats().draws);
    line(what, t, false, extra);
  }
  if (only == "render") return;

  // Encode only: the rendered frames through sws_scale + x264, per preset.
  double encodeFps = 0;
  for (const char* preset : {"veryfast", "superfast", "ultrafast"}) {
    if (only == "encode" && o.preset != preset) continue;
    VideoOptions vo;
    vo.fps = o.fps;
    vo.crf = o.crf;
    vo.threads = o.encoderThreads;
    vo.preset = preset;
    const Timing t = best(only == "encode" ? 10 : reps, static_cast<int>(frames.size()), [&] {
      Mp4Writer w(dir + "/encode.mp4", o.width, o.height, vo);
      for (const Image& f : frames) w.addFrame(f);
      w.finish();
    });
    const bool isDefault = o.preset == preset;
    if (isDefault) encodeFps = t.fps();
    char what[96], extra[64];
    std::snprintf(what, sizeof what, "encode only, x264 %s%s", preset, isDefault ? " (default)" : "");
    std::snprintf(extra, sizeof extra, "   %.0f kB", std::filesystem::file_size(dir + "/encode.mp4") / 1e3);
    line(what, t, false, extra);
  }

  if (only == "encode") return;
  // Serial baseline: render a frame, then encode it, on one thread (setup included).
  const Timing serial = best(reps, static_cast<int>(frames.size()), [&] {
    GaitVideoFrames video(*model, pair, text, o);
    VideoOptions vo;
    vo.fps = o.fps;
    vo.crf = o.crf;
    vo.threads = o.encoderThreads;
    vo.preset = o.preset;
    Mp4Writer w(dir + "/serial.mp4", o.width, o.height, vo);
    Image frame;
    for (int f = 0; f < video.frames(); ++f) {
      video.draw(f, frame);
      w.addFrame(frame);
    }
    w.finish();
  });
  line("render + encode, serial (baseline)", serial, false);

  // The report's path: writeGaitVideo, rendering and encoding pipelined (setup included).
  const Timing piped = best(reps, static_cast<int>(frames.size()),
                            [&] { writeGaitVideo(dir + "/report.mp4", *model, pair, text, o); });
  char extra[160];
  std::snprintf(extra, sizeof extra, "   x%.2f vs serial, %.2f of min(render, encode)", piped.fps() / serial.fps(),
                piped.fps() / std::min(renderDefault, encodeFps));
  line("render + encode, pipelined (report)", piped, true, extra);
  // What the CPU time allows on this machine's cores when nothing else runs.
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const double bound = cores * piped.frames / piped.cpu;
  std::printf("%-40s %7.1f fps (%u cores / %.2f ms of CPU per frame; wall-clock rates above include other load)"
              "   goal %5.1f fps on an idle machine: %s\n",
              "render + encode, CPU-time bound", bound, cores, 1000 * piped.cpu / piped.frames, kGoalFps,
              bound >= kGoalFps ? "within the bound" : "MISSED");
  std::printf("load average after: %s\n", loadAverage().c_str());
  std::filesystem::remove_all(dir);
}

}  // namespace gaitapp::bench
