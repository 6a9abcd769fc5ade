#include "core/report/gait_video.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/common/error.h"
#include "core/model/model_data.h"
#include "core/common/interrupt.h"
#include "core/render/frame_pipeline.h"
#include "core/render/mp4_writer.h"
#include "core/render/osmesa_renderer.h"
#include "core/render/scene.h"
#include "core/render/text.h"
#include "core/report/gait_series.h"

namespace gaitapp {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

uint8_t toByte(float c) { return static_cast<uint8_t>(std::lround(std::clamp(c, 0.0f, 1.0f) * 255)); }

// Blends colour c (with its alpha) over the pixels of [x0, x1) x [y0, y1), clipped.
void fillRect(Image& img, int x0, int y0, int x1, int y1, const Rgba& c) {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0), x1 = std::min(x1, img.width), y1 = std::min(y1, img.height);
  const float rgb[3] = {c.r, c.g, c.b};
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      uint8_t* p = img.pixel(x, y);
      for (int k = 0; k < 3; ++k) p[k] = toByte((1 - c.a) * (p[k] / 255.0f) + c.a * rgb[k]);
    }
}

// Filled disc of radius r centred at (cx, cy).
void fillDisc(Image& img, double cx, double cy, double r, const Rgba& c) {
  for (int y = static_cast<int>(cy - r); y <= static_cast<int>(cy + r) + 1; ++y)
    for (int x = static_cast<int>(cx - r); x <= static_cast<int>(cx + r) + 1; ++x)
      if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r) fillRect(img, x, y, x + 1, y + 1, c);
}

// Copies `src` into `dst` with its top-left corner at (x, y).
void blit(const Image& src, Image& dst, int x, int y) {
  for (int r = 0; r < src.height && y + r < dst.height; ++r)
    std::copy(src.pixel(0, r), src.pixel(0, r) + 3 * std::min(src.width, dst.width - x), dst.pixel(x, y + r));
}

}  // namespace

GaitVideoLayout gaitVideoLayout(int w, int h, int ngaits) {
  GaitVideoLayout l;
  const int nviews = 2 * ngaits;
  l.header = std::max(14, static_cast<int>(0.055 * h));
  l.viewTop = l.header;
  l.viewHeight = static_cast<int>(0.62 * h);
  l.stripTop = l.viewTop + l.viewHeight;
  l.stripHeight = h - l.stripTop;
  for (int k = 0; k < nviews; ++k) {
    const int x0 = k * w / nviews, x1 = (k + 1) * w / nviews;
    l.views.push_back(Viewport{x0 + 1, l.viewTop, x1 - x0 - 2, l.viewHeight});
  }
  return l;
}

namespace {

// The title card: study name, weakened muscles, headline table.
Image titleCard(int w, int h, const GaitVideoText& t, bool pathological, TextRenderer& text) {
  Image img(w, h);
  fillRect(img, 0, 0, w, h, Rgba{0.12f, 0.14f, 0.19f, 1});
  const Rgba white{1, 1, 1, 1}, grey{0.72f, 0.75f, 0.80f, 1};
  auto centred = [&](const std::string& s, int y, int size, const Rgba& c) {
    text.draw(img, (w - text.measure(s, size)) / 2, y, s, size, c);
  };
  const int big = std::max(10, h / 13), small = std::max(8, h / 30);
  centred(t.studyName.empty() ? "Gait study" : t.studyName, static_cast<int>(0.2 * h), big, white);
  std::string sub = "Enhanced inverted pendulum gait";
  if (pathological) {
    std::string names;
    for (const std::string& m : t.weakMuscles) names += (names.empty() ? "" : ", ") + m;
    sub += names.empty() ? ": normal vs pathological" : ": normal vs weakened " + names;
    if (text.measure(sub, small) > 0.95 * w) sub = "Normal vs weakened " + muscleSetLabel(t.weakMuscles);
  }
  centred(sub, static_cast<int>(0.2 * h) + 2 * small, small, grey);
  // Headline table: label | normal | pathological.
  const int row = static_cast<int>(1.7 * small);
  int y = static_cast<int>(0.42 * h);
  const int cLabel = w / 8, cNormal = w * 5 / 8, cPath = w * 13 / 16;
  text.draw(img, cNormal, y, "normal", small, grey);
  if (pathological) text.draw(img, cPath, y, "pathological", small, grey);
  fillRect(img, cLabel, y + small / 3, w - w / 16, y + small / 3 + std::max(1, h / 360), grey);
  for (const auto& r : t.headline) {
    y += row;
    if (y > h - small) break;
    text.draw(img, cLabel, y, r[0], small, white);
    text.draw(img, cNormal, y, r[1], small, white);
    if (pathological) text.draw(img, cPath, y, r[2], small, white);
  }
  return img;
}

// Per-gait state reused every frame.
struct GaitTrack {
  const GaitResult* result = nullptr;
  GaitModelMap map;
  std::vector<Step> steps;
  Scene scene;
  Eigen::VectorXd q, activation;
  PlaybackFrame now;
  Rgba color;
  std::string label;
};

}  // namespace

