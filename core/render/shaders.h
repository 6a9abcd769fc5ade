#pragma once
// Internal to core/render: the GLSL 3.30 sources of the OSMesa renderer (instanced; each
// primitive's model matrix, normal matrix and material are per-instance attributes, so a
// view is a handful of draw calls: llvmpipe's cost is per draw and per instance).

namespace gaitapp::shaders {

/// Vertex attribute layout shared by both programs: 0 position, 1 normal, 2-5 model
/// matrix, 6-8 normal matrix, 9 colour, 10 params (ambient, grid spacing m, -, -), 11 grid
/// colour. Uniforms: uViewProj, uEye, uKey, uFill (world, unit light directions).
extern const char* const kSurfaceVertex;
/// Two-sided Blinn-Phong per fragment with a key and a fill light fixed to the camera.
extern const char* const kSurfaceFragment;
/// Ground grids (flat quads): the lighting is evaluated per vertex (exact for a plane lit
/// by directional lights), the antialiased grid lines per fragment; writes alpha 0 where
/// opaque so that FXAA leaves the grid alone (core/render/fxaa.h).
extern const char* const kGridVertex;
extern const char* const kGridFragment;

}  // namespace gaitapp::shaders
