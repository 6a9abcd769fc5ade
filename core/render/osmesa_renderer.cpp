#include "core/render/osmesa_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <stdexcept>

#include <Eigen/Geometry>

#include "core/common/error.h"
#include "core/render/fxaa.h"
#include "core/render/gl_api.h"
#include "core/render/osmesa_context.h"
#include "core/render/shaders.h"

namespace gaitapp {

void GlApi::load(GlProc (*getProc)(const char*)) {
#define GAITAPP_GL_LOAD(type, name)                                                       \
  name = reinterpret_cast<type>(getProc("gl" #name));                                      \
  if (!name) throw std::runtime_error("OpenGL: function gl" #name " is not available");
  GAITAPP_GL_FUNCTIONS(GAITAPP_GL_LOAD)
#undef GAITAPP_GL_LOAD
}

namespace {
constexpr double kPi = 3.14159265358979323846;

constexpr int kInstanceFloats = 16 + 9 + 4 + 4 + 4;  // model, normal, colour, params, grid colour


// Vertex: position + normal, interleaved.
struct MeshData {
  std::vector<float> vertices;  // 6 per vertex
  std::vector<unsigned> indices;
  void add(const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
    vertices.insert(vertices.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
  }
};

// Unit sphere (radius 1).
MeshData makeSphere(int slices, int stacks) {
  MeshData m;
  for (int i = 0; i <= stacks; ++i) {
    const double th = kPi * i / stacks;
    for (int j = 0; j <= slices; ++j) {
      const double ph = 2 * kPi * j / slices;
      Eigen::Vector3f p(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph));
      m.add(p, p);
    }
  }
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      unsigned a = i * (slices + 1) + j, b = a + slices + 1;
      m.indices.insert(m.indices.end(), {a, a + 1, b, a + 1, b + 1, b});  // counter-clockwise from outside
    }
  return m;
}

// Open cylinder of radius 1 along z from 0 to 1.
MeshData makeCylinder(int slices) {
  MeshData m;
  for (int j = 0; j <= slices; ++j) {
    const double ph = 2 * kPi * j / slices;
    Eigen::Vector3f n(std::cos(ph), std::sin(ph), 0);
    m.add(n, n);
    m.add(n + Eigen::Vector3f(0, 0, 1), n);
  }
  for (unsigned j = 0; j < static_cast<unsigned>(slices); ++j)
    m.indices.insert(m.indices.end(), {2 * j, 2 * j + 2, 2 * j + 1, 2 * j + 1, 2 * j + 2, 2 * j + 3});
  return m;
}

// Cone of base radius 1 at z = 0, apex at z = 1, with its base disc.
MeshData makeCone(int slices) {
  MeshData m;
  const float s = static_cast<float>(1 / std::sqrt(2.0));
  for (int j = 0; j <= slices; ++j) {
    const double ph = 2 * kPi * j / slices;
    Eigen::Vector3f r(std::cos(ph), std::sin(ph), 0);
    Eigen::Vector3f n = (r * s + Eigen::Vector3f(0, 0, s));
    m.add(r, n);
    m.add(Eigen::Vector3f(0, 0, 1), n);
  }
  const unsigned base = static_cast<unsigned>(m.vertices.size() / 6);
  m.add(Eigen::Vector3f::Zero(), -Eigen::Vector3f::UnitZ());
  for (int j = 0; j <= slices; ++j) {
    const double ph = 2 * kPi * j / slices;
    m.add(Eigen::Vector3f(std::cos(ph), std::sin(ph), 0), -Eigen::Vector3f::UnitZ());
  }
  for (unsigned j = 0; j < static_cast<unsigned>(slices); ++j) {
    m.indices.insert(m.indices.end(), {2 * j, 2 * j + 2, 2 * j + 1});
    m.indices.insert(m.indices.end(), {base, base + 2 + j, base + 1 + j});
  }
  return m;
}

// Unit square [-1, 1]^2 in the xy plane, normal +z.
MeshData makeQuad() {
  MeshData m;
  const Eigen::Vector3f n(0, 0, 1);
  for (auto [x, y] : {std::pair{-1.f, -1.f}, {1.f, -1.f}, {1.f, 1.f}, {-1.f, 1.f}}) m.add({x, y, 0}, n);
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

MeshData fromTriangleMesh(const TriangleMesh& t) {
  MeshData m;
  // Per-vertex normals from the file, else area-weighted from the faces.
  std::vector<Eigen::Vector3f> normals = t.normals;
  if (normals.size() != t.vertices.size()) {
    normals.assign(t.vertices.size(), Eigen::Vector3f::Zero());
    for (size_t k = 0; k + 2 < t.indices.size(); k += 3) {
      const auto &a = t.vertices[t.indices[k]], &b = t.vertices[t.indices[k + 1]], &c = t.vertices[t.indices[k + 2]];
      const Eigen::Vector3f n = (b - a).cross(c - a);
      for (int i = 0; i < 3; ++i) normals[t.indices[k + i]] += n;
    }
    for (auto& n : normals) n.normalize();
  }
  for (size_t i = 0; i < t.vertices.size(); ++i) m.add(t.vertices[i], normals[i]);
  m.indices = t.indices;
  return m;
}

struct GpuMesh {
  GLuint vao = 0, vbo = 0, ebo = 0, instances = 0;
  GLsizei count = 0;
  size_t capacity = 0;  // bytes allocated for the instance buffer
};

// Geometry rebuilt every view in ground coordinates and drawn in one call (thin muscle
// tubes as ribbons): per vertex position, normal and colour; one identity instance.
struct GpuBatch {
  GLuint vao = 0, vbo = 0, ebo = 0, instance = 0;
  size_t vertexCapacity = 0, indexCapacity = 0;  // bytes allocated
  std::vector<float> vertices;                   // kBatchFloats per vertex
  std::vector<unsigned> indices;
};
constexpr int kBatchFloats = 10;  // position, normal, colour

// Spheres and cylinders come in levels of detail (6, 12, 24, 48 sides), picked per item
// from its size on screen; the cone (arrow heads) and the quad have one.
constexpr int kLevels = 4;
constexpr int kLevelSlices[kLevels] = {6, 12, 24, 48};
enum Shape { kSphere = 0, kCylinder = kSphere + kLevels, kCone = kCylinder + kLevels, kQuad, kNumShapes };

// The coarsest level whose polygon departs from a circle of rPx pixels by <= 0.5 px (the
// outline is antialiased over about a pixel anyway).
constexpr double kMaxOutlineError = 0.5;  // px
int lodLevel(double rPx) {
  for (int l = 0; l < kLevels; ++l)
    if (rPx * (1 - std::cos(kPi / kLevelSlices[l])) <= kMaxOutlineError) return l;
  return kLevels - 1;
}

// One draw: a shape (or a file mesh) with its model matrix and material.
struct DrawItem {
  GpuMesh* mesh = nullptr;
  Eigen::Matrix4f model;
  Eigen::Matrix3f normal;
  Rgba color;
  float gridSpacing = 0;
  Rgba gridColor;
  float ambient = 0.28f;  // ambient light fraction (flat quads get more)
  float depth = 0;  // distance from the eye, m (sorting of translucent items)
  bool closed = false;  // closed surface, wound counter-clockwise from outside: back faces culled
};

// Rotation whose z axis is along d (unit).
Eigen::Matrix3d frameAlong(const Eigen::Vector3d& d) {
  Eigen::Vector3d helper = std::abs(d.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  Eigen::Vector3d x = helper.cross(d).normalized();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = d.cross(x);
  R.col(2) = d;
  return R;
}
}  // namespace

struct OsmesaRenderer::Impl {
  OsmesaContext context;
  GlApi gl;
  int width = 0, height = 0, samples = 1;
  bool fxaa = false;
  RendererOptions options;
  RenderStats stats;
  FxaaWorkspace fxaaWork;
  // Views are drawn into drawFbo (multisampled or not); the MSAA resolve writes outFbo.
  GLuint drawFbo = 0, drawColor = 0, drawDepth = 0, outFbo = 0, outColor = 0;
  // Surfaces, and ground grids (the floor) with their own cheaper program.
  struct Program {
    GLuint id = 0;
    GLint uViewProj = -1, uEye = -1, uKey = -1, uFill = -1;
  } surface, grid;
  const Program* bound = nullptr;  // program of the current view's last draw
  double pxPerRadian = 1;  // pixels per unit of (size / distance) in the current view
  GpuMesh shapes[kNumShapes];
  std::map<const TriangleMesh*, std::pair<std::shared_ptr<const TriangleMesh>, GpuMesh>> fileMeshes;
  std::vector<DrawItem> opaque, translucent;  // reused every view
  GpuBatch batch;                             // reused every view
  std::vector<float> instanceData;            // kInstanceFloats per instance, reused
  std::vector<unsigned char> rgba;            // read-back buffer, width x height x 4
  uint8_t frameBytes[4] = {0, 0, 0, 0};       // options.frameBackground as the framebuffer holds it
  int readTop = -1, readBottom = -1;          // rows [top, bottom) read back last frame (top-down)

  // The views that draw, clipped to the frame.
  std::vector<Viewport> drawnRects(const std::vector<RenderView>& views) const {
    std::vector<Viewport> r;
    for (const RenderView& v : views) {
      const Viewport& p = v.viewport;
      const int x0 = std::max(p.x, 0), y0 = std::max(p.y, 0);
      const int x1 = std::min(p.x + p.width, width), y1 = std::min(p.y + p.height, height);
      if (v.scene && x1 > x0 && y1 > y0) r.push_back(Viewport{x0, y0, x1 - x0, y1 - y0});
    }
    return r;
  }

  // True if the views share one background and do not overlap: then one clear of the whole
  // frame (llvmpipe clears whole tiles fast; a scissored clear is drawn like a quad) does,
  // with the frame background restored around the views after read-back.
  static bool oneClear(const std::vector<RenderView>& views, const std::vector<Viewport>& rects) {
    const Scene* first = nullptr;
    for (const RenderView& v : views) {
      if (!v.scene) continue;
      if (!first) first = v.scene;
      const Rgba &a = first->background, &b = v.scene->background;
      if (a.r != b.r || a.g != b.g || a.b != b.b) return false;
    }
    for (size_t i = 0; i < rects.size(); ++i)
      for (size_t j = 0; j < i; ++j) {
        const Viewport &a = rects[i], &b = rects[j];
        if (a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height) return false;
      }
    return true;
  }

  // Sets the pixels of row y (top-down) of the read-back buffer outside every rect to the
  // frame background.
  void restoreFrameBackground(int y, const std::vector<Viewport>& rects) {
    uint8_t* row = &rgba[static_cast<size_t>(height - 1 - y) * width * 4];
    spans.clear();
    for (const Viewport& r : rects)
      if (y >= r.y && y < r.y + r.height) spans.emplace_back(r.x, r.x + r.width);
    std::sort(spans.begin(), spans.end());
    int x = 0;
    auto fill = [&](int x0, int x1) {
      for (int i = x0; i < x1; ++i) std::memcpy(row + 4 * i, frameBytes, 4);
    };
    for (const auto& [x0, x1] : spans) {
      fill(x, x0);
      x = std::max(x, x1);
    }
    fill(x, width);
  }
  std::vector<std::pair<int, int>> spans;  // reused by restoreFrameBackground

  GLuint compile(GLenum type, const char* src) {
    GLuint s = gl.CreateShader(type);
    gl.ShaderSource(s, 1, &src, nullptr);
    gl.CompileShader(s);
    GLint ok = 0;
    gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[2048];
      gl.GetShaderInfoLog(s, sizeof log, nullptr, log);
      throw std::runtime_error(std::string("OpenGL: shader compilation failed: ") + log);
    }
    return s;
  }

  GLuint link(const char* vsSource, const char* fsSource) {
    GLuint vs = compile(GL_VERTEX_SHADER, vsSource), fs = compile(GL_FRAGMENT_SHADER, fsSource);
    GLuint p = gl.CreateProgram();
    gl.AttachShader(p, vs);
    gl.AttachShader(p, fs);
    gl.LinkProgram(p);
    gl.DeleteShader(vs);
    gl.DeleteShader(fs);
    GLint ok = 0;
    gl.GetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
      char log[2048];
      gl.GetProgramInfoLog(p, sizeof log, nullptr, log);
      throw std::runtime_error(std::string("OpenGL: program link failed: ") + log);
    }
    return p;
  }

  Program buildProgram(const char* vs, const char* fs) {
    Program p;
    p.id = link(vs, fs);
    p.uViewProj = gl.GetUniformLocation(p.id, "uViewProj");
    p.uEye = gl.GetUniformLocation(p.id, "uEye");
    p.uKey = gl.GetUniformLocation(p.id, "uKey");
    p.uFill = gl.GetUniformLocation(p.id, "uFill");
    return p;
  }
  void buildPrograms() {
    surface = buildProgram(shaders::kSurfaceVertex, shaders::kSurfaceFragment);
    grid = buildProgram(shaders::kGridVertex, shaders::kGridFragment);
  }
  // The view's camera and lights (set by renderView), loaded into a program when it is bound.
  Eigen::Matrix4f viewProj;
  Eigen::Vector3f eyeF, keyF, fillF;
  void use(const Program& p) {
    if (bound == &p) return;
    gl.UseProgram(p.id);
    gl.UniformMatrix4fv(p.uViewProj, 1, GL_FALSE, viewProj.data());
    gl.Uniform3fv(p.uEye, 1, eyeF.data());
    gl.Uniform3fv(p.uKey, 1, keyF.data());
    gl.Uniform3fv(p.uFill, 1, fillF.data());
    bound = &p;
  }

  GpuMesh upload(const MeshData& m) {
    GpuMesh g;
    gl.GenVertexArrays(1, &g.vao);
    gl.BindVertexArray(g.vao);
    gl.GenBuffers(1, &g.vbo);
    gl.BindBuffer(GL_ARRAY_BUFFER, g.vbo);
    gl.BufferData(GL_ARRAY_BUFFER, m.vertices.size() * sizeof(float), m.vertices.data(), GL_STATIC_DRAW);
    gl.GenBuffers(1, &g.ebo);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ebo);
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, m.indices.size() * sizeof(unsigned), m.indices.data(), GL_STATIC_DRAW);
    gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
    gl.EnableVertexAttribArray(1);
    // Per-instance attributes 2..11 from their own buffer.
    gl.GenBuffers(1, &g.instances);
    gl.BindBuffer(GL_ARRAY_BUFFER, g.instances);
    const int offsets[] = {0, 4, 8, 12, 16, 19, 22, 25, 29, 33};
    const int sizes[] = {4, 4, 4, 4, 3, 3, 3, 4, 4, 4};
    for (int k = 0; k < 10; ++k) {
      gl.VertexAttribPointer(2 + k, sizes[k], GL_FLOAT, GL_FALSE, kInstanceFloats * sizeof(float),
                             reinterpret_cast<void*>(offsets[k] * sizeof(float)));
      gl.EnableVertexAttribArray(2 + k);
      gl.VertexAttribDivisor(2 + k, 1);
    }
    gl.BindVertexArray(0);
    g.count = static_cast<GLsizei>(m.indices.size());
    return g;
  }

  void createBatch() {
    GpuBatch& b = batch;
    gl.GenVertexArrays(1, &b.vao);
    gl.BindVertexArray(b.vao);
    gl.GenBuffers(1, &b.vbo);
    gl.GenBuffers(1, &b.ebo);
    gl.GenBuffers(1, &b.instance);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, b.ebo);
    gl.BindBuffer(GL_ARRAY_BUFFER, b.vbo);
    const GLsizei stride = kBatchFloats * sizeof(float);
    for (int k = 0; k < 2; ++k) {  // position, normal
      gl.VertexAttribPointer(k, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(3 * k * sizeof(float)));
      gl.EnableVertexAttribArray(k);
    }
    // The colour attribute per vertex (divisor 0), the rest from the one identity instance.
    gl.VertexAttribPointer(9, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(6 * sizeof(float)));
    gl.EnableVertexAttribArray(9);
    float inst[kInstanceFloats] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1,  // model
                                   1, 0, 0, 0, 1, 0, 0, 0, 1,                       // normal
                                   0, 0, 0, 1, 0.28f, 0, 0, 0, 0, 0, 0, 0};         // colour (unused), params, grid
    gl.BindBuffer(GL_ARRAY_BUFFER, b.instance);
    gl.BufferData(GL_ARRAY_BUFFER, sizeof inst, inst, GL_STATIC_DRAW);
    const int offsets[] = {0, 4, 8, 12, 16, 19, 22, 29, 33};
    const int sizes[] = {4, 4, 4, 4, 3, 3, 3, 4, 4};
    const int locations[] = {2, 3, 4, 5, 6, 7, 8, 10, 11};
    for (int k = 0; k < 9; ++k) {
      gl.VertexAttribPointer(locations[k], sizes[k], GL_FLOAT, GL_FALSE, kInstanceFloats * sizeof(float),
                             reinterpret_cast<void*>(offsets[k] * sizeof(float)));
      gl.EnableVertexAttribArray(locations[k]);
      gl.VertexAttribDivisor(locations[k], 1);
    }
    gl.BindVertexArray(0);
  }

  // Uploads the view's batch (buffers grow by doubling, then are overwritten) and draws it.
  void drawBatch() {
    GpuBatch& b = batch;
    if (b.indices.empty()) return;
    use(surface);
    gl.BindVertexArray(b.vao);
    auto upload = [&](GLenum target, GLuint buffer, size_t bytes, const void* data, size_t& capacity) {
      gl.BindBuffer(target, buffer);
      if (bytes > capacity) {
        capacity = std::max(bytes, 2 * capacity);
        gl.BufferData(target, capacity, nullptr, GL_DYNAMIC_DRAW);
      }
      gl.BufferSubData(target, 0, bytes, data);
    };
    upload(GL_ARRAY_BUFFER, b.vbo, b.vertices.size() * sizeof(float), b.vertices.data(), b.vertexCapacity);
    upload(GL_ELEMENT_ARRAY_BUFFER, b.ebo, b.indices.size() * sizeof(unsigned), b.indices.data(), b.indexCapacity);
    gl.DrawElementsInstanced(GL_TRIANGLES, static_cast<GLsizei>(b.indices.size()), GL_UNSIGNED_INT, nullptr, 1);
    stats.triangles += static_cast<long>(b.indices.size() / 3);
    stats.instances += static_cast<int>(b.indices.size() / 6);
    ++stats.draws;
  }

  GLuint renderbuffer(GLenum format, int nsamples) {
    GLuint rb = 0;
    gl.GenRenderbuffers(1, &rb);
    gl.BindRenderbuffer(GL_RENDERBUFFER, rb);
    if (nsamples > 1)
      gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, nsamples, format, width, height);
    else
      gl.RenderbufferStorage(GL_RENDERBUFFER, format, width, height);
    return rb;
  }

  void buildFramebuffers() {
    GLint maxSamples = 1;
    gl.GetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    samples = std::clamp(options.samples, 1, std::max(1, static_cast<int>(maxSamples)));
    fxaa = options.fxaa && samples == 1;
    // The views' target: colour (multisampled or not) + depth.
    gl.GenFramebuffers(1, &drawFbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, drawFbo);
    drawColor = renderbuffer(GL_RGBA8, samples);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, drawColor);
    drawDepth = renderbuffer(GL_DEPTH_COMPONENT24, samples);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, drawDepth);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("OpenGL: framebuffer is incomplete");
    // The implementation may round the sample count up: record what it gave.
    if (samples > 1) {
      GLint actual = 0;
      gl.GetIntegerv(GL_SAMPLES, &actual);
      samples = std::max(1, static_cast<int>(actual));
    }
    if (samples == 1) return;
    // Single-sampled target of the resolve.
    gl.GenFramebuffers(1, &outFbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, outFbo);
    outColor = renderbuffer(GL_RGBA8, 1);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, outColor);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("OpenGL: resolve framebuffer is incomplete");
  }

  GpuMesh* fileMesh(const std::shared_ptr<const TriangleMesh>& mesh) {
    auto it = fileMeshes.find(mesh.get());
    if (it == fileMeshes.end()) it = fileMeshes.emplace(mesh.get(), std::make_pair(mesh, upload(fromTriangleMesh(*mesh)))).first;
    return &it->second.second;
  }

  // Radius of a sphere of r metres at p on screen, pixels (distance from the eye, at least znear).
  double pixels(double r, const Eigen::Vector3d& p, const Eigen::Vector3d& eye) const {
    return r * pxPerRadian / std::max((p - eye).norm(), 0.05);
  }

  // Queues one item; M3 is the linear part (its inverse transpose transforms normals).
  // Built-in shapes are symmetric under their x -> -x, so a mirroring M3 is flipped back to
  // keep their winding (culling) right.
  void push(GpuMesh* mesh, Eigen::Matrix3d M3, const Eigen::Vector3d& t, const Rgba& color,
            const Eigen::Vector3d& eye, bool closed, float grid = 0, Rgba gridColor = {}) {
    if (closed && M3.determinant() < 0) M3.col(0) *= -1;
    DrawItem d;
    d.mesh = mesh;
    d.model.setIdentity();
    d.model.block<3, 3>(0, 0) = M3.cast<float>();
    d.model.block<3, 1>(0, 3) = t.cast<float>();
    d.normal = M3.inverse().transpose().cast<float>();
    d.color = color;
    d.gridSpacing = grid;
    d.gridColor = gridColor;
    d.depth = static_cast<float>((t - eye).norm());
    d.closed = closed;
    (color.a < 1 ? translucent : opaque).push_back(d);
  }
  void pushSphere(const Eigen::Vector3d& c, double r, const Rgba& color, const Eigen::Vector3d& eye, int level) {
    push(&shapes[kSphere + level], Eigen::Matrix3d::Identity() * r, c, color, eye, true);
  }
  void pushCylinder(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r, const Rgba& color,
                    const Eigen::Vector3d& eye, int shape) {
    const Eigen::Vector3d d = b - a;
    const double L = d.norm();
    if (L < 1e-9) return;
    const Eigen::Matrix3d R = frameAlong(d / L);
    push(&shapes[shape], R * Eigen::Vector3d(r, r, L).asDiagonal(), a, color, eye, true);
  }
  // A tube of radius r from a to b too thin on screen for its roundness to show: a ribbon
  // facing the eye, as wide as the tube's outline, shaded with the tube's normals.
  // Goes into the view's batch: 2 vertices across x = -1, 1 at both ends, normals
  // 2 x side + toEye, 2 triangles (a tube of the coarsest level has 12, half of them facing
  // away). The fragment shader normalizes the interpolated normal: at x = +-1/2, the pixel
  // centres of a 2-pixel tube, it is the cylinder's 45 degrees, toEye in the middle.
  void pushRibbon(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r, const Rgba& color,
                  const Eigen::Vector3d& eye) {
    const Eigen::Vector3d d = b - a;
    const double L = d.norm();
    if (L < 1e-9) return;
    const Eigen::Vector3d along = d / L;
    Eigen::Vector3d toEye = eye - 0.5 * (a + b);
    toEye -= toEye.dot(along) * along;
    const double n = toEye.norm();
    if (n < 1e-9) return;  // seen end-on: covers no area
    const Eigen::Vector3d front = toEye / n, side = along.cross(front);
    const unsigned base = static_cast<unsigned>(batch.vertices.size() / kBatchFloats);
    for (const Eigen::Vector3d* end : {&a, &b})
      for (int x : {-1, 1}) {
        const Eigen::Vector3f p = (*end + x * r * side).cast<float>();
        const Eigen::Vector3f nrm = (2.0 * x * side + front).cast<float>();
        batch.vertices.insert(batch.vertices.end(),
                              {p.x(), p.y(), p.z(), nrm.x(), nrm.y(), nrm.z(), color.r, color.g, color.b, color.a});
      }
    for (unsigned k : {0u, 1u, 3u, 0u, 3u, 2u}) batch.indices.push_back(base + k);
  }
  // Level of detail of a tube of radius r from a to b: from its nearer end.
  int tubeLevel(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r, const Eigen::Vector3d& eye) const {
    return lodLevel(std::max(pixels(r, a, eye), pixels(r, b, eye)));
  }

  // Turns the scene into draw items.
  void collect(const Scene& s, const Eigen::Vector3d& eye) {
    opaque.clear();
    translucent.clear();
    batch.vertices.clear();
    batch.indices.clear();
    for (const Capsule& c : s.capsules) {
      const int level = tubeLevel(c.a, c.b, c.radius, eye);
      pushCylinder(c.a, c.b, c.radius, c.color, eye, kCylinder + level);
      pushSphere(c.a, c.radius, c.color, eye, level);
      pushSphere(c.b, c.radius, c.color, eye, level);
    }
    for (const Ellipsoid& e : s.ellipsoids)
      push(&shapes[kSphere + lodLevel(pixels(e.radii.maxCoeff(), e.center, eye))], e.R * e.radii.asDiagonal(),
           e.center, e.color, eye, true);
    // Muscle tubes: round joints only where the tube is wide enough on screen to show a gap.
    for (const LineStrip& l : s.lines) {
      for (size_t k = 0; k < l.points.size(); ++k) {
        const bool last = k + 1 == l.points.size();
        const Eigen::Vector3d& b = last ? l.points[k] : l.points[k + 1];
        const int level = tubeLevel(l.points[k], b, l.radius, eye);
        if (pixels(l.radius, l.points[k], eye) >= 2) pushSphere(l.points[k], l.radius, l.color, eye, level);
        if (last) continue;
        // Opaque and thin on screen (the coarsest level): a ribbon, else a tube.
        if (level == 0 && l.color.a >= 1)
          pushRibbon(l.points[k], b, l.radius, l.color, eye);
        else
          pushCylinder(l.points[k], b, l.radius, l.color, eye, kCylinder + level);
      }
    }
    for (const Arrow& a : s.arrows) {
      const Eigen::Vector3d d = a.tip - a.tail;
      const double head = std::min(0.2 * d.norm(), 8 * a.radius);
      const Eigen::Vector3d neck = a.tip - head * d.normalized();
      pushCylinder(a.tail, neck, a.radius, a.color, eye, kCylinder + tubeLevel(a.tail, neck, a.radius, eye));
      pushCylinder(neck, a.tip, 3 * a.radius, a.color, eye, kCone);
    }
    for (const Quad& q : s.quads) {
      Eigen::Matrix3d M;
      M << q.halfU, q.halfV, q.halfU.cross(q.halfV).normalized();
      push(&shapes[kQuad], M, q.center, q.color, eye, false, static_cast<float>(q.gridSpacing), q.gridColor);
      (q.color.a < 1 ? translucent : opaque).back().ambient = 0.6f;
    }
    for (const MeshInstance& m : s.meshes)
      if (m.mesh) push(fileMesh(m.mesh), m.R * m.scale.asDiagonal(), m.p, m.color, eye, false);
    // Translucent items back to front.
    std::sort(translucent.begin(), translucent.end(), [](const DrawItem& a, const DrawItem& b) { return a.depth > b.depth; });
  }

  // Draws items [begin, end), which all share one mesh and program, as one instanced call.
  void drawInstanced(const DrawItem* begin, const DrawItem* end) {
    GpuMesh& mesh = *begin->mesh;
    use(begin->gridSpacing > 0 ? grid : surface);
    instanceData.clear();
    for (const DrawItem* d = begin; d != end; ++d) {
      instanceData.insert(instanceData.end(), d->model.data(), d->model.data() + 16);
      instanceData.insert(instanceData.end(), d->normal.data(), d->normal.data() + 9);
      instanceData.insert(instanceData.end(), {d->color.r, d->color.g, d->color.b, d->color.a, d->ambient,
                                               d->gridSpacing, 0.f, 0.f, d->gridColor.r, d->gridColor.g,
                                               d->gridColor.b, d->gridColor.a});
    }
    const GLsizei n = static_cast<GLsizei>(end - begin);
    if (begin->closed) gl.Enable(GL_CULL_FACE);
    gl.BindVertexArray(mesh.vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, mesh.instances);
    // The instance buffer grows (doubling) and is then overwritten in place: reallocating it
    // every draw costs page faults in Mesa.
    const size_t bytes = instanceData.size() * sizeof(float);
    if (bytes > mesh.capacity) {
      mesh.capacity = std::max(bytes, 2 * mesh.capacity);
      gl.BufferData(GL_ARRAY_BUFFER, mesh.capacity, nullptr, GL_DYNAMIC_DRAW);
    }
    gl.BufferSubData(GL_ARRAY_BUFFER, 0, bytes, instanceData.data());
    gl.DrawElementsInstanced(GL_TRIANGLES, mesh.count, GL_UNSIGNED_INT, nullptr, n);
    if (begin->closed) gl.Disable(GL_CULL_FACE);
    stats.triangles += static_cast<long>(begin->mesh->count / 3) * n;
    stats.instances += n;
    ++stats.draws;
  }

  // Draws items [begin, end): each run of consecutive items sharing a mesh and a program
  // as one instanced call.
  void drawGroups(const std::vector<DrawItem>& items, size_t begin, size_t end) {
    for (size_t i = begin; i < end;) {
      size_t j = i + 1;
      while (j < end && items[j].mesh == items[i].mesh && (items[j].gridSpacing > 0) == (items[i].gridSpacing > 0)) ++j;
      drawInstanced(&items[i], &items[j - 1] + 1);
      i = j;
    }
  }

  // Draws one view; `clear`: clears its rectangle first (else the whole frame was cleared
  // to its background).
  void renderView(const RenderView& v, bool clear) {
    const Viewport& vp = v.viewport;
    const int glY = height - (vp.y + vp.height);
    gl.Viewport(vp.x, glY, vp.width, vp.height);
    gl.Scissor(vp.x, glY, vp.width, vp.height);
    const Rgba& bg = v.scene->background;
    gl.ClearColor(bg.r, bg.g, bg.b, 1);
    if (clear) gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    // Camera and lights (key from above-left of the camera, fill from the right).
    const Camera& cam = v.camera;
    viewProj = (projectionMatrix(cam, static_cast<double>(vp.width) / vp.height) * viewMatrix(cam)).cast<float>();
    const Eigen::Vector3d f = (cam.target - cam.eye).normalized();
    const Eigen::Vector3d s = f.cross(cam.up).normalized(), u = s.cross(f);
    keyF = (-f + 0.8 * u - 0.5 * s).normalized().cast<float>();
    fillF = (-f + 0.7 * s - 0.2 * u).normalized().cast<float>();
    eyeF = cam.eye.cast<float>();
    bound = nullptr;  // the uniforms change: reload them at the next draw
    pxPerRadian = 0.5 * vp.height / std::tan(0.5 * cam.fovy * kPi / 180);
    collect(*v.scene, cam.eye);
    // Opaque first, grouped by mesh (closed ones with back faces culled), grids last (their
    // fragments behind the bodies fail the depth test); then translucent one by one,
    // without depth writes.
    std::stable_sort(opaque.begin(), opaque.end(), [](const DrawItem& a, const DrawItem& b) {
      return std::make_pair(a.gridSpacing > 0, a.mesh) < std::make_pair(b.gridSpacing > 0, b.mesh);
    });
    const size_t firstGrid = static_cast<size_t>(
        std::find_if(opaque.begin(), opaque.end(), [](const DrawItem& d) { return d.gridSpacing > 0; }) -
        opaque.begin());
    drawGroups(opaque, 0, firstGrid);
    drawBatch();
    drawGroups(opaque, firstGrid, opaque.size());
    gl.Enable(GL_BLEND);
    // Colour: over; alpha: the sum, so that translucent items mark their pixels for FXAA.
    gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE);
    gl.DepthMask(GL_FALSE);
    // Closed shapes show only their front faces (else back and front blend in stripes).
    // Consecutive items of one mesh go in one instanced call (instances draw in order).
    drawGroups(translucent, 0, translucent.size());
    gl.DepthMask(GL_TRUE);
    gl.Disable(GL_BLEND);
  }
};