struct GaitVideoFrames::Impl {
  const Model& model;
  GaitVideoText text;
  ReportOptions o;
  GaitVideoStats stats;
  std::vector<GaitTrack> tracks;
  GaitVideoLayout layout;
  Figure stripFigure;
  std::vector<PanelFrame> panels;
  Image strip, card;
  OsmesaRenderer renderer;
  TextRenderer font;
  ModelData data;
  SceneOptions sceneOptions;
  std::vector<RenderView> views;
  double distance = 0;
  int walkFrames = 0;

  Impl(const Model& m, const GaitVideoText& t, const ReportOptions& opt)
      : model(m), text(t), o(opt), renderer(opt.width, opt.height, RendererOptions{opt.samples, Rgba{1, 1, 1, 1}, opt.fxaa}),
        font(opt.fontPath), data(m) {}

  // A walking frame at video time `time`: scenes, 3D views, then header, labels, strip, cursors.
  void walking(double time, Image& frame) {
    const int w = o.width, h = o.height;
    const int label = std::max(9, h / 36), dot = std::max(2, h / 200);
    // Scenes: looped state, camera on the pelvis (COG) advancing with the walk.
    auto t0 = Clock::now();
    views.clear();
    for (size_t g = 0; g < tracks.size(); ++g) {
      GaitTrack& tr = tracks[g];
      const GaitResult& r = *tr.result;
      tr.now = playbackAt(r, time);
      playbackState(model, r, tr.map, tr.now, tr.q, tr.activation);
      setCoordinates(model, data, tr.q);
      const Eigen::Vector3d cog = r.cog.row(tr.now.frame).transpose() + tr.now.shift;
      sceneOptions.floorCenterX = cog.x();
      buildScene(model, data, tr.activation, playbackOverlay(r, tr.steps, tr.now), sceneOptions, tr.scene);
      const Eigen::Vector3d target(cog.x(), 0.5 * o.viewHeight - 0.2, 0);
      views.push_back({&tr.scene, frontalCamera(target, distance, o.fovy), layout.views[2 * g]});
      views.push_back({&tr.scene, sagittalCamera(target, distance, o.fovy), layout.views[2 * g + 1]});
    }
    stats.sceneMs += msSince(t0);
    t0 = Clock::now();
    renderer.render(views, frame);
    stats.renderMs += msSince(t0);
    stats.triangles = renderer.lastStats().triangles;
    stats.draws = renderer.lastStats().draws;

    // Header, view labels, plot strip with one cursor and dot per gait.
    t0 = Clock::now();
    const Rgba ink{0.1f, 0.1f, 0.12f, 1};
    font.draw(frame, label / 2, layout.header - label / 2, text.studyName, label, ink);
    char clock[48];
    std::snprintf(clock, sizeof clock, "t = %.2f s", time);
    font.draw(frame, w - font.measure(clock, label) - label / 2, layout.header - label / 2, clock, label, ink);
    for (size_t g = 0; g < tracks.size(); ++g) {
      char cycle[96];
      std::snprintf(cycle, sizeof cycle, "side, %.0f %% of cycle", tracks[g].now.percent);
      const Viewport& fv = layout.views[2 * g];
      const Viewport& sv = layout.views[2 * g + 1];
      font.draw(frame, fv.x + label / 2, fv.y + label + label / 3, tracks[g].label + ", front", label, tracks[g].color);
      font.draw(frame, sv.x + label / 2, sv.y + label + label / 3, cycle, label, tracks[g].color);
    }
    blit(strip, frame, 0, layout.stripTop);
    for (size_t k = 0; k < panels.size(); ++k)
      for (size_t g = 0; g < tracks.size(); ++g) {
        const PanelFrame& p = panels[k];
        const PlotSeries& s = stripFigure.panels[k].series[g];
        const double x = p.pixelX(tracks[g].now.percent);
        Rgba c = tracks[g].color;
        c.a = 0.8f;
        fillRect(frame, static_cast<int>(x) - dot / 2, layout.stripTop + static_cast<int>(p.py1),
                 static_cast<int>(x) - dot / 2 + std::max(1, dot / 2 + 1), layout.stripTop + static_cast<int>(p.py0), c);
        fillDisc(frame, x, layout.stripTop + p.pixelY(s.y[tracks[g].now.frame]), 1.5 * dot, tracks[g].color);
      }
    stats.composeMs += msSince(t0);
  }
};

