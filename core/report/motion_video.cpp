#include "core/report/motion_video.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/common/interrupt.h"
#include "core/model/model_data.h"
#include "core/render/frame_pipeline.h"
#include "core/render/mp4_writer.h"
#include "core/render/osmesa_renderer.h"
#include "core/render/scene.h"

namespace gaitapp {

MotionVideoInfo renderMotionVideo(const Model& model, const Motion& m, const Table* forces,
                                  const MotionVideoSettings& s) {
  const int width = s.width, height = s.height, fps = s.fps;
  // Optional muscle forces: activation colour = F / F0 (interpolated at the frame times).
  std::vector<int> forceCol(model.nmuscle(), -1);
  if (forces)
    for (int mu = 0; mu < model.nmuscle(); ++mu) forceCol[mu] = forces->findColumn(model.muscles()[mu].name);
  RendererOptions ro;
  ro.samples = s.samples;
  ro.fxaa = true;  // antialiasing when samples = 1
  OsmesaRenderer renderer(width, height, ro);
  VideoOptions vo;
  vo.fps = fps;
  vo.preset = "veryfast";
  Mp4Writer video(s.out, width, height, vo);
  ModelData data(model);
  Scene scene;
  SceneOptions so;
  so.geometryDir = s.geometryDir;
  // Frame f + 1 is drawn while the encoder's thread encodes frame f.
  FramePipeline pipeline([&](const Image& frame) { video.addFrame(frame); }, 3);
  Eigen::VectorXd act = Eigen::VectorXd::Zero(model.nmuscle()), q(model.ncoord()), fv(forces ? forces->ncol() : 0);
  const double t0 = m.time[0], t1 = m.time[m.nframe() - 1];
  const int nframes = std::max(1, static_cast<int>(std::floor((t1 - t0) * fps)) + 1);
  for (int f = 0; f < nframes; ++f) {
    throwIfInterrupted("rendering frame " + std::to_string(f + 1) + " of " + std::to_string(nframes) + " (" + s.out +
                       " not written)");
    // Coordinates at this frame's time (linear between the motion's samples).
    const double t = t0 + f / static_cast<double>(fps);
    int i = 0;
    while (i + 2 < m.nframe() && m.time[i + 1] < t) ++i;
    const double a = m.nframe() > 1 ? std::clamp((t - m.time[i]) / (m.time[i + 1] - m.time[i]), 0.0, 1.0) : 0.0;
    q = (1 - a) * m.q.row(i).transpose() + a * m.q.row(std::min(i + 1, m.nframe() - 1)).transpose();
    setCoordinates(model, data, q);
    if (forces) {
      interpolateLinear(*forces, t, fv);
      for (int mu = 0; mu < model.nmuscle(); ++mu)
        act[mu] = forceCol[mu] < 0 ? 0.0
                                   : std::clamp(fv[forceCol[mu]] / model.muscles()[mu].model->params().maxIsometricForce, 0.0, 1.0);
    }
    const Eigen::Vector3d com = centerOfMass(model, data);
    so.floorCenterX = com.x();
    so.floorCenterZ = com.z();
    buildScene(model, data, act, SceneOverlay{}, so, scene);
    const Eigen::Vector3d target(com.x(), 0.9, com.z());
    renderer.render({{&scene, frontalCamera(target, 3.5), {0, 0, width / 2, height}},
                     {&scene, sagittalCamera(target, 3.5), {width / 2, 0, width / 2, height}}},
                    pipeline.acquire());
    pipeline.submit();
    const double percent = 100.0 * (f + 1) / nframes;
    if (s.progressInPlace)
      std::fprintf(stderr, "\rgaitapp render: frame %d/%d (%3.0f %%)", f + 1, nframes, percent);
    else if ((f + 1) * 10 / nframes != f * 10 / nframes)  // each tenth, and the last frame
      std::fprintf(stderr, "gaitapp render: frame %d/%d (%3.0f %%)\n", f + 1, nframes, percent);
  }
  pipeline.finish();
  video.finish();
  if (s.progressInPlace) std::fprintf(stderr, "\n");
  return MotionVideoInfo{video.frameCount(), video.encoderName()};
}

}  // namespace gaitapp