OsmesaRenderer::OsmesaRenderer(int width, int height, const RendererOptions& options) {
  if (width <= 0 || height <= 0)
    throw InputError("renderer: frame size must be positive, got " + std::to_string(width) + "x" + std::to_string(height));
  impl_ = std::make_unique<Impl>();
  Impl& m = *impl_;
  m.width = width;
  m.height = height;
  m.options = options;
  m.gl.load(&OsmesaContext::procAddress);
  GLint maxSize = 0;
  m.gl.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  if (width > maxSize || height > maxSize)
    throw InputError("renderer: frame " + std::to_string(width) + "x" + std::to_string(height) +
                     " exceeds GL_MAX_RENDERBUFFER_SIZE " + std::to_string(maxSize));
  m.buildFramebuffers();
  m.buildPrograms();
  for (int l = 0; l < kLevels; ++l) {
    m.shapes[kSphere + l] = m.upload(makeSphere(kLevelSlices[l], std::max(4, kLevelSlices[l] / 2)));
    m.shapes[kCylinder + l] = m.upload(makeCylinder(kLevelSlices[l]));
  }
  m.shapes[kCone] = m.upload(makeCone(16));
  m.shapes[kQuad] = m.upload(makeQuad());
  m.createBatch();
  m.rgba.resize(static_cast<size_t>(width) * height * 4);
  // The frame background's bytes as the framebuffer stores them (one cleared pixel).
  m.gl.BindFramebuffer(GL_FRAMEBUFFER, m.samples > 1 ? m.outFbo : m.drawFbo);
  const Rgba& bg = options.frameBackground;
  m.gl.ClearColor(bg.r, bg.g, bg.b, 1);
  m.gl.Clear(GL_COLOR_BUFFER_BIT);
  m.gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  m.gl.ReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, m.frameBytes);
}

