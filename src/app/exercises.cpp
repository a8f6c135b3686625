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

constexpr const char* kNormalMapFragment = R"(#version 330 core
// {name}.frag, exercise "normalmap" (slides 46-50): a normal looked up in a texture, stored in
// tangent space, taken to world space by the interpolated frame, Phong-lit. The surface entry
// point (common/entry.glsl) builds the Surface s with its frame (s.tangent, s.bitangent, both
// unit, the bitangent already signed by the tangent's handedness) and calls surface() first.
// `shadelab check {name}.frag --as normalmap --lecture` says what is still missing.
#define SHADELAB_SURFACE_HOOK
#include "common/entry.glsl"
#include "common/phong_brdf.glsl"

uniform sampler2D normalMap;  // the map, linear: RGB8, or RG8 (two channels, slide 48)

// The material's settings: compiled in where the renderer draws the normalmap technique with
// this file (`check`), else read from the material block (a custom material: {name}.json).
#ifdef SHADELAB_NORMAL_MAP
#define NORMAL_MAP_ON (SHADELAB_NORMAL_MAP != 0)
#define NORMAL_TWO_CHANNELS (SHADELAB_NORMAL_CHANNELS == 2)
#define NORMAL_GREEN_DOWN (SHADELAB_NORMAL_GREEN_DOWN != 0)  // DirectX's maps: green points down
#else
#define NORMAL_MAP_ON (hasNormalMap != 0)
#define NORMAL_TWO_CHANNELS (normalMapChannels == 2)
#define NORMAL_GREEN_DOWN (normalGreenDown != 0)
#endif

vec3 tangentSpaceNormal(vec2 uv) {{
  vec3 texel = texture(normalMap, uv).rgb;  // each channel a byte / 255, in 0..1
  // TODO (slide 47): the texel as a direction: each byte x stands for x / 127.5 - 1, in -1..1.
  vec3 n = vec3(0.0, 0.0, 1.0);
  // TODO (slide 48): a two-channel map holds x and y alone: z follows from x^2 + y^2 + z^2 = 1.
  // TODO: a green-down map's y points the other way.
  // TODO: normalStrength (the material's) scales the bumps' slope: x and y, not z.
  return normalize(n);
}}

void surface(inout Surface s) {{
  if (!NORMAL_MAP_ON || dot(s.tangent, s.tangent) == 0.0) return;  // no map, or no frame
  vec3 n = tangentSpaceNormal(s.uv);
  // TODO (slide 50): n in world space, N' = x T + y B + z N, with the front face's normal (on a
  // back face s.normal was turned toward the viewer: frontNormal(s) is the front's); then turned
  // toward the viewer again on a back face (s.frontFacing).
  s.normal = s.normal + 0.0 * n;
}}
)";

constexpr const char* kEnvmapFragment = R"(#version 330 core
// {name}.frag, exercise "envmap" (slides 37-43): at the fragment we have V and N; reflect V
// about N and look the reflected direction up in the sky; Schlick's Fresnel mixes the reflection
// with the Phong-lit surface. The surface entry point (common/entry.glsl) lights the surface and
// hands it to shade(). `shadelab check {name}.frag --as envmap --lecture` says what is missing.
#define SHADELAB_OUTPUT_HOOK
#include "common/entry.glsl"
#include "common/phong_brdf.glsl"

uniform samplerCube environment;  // the sky, linear HDR

vec3 sky(vec3 direction) {{
  return texture(environment, direction).rgb * environmentIntensity;
}}

vec4 shade(Surface s, vec3 lit) {{
  // TODO (slides 37, 43): R, the direction toward the eye mirrored about the normal (GLSL's
  // reflect takes the incoming direction: from the eye, -s.view).
  vec3 R = s.normal;
  // TODO: the glass (transmission, the material's): through the surface along
  // refract(-s.view, s.normal, 1.0 / ior) (air to glass), mixed in by transmission.
  // TODO (Schlick): how much is reflected: reflectivity (F0) at normal incidence, rising to 1 at
  // grazing angles, F = F0 + (1 - F0) (1 - cos theta)^5 where the material asks for fresnel
  // (cos theta = N.V); F0 alone where it does not.
  float F = 0.0;
  return vec4(mix(lit, sky(R), F) + emission(s.uv), 1.0);
}}
)";

constexpr const char* kFurVertex = R"(#version 330 core
// {name}.vert, exercise "fur" (slides 54-60): the mesh is drawn once per shell (all shells in
// one instanced draw: shell = shellBase + gl_InstanceID); shell i is the surface pushed out along
// its normal, posed where the object was a few frames ago, and bent by gravity at its tips.
// `shadelab check {name}.frag --vertex {name}.vert --as fur --lecture` says what is missing.
#include "common/blocks.glsl"

