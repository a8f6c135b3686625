// The exercises' starters (app/exercises.h).
#include "app/exercises.h"

namespace shadelab {

namespace {

constexpr const char* kDiffuseVertex = R"(#version 330 core
// {name}.vert, exercise "diffuse" (slides 25-27): the vertex stage. Two matrices: one to the
// screen, one to world space, where the light is. `shadelab check {name}.frag --vertex
// {name}.vert --as diffuse --lecture` says what is still missing.
layout(location = 0) in vec3 vPosition;  // model space
layout(location = 1) in vec3 vNormal;
layout(location = 2) in vec2 vUV;

uniform mat4 transform;      // model -> screen (clip space)
uniform mat4 toWorld;        // model -> world
uniform mat3 normalToWorld;  // the inverse transpose of toWorld: for normals

out vec4 worldPos;  // world space
out vec4 normal;    // world space
out vec2 uv;

void main() {{
  gl_Position = transform * vec4(vPosition, 1.0);
  // TODO (slide 25): the position in world space, where the light is: toWorld times it.
  worldPos = vec4(vPosition, 1.0);
  // TODO (slide 25, and its footnote): the normal in world space. toWorld is right for a
  // rotation and a uniform scale only; normalToWorld for every matrix.
  normal = vec4(vNormal, 0.0);
  uv = vUV;
}}
)";

constexpr const char* kDiffuseFragment = R"(#version 330 core
// {name}.frag, exercise "diffuse" (slides 25-27): a point light in world space, its
// irradiance falling as 1/d^2, Lambert's cosine. Each TODO is one or two lines of slide 27.
in vec4 worldPos;  // world space
in vec4 normal;    // world space, shortened by interpolation
in vec2 uv;

uniform sampler2D pixels;  // the material's texture: its color (sRGB, decoded)
uniform vec3 lightPos;     // world space
uniform vec3 lightColor;   // slide 27's vec3(10, 10, 8), times the scene's exposure

out vec4 outputColor;

void main() {{
  vec3 albedo = texture(pixels, uv).rgb;
  // TODO (slide 27): L, toward the light from this point, and dist, how far the light is. (Not
  // L.length(): in GLSL that is the number of components.)
  vec3 L = vec3(0.0, 1.0, 0.0);
  float dist = 1.0;
  // TODO (slide 27): a point light's attenuation: irradiance falls as 1 / d^2.
  float attenuation = 1.0;
  // TODO (slide 26): N, the unit normal (renormalized after interpolation), turned toward the
  // viewer on a back face (gl_FrontFacing is false there).
  vec3 N = vec3(0.0, 1.0, 0.0);
  // TODO (slide 26): Lambert's cosine, never below 0.
  float cosine = 1.0;
  outputColor = vec4(albedo * cosine * attenuation * lightColor, 1.0);
}}
)";

constexpr const char* kPhongFragment = R"(#version 330 core
// {name}.frag, exercise "phong" (slides 31-35): Phong's brdf on shadelab's surface entry point
// (common/entry.glsl), which builds the Surface s (s.normal toward the viewer, s.view toward the
// eye, s.albedo), adds the ambient light, and for each light adds brdf(s, l) / d^2 with its cone
// and shadow. l.L: unit, toward the light; l.color, l.specular: the light's diffuse and
// specular intensities. From the material: specularColor, shininess (common/blocks.glsl).
// `shadelab check {name}.frag --as phong --lecture` says what is still missing.
#include "common/entry.glsl"

vec3 brdf(Surface s, LightSample l) {{
  // TODO (slide 33): the diffuse term: the albedo times the light's color times the cosine of
  // the angle between the normal and the light, never below 0.
  vec3 diffuse = vec3(0.0);
  // TODO (slide 34): R, the light's direction mirrored about the normal (GLSL's reflect takes
  // the incoming direction, -L).
  vec3 R = s.normal;
  // TODO (slide 34): the specular term: the material's specular color times the light's
  // specular intensity times (R.V)^shininess, R.V never below 0; none where N.L <= 0.
  vec3 specular = vec3(0.0);
  return diffuse + specular;
}}
)";

}  // namespace

const std::vector<Exercise>& exercises() {
  static const std::vector<Exercise> list = {
      {"diffuse", "25-27", kDiffuseVertex, kDiffuseFragment},
      {"phong", "31-35", "", kPhongFragment},
  };
  return list;
}

}  // namespace shadelab