OsmesaRenderer::~OsmesaRenderer() {
  if (!impl_) return;
  Impl& m = *impl_;
  m.context.makeCurrent();
  auto release = [&](GpuMesh& g) {
    m.gl.DeleteBuffers(1, &g.vbo);
    m.gl.DeleteBuffers(1, &g.ebo);
    m.gl.DeleteBuffers(1, &g.instances);
    m.gl.DeleteVertexArrays(1, &g.vao);
  };
  for (auto& g : m.shapes) release(g);
  for (auto& [k, v] : m.fileMeshes) release(v.second);
  GLuint batchBuffers[] = {m.batch.vbo, m.batch.ebo, m.batch.instance};
  m.gl.DeleteBuffers(3, batchBuffers);
  m.gl.DeleteVertexArrays(1, &m.batch.vao);
  m.gl.DeleteProgram(m.surface.id);
  m.gl.DeleteProgram(m.grid.id);
  GLuint rbs[] = {m.drawColor, m.drawDepth, m.outColor}, fbs[] = {m.drawFbo, m.outFbo};
  m.gl.DeleteRenderbuffers(3, rbs);
  m.gl.DeleteFramebuffers(2, fbs);
}

int OsmesaRenderer::width() const { return impl_->width; }
int OsmesaRenderer::height() const { return impl_->height; }
int OsmesaRenderer::samples() const { return impl_->samples; }
bool OsmesaRenderer::fxaa() const { return impl_->fxaa; }
const RenderStats& OsmesaRenderer::lastStats() const { return impl_->stats; }