layout(location = SHADELAB_ATTRIBUTE_POSITION) in vec3 vPosition;  // model space
layout(location = SHADELAB_ATTRIBUTE_NORMAL) in vec3 vNormal;
layout(location = SHADELAB_ATTRIBUTE_UV) in vec2 vUV;

// [k]: model to world space k frames ago ([0]: now): slide 59's prevMat ring.
uniform mat4 pastToWorld[SHADELAB_FUR_HISTORY];
uniform int shellBase;  // the first shell of this draw
// From the material block: shellCount, shellOffset (the fur's length / shellCount, in model
// units), lagShells (shells per frame of lag), furGravity (world space).

out vec4 worldPos;  // world space
out vec4 normal;    // world space
out vec2 uv;
flat out int shell;

void main() {{
  shell = shellBase + gl_InstanceID;
  float h = float(shell) / float(shellCount);  // 0 at the skin, toward 1 at the tips
  // TODO (slide 59): the outer shells lag: shell i takes the pose of i / lagShells frames ago
  // (at most SHADELAB_FUR_HISTORY - 1).
  int past = 0;
  mat4 toWorld = pastToWorld[past];
  // TODO (slide 59): shell i stands i * shellOffset out along the normal (model space).
  worldPos = toWorld * vec4(vPosition, 1.0);
  // TODO (slide 60): gravity bends the tips most and the roots not at all: furGravity * h^2.
  normal = vec4(transpose(inverse(mat3(toWorld))) * vNormal, 0.0);
  uv = vUV;
  gl_Position = viewProj * worldPos;
  gl_ClipDistance[0] = dot(clipPlane, worldPos);  // a planar mirror's clip plane: leave it
}}
)";

constexpr const char* kFurFragment = R"(#version 330 core
// {name}.frag, exercise "fur" (slides 54-58): each texel of the strand texture holds how long
// its strand is (0..1 of the fur's length); shell i, at height h = i / shellCount, shows only
// where a strand reaches above it, so strands thin out toward their tips. The roots are darker:
// the fur shadows itself. `shadelab check {name}.frag --vertex {name}.vert --as fur --lecture`.
#include "common/lights.glsl"

in vec2 uv;
in vec4 normal;
in vec4 worldPos;
flat in int shell;

uniform sampler2D pixels;   // the fur's color
uniform sampler2D strands;  // strand length per texel; strandScale repeats it across the uvs

out vec4 outputColor;

void main() {{
  float h = float(shell) / float(shellCount);
  float alpha = 1.0;
  if (shell > 0) {{
    float strand = texture(strands, uv * strandScale).r;
    // TODO (slide 58): no strand reaches this shell here: discard the fragment.
    alpha = clamp((strand - h) * 12.0, 0.0, 1.0);  // soft tips
  }}
  vec3 N = normalize(normal.xyz) * (gl_FrontFacing ? 1.0 : -1.0);
  vec3 V = normalize(cameraPos - worldPos.xyz);
  vec3 albedo = texture(pixels, uv).rgb * materialColor;
  // TODO: the roots are darker: the albedo times rootShade at the skin (h = 0), rising to 1 at
  // the tips.
  outputColor = vec4(phong(worldPos.xyz, N, V, albedo), alpha);
}}
)";

// The fur exercise's materials: a fur teapot drawn with the starter's shells, a Phong floor.
constexpr const char* kFurMaterials =
    R"(    "mine": {{"technique": "fur", "vertex": "{name}.vert", "fragment": "{name}.frag",
             "color": [0.8, 0.77, 0.72], "specular": [0.08, 0.08, 0.08], "shininess": 12,
             "fur": {{"shells": 30, "length": 0.6, "strands": "strands", "strand_scale": 1,
                     "root_shade": 0.35, "gravity": [0, -0.08, 0], "lag_shells": 4}}}},
    "floor": {{"technique": "phong", "texture": "wood", "specular": [0.06, 0.06, 0.06]}})";

}  // namespace

const std::vector<Exercise>& exercises() {
  static const std::vector<Exercise> list = {
      {"diffuse", "25-27", kDiffuseVertex, kDiffuseFragment},
      {"phong", "31-35", "", kPhongFragment},
      {"normalmap", "46-50", "", kNormalMapFragment, R"("normal_map": "rivets",)",
       R"("textures": {"wood": {"procedural": "wood"},
    "rivets": {"procedural": "rivets-normals", "depth": 6, "srgb": false}},)"},
      {"envmap", "37-43", "", kEnvmapFragment, R"("reflectivity": 0.05, "fresnel": true,)",
       R"("environment": {},
  "textures": {"wood": {"procedural": "wood"}},)"},
      {"fur", "54-60", kFurVertex, kFurFragment, "",
       R"("textures": {"wood": {"procedural": "wood"},
    "strands": {"procedural": "strands", "srgb": false, "anisotropy": 1}},)",
       kFurMaterials, true},
  };
  return list;
}

}  // namespace shadelab
