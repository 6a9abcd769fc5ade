#pragma once
// Offscreen OpenGL backend (render stage, part 2): draws Scenes with OSMesa (llvmpipe,
// OpenGL 3.3 core profile, Blinn-Phong shading) into a framebuffer object, antialiased by
// MSAA (resolved by a blit) or by an FXAA post-pass, and returns the frame as RGB. One frame can hold several views, each a
// viewport with its own scene and camera (frontal + sagittal, normal + pathological).
#include <memory>
#include <vector>

#include "core/render/image.h"
#include "core/render/scene.h"

namespace gaitapp {

/// One view of a frame: `scene` seen through `camera` in `viewport` (scene->camera unused).
struct RenderView {
  const Scene* scene = nullptr;
  Camera camera;
  Viewport viewport;
};

struct RendererOptions {
  int samples = 4;                       // MSAA samples (clamped to GL_MAX_SAMPLES; 1 = none)
  Rgba frameBackground{1, 1, 1, 1};      // frame outside every viewport
  bool fxaa = false;                     // FXAA post-pass over the views (used when samples = 1)
};

/// What the last render() drew (for benchmarks and docs).
struct RenderStats {
  long triangles = 0;   // triangles submitted, all views
  int draws = 0;        // draw calls, all views (instanced: one per mesh and level)
  int instances = 0;    // primitives (mesh instances), all views
};

class OsmesaRenderer {
 public:
  /// Creates the GL context and the width x height framebuffers. Throws std::runtime_error
  /// if OSMesa or a GL feature is missing; InputError on a non-positive size.
  OsmesaRenderer(int width, int height, const RendererOptions& options = {});
  ~OsmesaRenderer();
  OsmesaRenderer(const OsmesaRenderer&) = delete;
  OsmesaRenderer& operator=(const OsmesaRenderer&) = delete;

  int width() const;
  int height() const;
  int samples() const;             // MSAA samples actually used
  bool fxaa() const;               // FXAA post-pass in use
  const RenderStats& lastStats() const;
  std::string glVersion() const;   // GL_VERSION and GL_RENDERER

  /// Draws every view (cleared to its scene's background) and reads the frame back into
  /// `out` (resized to width x height on first use; no allocation afterwards).
  void render(const std::vector<RenderView>& views, Image& out);
  /// Convenience: one view filling the frame with the scene's own camera.
  Image render(const Scene& scene);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gaitapp