std::string OsmesaRenderer::glVersion() const {
  impl_->context.makeCurrent();
  auto str = [&](GLenum e) {
    const GLubyte* s = impl_->gl.GetString(e);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string();
  };
  return str(GL_VERSION) + " | " + str(GL_RENDERER);
}

void OsmesaRenderer::render(const std::vector<RenderView>& views, Image& out) {
  Impl& m = *impl_;
  GlApi& gl = m.gl;
  m.context.makeCurrent();
  m.stats = RenderStats{};
  const std::vector<Viewport> rects = m.drawnRects(views);
  const bool oneClear = Impl::oneClear(views, rects);
  gl.BindFramebuffer(GL_FRAMEBUFFER, m.drawFbo);
  gl.Disable(GL_SCISSOR_TEST);
  gl.Viewport(0, 0, m.width, m.height);
  const Scene* firstScene = rects.empty() ? nullptr : std::find_if(views.begin(), views.end(), [](const RenderView& v) {
    return v.scene != nullptr;
  })->scene;
  const Rgba& bg = oneClear && firstScene ? firstScene->background : m.options.frameBackground;
  gl.ClearColor(bg.r, bg.g, bg.b, 1);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.Enable(GL_DEPTH_TEST);
  gl.Enable(GL_SCISSOR_TEST);
  for (const RenderView& v : views) {
    if (!v.scene || v.viewport.width <= 0 || v.viewport.height <= 0) continue;
    m.renderView(v, !oneClear);
  }
  gl.Disable(GL_SCISSOR_TEST);
  // Only the rows holding views are read back; the others are the frame background.
  int top = m.height, bottom = 0;
  for (const Viewport& r : rects) top = std::min(top, r.y), bottom = std::max(bottom, r.y + r.height);
  if (top >= bottom) top = bottom = 0;
  if (top != m.readTop || bottom != m.readBottom) {
    for (size_t i = 0; i < m.rgba.size(); i += 4) std::memcpy(&m.rgba[i], m.frameBytes, 4);
    m.readTop = top, m.readBottom = bottom;
  }
  // Resolve the samples into the single-sampled target, then read the frame back (GL rows
  // run bottom-up).
  GLuint readFbo = m.drawFbo;
  if (m.samples > 1) {
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, m.drawFbo);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, m.outFbo);
    gl.BlitFramebuffer(0, 0, m.width, m.height, 0, 0, m.width, m.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    readFbo = m.outFbo;
  }
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, readFbo);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  if (bottom > top)
    gl.ReadPixels(0, m.height - bottom, m.width, bottom - top, GL_RGBA, GL_UNSIGNED_BYTE,
                  &m.rgba[static_cast<size_t>(m.height - bottom) * m.width * 4]);
  const GLenum err = gl.GetError();
  if (err != GL_NO_ERROR) throw std::runtime_error("OpenGL error " + std::to_string(err) + " while rendering");
  if (oneClear)
    for (int y = top; y < bottom; ++y) m.restoreFrameBackground(y, rects);
  if (out.width != m.width || out.height != m.height) out = Image(m.width, m.height);
  // Rows without views: the frame background; RGBA bottom-up -> RGB top-down: 4-byte
  // copies, each overwriting the previous alpha.
  const size_t rowBytes = static_cast<size_t>(m.width) * 3;
  int filled = -1;  // a row already holding the background
  for (int y = 0; y < m.height; ++y) {
    if (y >= top && y < bottom) continue;
    uint8_t* dst = out.pixel(0, y);
    if (filled >= 0) {
      std::memcpy(dst, out.pixel(0, filled), rowBytes);
      continue;
    }
    for (int x = 0; x < m.width; ++x) std::memcpy(dst + 3 * x, m.frameBytes, 3);
    filled = y;
  }
  for (int y = top; y < bottom; ++y) {
    const unsigned char* src = &m.rgba[static_cast<size_t>(m.height - 1 - y) * m.width * 4];
    uint8_t* dst = out.pixel(0, y);
    for (int x = 0; x + 1 < m.width; ++x) std::memcpy(dst + 3 * x, src + 4 * x, 4);
    std::memcpy(dst + 3 * (m.width - 1), src + 4 * (m.width - 1), 3);
  }
  // FXAA over each view (the alpha channel marks the pixels it may change).
  if (m.fxaa)
    for (const RenderView& v : views)
      if (v.scene) gaitapp::fxaa(m.rgba.data(), v.viewport, out, m.fxaaWork);
}

Image OsmesaRenderer::render(const Scene& scene) {
  Image out;
  render({RenderView{&scene, scene.camera, Viewport{0, 0, width(), height()}}}, out);
  return out;
}

}  // namespace gaitapp