namespace {
void checkOptions(const GaitPair& gaits, const ReportOptions& o) {
  if (!gaits.normal) throw InputError("report: the video needs the normal gait");
  if (o.width < 64 || o.height < 64 || o.width % 2 || o.height % 2)
    throw InputError("report: video size must be even and >= 64 x 64, got " + std::to_string(o.width) + " x " +
                     std::to_string(o.height));
  if (o.fps < 1 || !(o.seconds > 0) || !(o.titleSeconds >= 0))
    throw InputError("report: fps must be >= 1, seconds > 0 and titleSeconds >= 0");
}
}  // namespace

GaitVideoFrames::GaitVideoFrames(const Model& model, const GaitPair& gaits, const GaitVideoText& t,
                                 const ReportOptions& o) {
  checkOptions(gaits, o);
  impl_ = std::make_unique<Impl>(model, t, o);
  Impl& m = *impl_;
  const int w = o.width, h = o.height;

  // The gaits to show, each with its scene and model map.
  m.tracks.resize(gaits.pathological ? 2 : 1);
  m.tracks[0].result = gaits.normal, m.tracks[0].color = kNormalColor, m.tracks[0].label = gaits.normalLabel;
  if (gaits.pathological)
    m.tracks[1].result = gaits.pathological, m.tracks[1].color = kPathologicalColor,
    m.tracks[1].label = gaits.pathologicalLabel;
  for (GaitTrack& g : m.tracks) {
    g.map = mapToModel(model, *g.result, o.forwardCoordinate);
    g.steps = cycleSteps(*g.result);
  }
  m.layout = gaitVideoLayout(w, h, static_cast<int>(m.tracks.size()));

  // The plot strip is drawn by PLplot once; the cursors are drawn on a copy every frame.
  m.stripFigure = videoPanelsFigure(gaits, t.weakMuscles);
  m.strip = renderFigure(m.stripFigure, w, m.layout.stripHeight, std::clamp(m.layout.stripHeight / 400.0, 0.3, 0.8),
                         &m.panels);
  m.stats.titleFrames = static_cast<int>(std::lround(o.titleSeconds * o.fps));
  if (m.stats.titleFrames > 0) m.card = titleCard(w, h, t, gaits.pathological != nullptr, m.font);
  m.distance = 0.5 * o.viewHeight / std::tan(0.5 * o.fovy * M_PI / 180);
  m.walkFrames = std::max(1, static_cast<int>(std::lround(o.seconds * o.fps)));
}

GaitVideoFrames::~GaitVideoFrames() = default;

int GaitVideoFrames::titleFrames() const { return impl_->stats.titleFrames; }
int GaitVideoFrames::walkFrames() const { return impl_->walkFrames; }
int GaitVideoFrames::frames() const { return titleFrames() + walkFrames(); }
int GaitVideoFrames::posterFrame() const { return titleFrames() + std::min(walkFrames() / 2, impl_->o.fps); }
const GaitVideoStats& GaitVideoFrames::stats() const { return impl_->stats; }

void GaitVideoFrames::draw(int f, Image& out) {
  Impl& m = *impl_;
  GAITAPP_DEMAND(f >= 0 && f < frames(), "GaitVideoFrames::draw: frame out of range");
  if (f < titleFrames()) {
    if (out.width != m.card.width || out.height != m.card.height) out = Image(m.card.width, m.card.height);
    std::copy(m.card.rgb.begin(), m.card.rgb.end(), out.rgb.begin());
    return;
  }
  m.walking(static_cast<double>(f - titleFrames()) / m.o.fps, out);
}

GaitVideoStats writeGaitVideo(const std::string& path, const Model& model, const GaitPair& gaits,
                              const GaitVideoText& t, const ReportOptions& o, Image* poster) {
  const auto tStart = Clock::now();
  GaitVideoFrames frames(model, gaits, t, o);  // checks the options first
  VideoOptions vo;
  vo.fps = o.fps;
  vo.crf = o.crf;
  vo.preset = o.preset;
  vo.threads = o.encoderThreads;
  Mp4Writer video(path, o.width, o.height, vo);
  // Frame f + 1 is drawn here while the encoder thread encodes frame f.
  FramePipeline pipeline([&](const Image& frame) { video.addFrame(frame); }, 3);
  for (int f = 0; f < frames.frames(); ++f) {
    throwIfInterrupted("the report video (frame " + std::to_string(f + 1) + ")");
    Image& frame = pipeline.acquire();
    frames.draw(f, frame);
    if (poster && f == frames.posterFrame()) *poster = frame;
    pipeline.submit();
  }
  pipeline.finish();
  auto t0 = Clock::now();
  video.finish();
  GaitVideoStats stats = frames.stats();
  stats.encodeMs = pipeline.consumeMs() + msSince(t0);
  stats.waitMs = pipeline.waitMs();
  stats.encoder = video.encoderName();
  stats.frames = video.frameCount();
  stats.totalMs = msSince(tStart);
  return stats;
}

}  // namespace gaitapp
