#include "core/render/shaders.h"

namespace gaitapp::shaders {

// Instanced attributes in, world position and normal out; flat material.
#define GAITAPP_SURFACE_INPUTS            \
  "#version 330 core\n"                   \
  "layout(location = 0) in vec3 aPos;\n"    \
  "layout(location = 1) in vec3 aNormal;\n" \
  "layout(location = 2) in mat4 iModel;\n"  \
  "layout(location = 6) in mat3 iNormal;\n" \
  "layout(location = 9) in vec4 iColor;\n"  \
  "layout(location = 10) in vec4 iParams;\n" \
  "layout(location = 11) in vec4 iGridColor;\n" \
  "uniform mat4 uViewProj;\n"               \
  "uniform vec3 uEye;\n"                    \
  "uniform vec3 uKey;\n"                    \
  "uniform vec3 uFill;\n"

// Two-sided Blinn-Phong: n, v unit; returns (ambient + diffuse, specular).
#define GAITAPP_LIGHTING                                                         \
  "vec2 light(vec3 n, vec3 v, float ambient) {\n"                               \
  "  if (dot(n, v) < 0.0) n = -n;\n"                                            \
  "  float diffuse = 0.65 * max(dot(n, uKey), 0.0) + 0.25 * max(dot(n, uFill), 0.0);\n" \
  "  float h = max(dot(n, normalize(uKey + v)), 0.0);\n"                        \
  "  float h2 = h * h, h4 = h2 * h2, h8 = h4 * h4, h32 = h8 * h8 * h8 * h8;\n"  \
  "  return vec2(ambient + diffuse, 0.25 * h32 * h8);\n"                        \
  "}\n"

const char* const kSurfaceVertex = GAITAPP_SURFACE_INPUTS R"(
out vec3 vPos;
out vec3 vNormal;
flat out vec4 vColor;
flat out float vAmbient;
void main() {
  vec4 w = iModel * vec4(aPos, 1.0);
  vPos = w.xyz;
  vNormal = iNormal * aNormal;
  vColor = iColor;
  vAmbient = iParams.x;
  gl_Position = uViewProj * w;
}
)";

const char* const kSurfaceFragment = "#version 330 core\n"
                                     "uniform vec3 uEye;\n"
                                     "uniform vec3 uKey;\n"
                                     "uniform vec3 uFill;\n" GAITAPP_LIGHTING R"(
in vec3 vPos;
in vec3 vNormal;
flat in vec4 vColor;
flat in float vAmbient;
out vec4 fragColor;
void main() {
  vec2 l = light(normalize(vNormal), normalize(uEye - vPos), vAmbient);
  // Alpha: the blending weight of translucent items, 1 for opaque ones.
  fragColor = vec4(vColor.rgb * l.x + vec3(l.y), vColor.a);
}
)";

const char* const kGridVertex = GAITAPP_SURFACE_INPUTS GAITAPP_LIGHTING R"(
out vec2 vGround;
out vec2 vLight;
flat out vec4 vColor;
flat out vec4 vGridColor;
void main() {
  vec4 w = iModel * vec4(aPos, 1.0);
  vGround = w.xz / iParams.y;
  vLight = light(normalize(iNormal * aNormal), normalize(uEye - w.xyz), iParams.x);
  vColor = iColor;
  vGridColor = iGridColor;
  gl_Position = uViewProj * w;
}
)";

const char* const kGridFragment = R"(#version 330 core
in vec2 vGround;
in vec2 vLight;
flat in vec4 vColor;
flat in vec4 vGridColor;
out vec4 fragColor;
void main() {
  // Lines along ground x and z every grid spacing, one pixel wide, antialiased.
  vec2 g = abs(fract(vGround - 0.5) - 0.5) / fwidth(vGround);
  float line = 1.0 - min(min(g.x, g.y), 1.0);
  vec3 base = mix(vColor.rgb, vGridColor.rgb, line * vGridColor.a);
  fragColor = vec4(base * vLight.x + vec3(vLight.y), vColor.a == 1.0 ? 0.0 : vColor.a);
}
)";

#undef GAITAPP_SURFACE_INPUTS
#undef GAITAPP_LIGHTING

}  // namespace gaitapp::shaders
