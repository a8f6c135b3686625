// The contract between the C++ renderer and every shader, written once and included by both
// sides (GLSL: #include "common/abi.h", through common/blocks.glsl; C++: base/shader_abi.h):
// the limits, the block bindings, the sampler units, the vertex attributes, the named values
// of light types, mirror modes and debug views, and the std140 uniform blocks. The renderer
// fills each block once per view (View, Lights, Shadow) or per material and binds it by binding
// point; shaders only read. Offsets are checked in src/base/shader_abi.h at compile time and
// against every linked program by tests/gl/test_gl_blocks.cpp; scripts/check-abi fails if any
// of these facts is written anywhere else.
//
// Both languages: #define, #ifdef, // comments, and struct bodies whose members are GLSL types
// (C++ takes them from glm). No #include here: the shader preprocessor would splice it.
#ifndef SHADELAB_ABI_H
#define SHADELAB_ABI_H

// Limits.
#define SHADELAB_MAX_LIGHTS 8                                // lights a frame draws with
#define SHADELAB_MAX_SHADOW_LAYERS (6 * SHADELAB_MAX_LIGHTS)  // six per point light, else one
#define SHADELAB_FUR_HISTORY 20  // fur: the poses kept, now and the steps before (slide 59)

// Uniform block binding points, the same for every program (bound by name after linking:
// GLSL 330 and GLSL ES 3.00 have no binding qualifier).
#define SHADELAB_BINDING_VIEW 0
#define SHADELAB_BINDING_LIGHTS 1
#define SHADELAB_BINDING_MATERIAL 2
#define SHADELAB_BINDING_SHADOW 3

// Texture units, one sampler type per unit, the same for every program (by sampler name).
#define SHADELAB_UNIT_PIXELS 0          // sampler2D pixels: the material's texture (sRGB)
#define SHADELAB_UNIT_ENVIRONMENT 1     // samplerCube environment: the sky, linear HDR
#define SHADELAB_UNIT_REFLECTION 2      // sampler2D reflection: a mirror's reflected scene
#define SHADELAB_UNIT_NORMAL_MAP 3      // sampler2D normalMap
#define SHADELAB_UNIT_STRANDS 4         // sampler2D strands: fur's strand lengths
#define SHADELAB_UNIT_EMISSIVE 5        // sampler2D emissiveMap (sRGB)
#define SHADELAB_UNIT_SHADOW_MAPS 6     // sampler2DArrayShadow shadowMaps
#define SHADELAB_UNIT_SHADOW_DEPTHS 7   // sampler2DArray shadowDepths
#define SHADELAB_UNIT_SCENE_SAMPLES 8   // sampler2DMS sceneSamples: the MSAA resolve's input
#define SHADELAB_UNIT_WHITE 9           // sampler2D: white, for a custom shader's map the material lacks
#define SHADELAB_UNIT_CHANNEL0 10       // sampler2D: a screen pass's channels, 10 to 13 (iChannel0-3)
#define SHADELAB_UNIT_RECORDS 14        // sampler2DArray shadelabRecords: the tracer's hit records
#define SHADELAB_UNIT_KEYBOARD 15       // sampler2D iKeyboard: the keys, 256x4 (a screen pass's)

// Vertex attribute locations.
#define SHADELAB_ATTRIBUTE_POSITION 0  // vec3 vPosition, model space
#define SHADELAB_ATTRIBUTE_NORMAL 1    // vec3 vNormal
#define SHADELAB_ATTRIBUTE_UV 2        // vec2 vUV
#define SHADELAB_ATTRIBUTE_TANGENT 3   // vec4 vTangent: xyz dp/du, w handedness
#define SHADELAB_ATTRIBUTE_COLOR 4     // vec4 vColor: linear RGBA, (1, 1, 1, 1) where none
#define SHADELAB_ATTRIBUTE_BITANGENT 5  // vec3: w cross(N, T), where the mesh has tangents

// Light::type.
#define SHADELAB_LIGHT_POINT 0
#define SHADELAB_LIGHT_SPOT 1
#define SHADELAB_LIGHT_DIRECTIONAL 2

// How a planar mirror's surface is drawn (SHADELAB_MIRROR_MODE in shaders/mirror.frag).
#define SHADELAB_MIRROR_BLENDED 0  // blended over the stencil reflection
#define SHADELAB_MIRROR_TEXTURE 1  // mixed with the reflection texture
#define SHADELAB_MIRROR_SURFACE 2  // the surface alone (seen from behind)

// ViewBlock::debugView, and SHADELAB_DEBUG_VIEW in the surface entry point.
#define SHADELAB_DEBUG_SHADED 0
#define SHADELAB_DEBUG_NORMALS 1
#define SHADELAB_DEBUG_TANGENTS 2
#define SHADELAB_DEBUG_HANDEDNESS 3
#define SHADELAB_DEBUG_UVS 4

// The tracer's hit records (trace/records.h writes them, raster/pass_records.h runs a material's
// own shader on them through common/entry.glsl): one hit of a surface entry-point material a
// record, SHADELAB_RECORD_TEXELS(lights) RGBA32F texels in a row. The records' texture array
// holds a batch's records one after another: texel k of record i at place t = i * texels + k,
// which is x = t % SHADELAB_RECORD_WIDTH, y = (t / SHADELAB_RECORD_WIDTH) % SHADELAB_RECORD_ROWS
// of layer t / (SHADELAB_RECORD_WIDTH * SHADELAB_RECORD_ROWS). Record i's shaded color comes back
// at x = i % SHADELAB_RECORD_WIDTH, y = i / SHADELAB_RECORD_WIDTH of the target.
#define SHADELAB_RECORD_POSITION 0   // xyz: world position; w: 1 where the front face was hit
#define SHADELAB_RECORD_NORMAL 1     // xyz: the interpolated normal, the mesh's side; w: uv.x
#define SHADELAB_RECORD_VIEW 2       // xyz: unit, back along the ray (toward the eye); w: uv.y
#define SHADELAB_RECORD_TANGENT 3    // xyz: the interpolated tangent, w its handedness; 0 without
#define SHADELAB_RECORD_COLOR 4      // the vertex color, linear RGBA; white where the mesh has none
#define SHADELAB_RECORD_FOOTPRINT 5  // xy, zw: d uv across the sample's footprint, its two axes
// Then the lights that are on, in the lights block's order, as LightSample has them: a texel
// each, (L, d2); then a texel each two: light 2j's (cone, visibility) in xy, light 2j + 1's in
// zw. (The record holds what the vertex stage gives a fragment: the triangle's own normal is
// not among it, and only the front flag is taken from it.)
#define SHADELAB_RECORD_LIGHTS 6
#define SHADELAB_RECORD_LIGHT(i) (SHADELAB_RECORD_LIGHTS + (i))
#define SHADELAB_RECORD_SHADOW(lights, i) (SHADELAB_RECORD_LIGHTS + (lights) + (i) / 2)
#define SHADELAB_RECORD_TEXELS(lights) (SHADELAB_RECORD_LIGHTS + (lights) + ((lights) + 1) / 2)
#define SHADELAB_RECORD_WIDTH 1024  // records a row of a batch
#define SHADELAB_RECORD_ROWS 128    // rows a batch: at most 131072 records a draw

#ifdef __cplusplus
// The variants the renderer compiles a program with, each a #define given before the program's
// text (docs/shaders.md): the shaders test the names (#ifdef SHADELAB_SPECULAR ...), C++ gives
// them as shadelab::variant::specular, ..., so that a misspelt one does not compile.
// scripts/check-abi refuses such a name written as a string anywhere else, and a name the
// shaders test that no variant or shader defines.
namespace shadelab::variant {
inline constexpr const char* specular = "SHADELAB_SPECULAR";  // 1: Blinn-Phong, 0: Phong
inline constexpr const char* fresnel = "SHADELAB_FRESNEL";  // 1: Schlick's Fresnel
inline constexpr const char* glossy = "SHADELAB_GLOSSY";  // envmap: a blurred reflection
inline constexpr const char* transmission = "SHADELAB_TRANSMISSION";  // envmap: refraction
inline constexpr const char* normalMap = "SHADELAB_NORMAL_MAP";  // normalmap: a map is bound
inline constexpr const char* normalChannels = "SHADELAB_NORMAL_CHANNELS";  // 2 or 3
inline constexpr const char* normalDecode = "SHADELAB_NORMAL_DECODE";  // 0 exact, 1 slide 47's
inline constexpr const char* normalGreenDown = "SHADELAB_NORMAL_GREEN_DOWN";  // 1: a DirectX map
inline constexpr const char* mirrorMode = "SHADELAB_MIRROR_MODE";  // SHADELAB_MIRROR_*
inline constexpr const char* shadows = "SHADELAB_SHADOWS";  // the shadow maps are looked up
inline constexpr const char* softShadows = "SHADELAB_SOFT_SHADOWS";  // as area lights
inline constexpr const char* lightTypes = "SHADELAB_LIGHT_TYPES";  // a spot or a sun is on
inline constexpr const char* lightCount = "SHADELAB_LIGHT_COUNT";  // the lights the loops run over
inline constexpr const char* emission = "SHADELAB_EMISSION";  // the material gives off light
inline constexpr const char* vertexTangent = "SHADELAB_VERTEX_TANGENT";  // `tangent` written
inline constexpr const char* debugView = "SHADELAB_DEBUG_VIEW";  // SHADELAB_DEBUG_*
inline constexpr const char* samples = "SHADELAB_SAMPLES";  // resolve.frag: the samples a pixel
inline constexpr const char* skyLevel0 = "SHADELAB_SKY_LEVEL0";  // sky.frag: mip level 0 alone
// The surface entry point reads its surface and lights from the tracer's records
// (SHADELAB_RECORD_*) instead of the vertex stage and the shadow maps.
inline constexpr const char* traceRecords = "SHADELAB_TRACE_RECORDS";
// ... and with shadelabProbeLight >= 0 writes that light's brdf alone (`probe`).
inline constexpr const char* traceProbe = "SHADELAB_TRACE_PROBE";
}  // namespace shadelab::variant

// The samplers the renderer binds, each by its name at its unit, and the uniform blocks by
// their names at their bindings (the blocks are declared below).
namespace shadelab::abi {
struct NamedSlot {
  const char* name;
  int slot;
};
inline constexpr NamedSlot kSamplers[] = {{"pixels", SHADELAB_UNIT_PIXELS},
                                          {"environment", SHADELAB_UNIT_ENVIRONMENT},
                                          {"reflection", SHADELAB_UNIT_REFLECTION},
                                          {"normalMap", SHADELAB_UNIT_NORMAL_MAP},
                                          {"strands", SHADELAB_UNIT_STRANDS},
                                          {"emissiveMap", SHADELAB_UNIT_EMISSIVE},
                                          {"shadowMaps", SHADELAB_UNIT_SHADOW_MAPS},
                                          {"shadowDepths", SHADELAB_UNIT_SHADOW_DEPTHS},
                                          {"sceneSamples", SHADELAB_UNIT_SCENE_SAMPLES},
                                          {"shadelabRecords", SHADELAB_UNIT_RECORDS}};
inline constexpr NamedSlot kBlocks[] = {{"ViewBlock", SHADELAB_BINDING_VIEW},
                                        {"LightsBlock", SHADELAB_BINDING_LIGHTS},
                                        {"MaterialBlock", SHADELAB_BINDING_MATERIAL},
                                        {"ShadowBlock", SHADELAB_BINDING_SHADOW}};
}  // namespace shadelab::abi

// C++: a struct with default member values, explicit padding where std140 leaves a gap, in
// namespace shadelab::abi (base/shader_abi.h names the glm types first).
#define SHADELAB_BLOCK(name) struct name
#define SHADELAB_INIT(value) = value
#define SHADELAB_PAD(name, count) int name[count] = {};
namespace shadelab::abi {
#else
#define SHADELAB_BLOCK(name) layout(std140) uniform name
#define SHADELAB_INIT(value)
#define SHADELAB_PAD(name, count)
#endif

// The uniform blocks. A program that reads none of them (the shadow maps' depth pass) defines
// SHADELAB_ABI_NO_BLOCKS before including this file: std140 blocks are active whether read or
// not, and WebGL2 refuses a draw while an active block has no buffer bound.
#if defined(__cplusplus) || !defined(SHADELAB_ABI_NO_BLOCKS)
// Per view: the direct one, or a mirror's reflected one.
SHADELAB_BLOCK(ViewBlock) {
  mat4 viewMatrix SHADELAB_INIT(mat4(1.0f));    // world to eye space
  mat4 projection SHADELAB_INIT(mat4(1.0f));    // eye to clip space
  mat4 viewProj SHADELAB_INIT(mat4(1.0f));      // world to clip space
  mat4 skyTransform SHADELAB_INIT(mat4(1.0f));  // clip space to world direction: inverse(
                                                // projection * the view's rotation)
  vec4 clipPlane SHADELAB_INIT(vec4(0.0f, 0.0f, 0.0f, 1.0f));  // world space; the mirror pass
                                                // cuts what lies in front of the mirror
  vec3 cameraPos SHADELAB_INIT(vec3(0.0f));     // the eye, world space
  float time SHADELAB_INIT(0.0f);               // seconds: the time the scene was posed at
  vec2 viewportSize SHADELAB_INIT(vec2(1.0f));  // pixels
  float environmentIntensity SHADELAB_INIT(0.0f);  // multiplies the sky (0: no sky)
  float environmentSize SHADELAB_INIT(1.0f);       // texels a cube face side
  int debugView SHADELAB_INIT(SHADELAB_DEBUG_SHADED);  // SHADELAB_DEBUG_*
  SHADELAB_PAD(pad, 3)
};

// A light as std140 lays out its struct: each vec3 on a 16-byte boundary, a scalar after it.
struct Light {
  vec3 position SHADELAB_INIT(vec3(0.0f));  // world space (mirrored in a mirror's view)
  int type SHADELAB_INIT(SHADELAB_LIGHT_POINT);  // SHADELAB_LIGHT_*
  vec3 color SHADELAB_INIT(vec3(0.0f));     // diffuse intensity, the scene's exposure included
  float cosOuter SHADELAB_INIT(0.0f);       // spot: cos of the cone's outer half-angle
  vec3 specular SHADELAB_INIT(vec3(0.0f));  // specular intensity (slide 34), exposure included
  float cosInner SHADELAB_INIT(1.0f);       // spot: cos of the angle within which it is whole
  vec3 direction SHADELAB_INIT(vec3(0.0f, -1.0f, 0.0f));  // unit, world space: a spot's axis,
                                            // or where a directional light travels
  SHADELAB_PAD(pad, 1)
};

SHADELAB_BLOCK(LightsBlock) {
  Light lights[SHADELAB_MAX_LIGHTS];  // the lights that are on; lights[0] black when none is
  vec3 ambient SHADELAB_INIT(vec3(0.0f));  // a surface reflects it with its diffuse color
  int lightCount SHADELAB_INIT(0);
};

// Per material: the drawn node's. Bools are ints (std140 has 4-byte bools only in GLSL).
SHADELAB_BLOCK(MaterialBlock) {
  vec3 materialColor SHADELAB_INIT(vec3(1.0f));  // diffuse color; multiplies the texture
  float shininess SHADELAB_INIT(32.0f);          // Phong's alpha
  vec3 specularColor SHADELAB_INIT(vec3(0.0f));  // Phong's specular color
  float reflectivity SHADELAB_INIT(0.0f);        // reflectance at normal incidence (F0)
  vec3 furGravity SHADELAB_INIT(vec3(0.0f));  // fur: world-space bend at the tips, growing as h^2
  float shellOffset SHADELAB_INIT(0.0f);      // fur: model-space distance between shells
  float transmission SHADELAB_INIT(0.0f);  // 0: opaque, 1: all the unreflected light refracted
  float ior SHADELAB_INIT(1.5f);           // index of refraction
  float glossiness SHADELAB_INIT(0.0f);    // 0: sharp; else the exponent of the reflection's lobe
  int blinnPhong SHADELAB_INIT(0);         // 1: (N.H)^alpha instead of (L.R)^alpha
  int fresnel SHADELAB_INIT(0);            // 1: Schlick's Fresnel from reflectivity
  int hasNormalMap SHADELAB_INIT(0);
  int normalMapChannels SHADELAB_INIT(3);  // 3, or 2 with z rebuilt (slide 48)
  int normalDecode SHADELAB_INIT(0);       // 0: x/127.5 - 1 (exact), 1: x/128 - 1 (slide 47)
  int normalGreenDown SHADELAB_INIT(0);    // 1: DirectX maps, green points down the image
  float normalStrength SHADELAB_INIT(1.0f);  // scales the map's x and y
  int shellCount SHADELAB_INIT(1);           // fur: shells, skin included
  int lagShells SHADELAB_INIT(4);            // fur: shell i takes the pose i / lagShells ago
  float strandScale SHADELAB_INIT(8.0f);     // fur: strand texture repeats per UV unit
  float rootShade SHADELAB_INIT(0.35f);      // fur: brightness at the roots
  SHADELAB_PAD(pad, 2)
  vec3 emissiveColor SHADELAB_INIT(vec3(0.0f));  // light given off, times the map; unlit
  int hasEmissiveMap SHADELAB_INIT(0);           // 1: emissiveMap is bound
};

// Per view: where the shadow maps are and how to look them up (common/shadows.glsl).
SHADELAB_BLOCK(ShadowBlock) {
  mat4 shadowMatrix[SHADELAB_MAX_SHADOW_LAYERS];  // the maps' world to each layer's clip space
  mat4 shadowToLightWorld SHADELAB_INIT(mat4(1.0f));  // this view's world to the maps' (a
                                                      // mirror's reflection)
  vec4 shadowLight[SHADELAB_MAX_LIGHTS];  // xyz: the light's position in the maps' world;
                                          // w: its first layer, -1 without a map
  vec4 shadowTexel[SHADELAB_MAX_LIGHTS];  // x: a texel's world size (at distance 1 for a
                                          // perspective map); y: 1 for an orthographic map
  vec4 shadowArea[SHADELAB_MAX_LIGHTS];   // soft shadows: x, the light's size K in the
                                          // penumbra's radius in texels (0: a point light);
                                          // y, z: the map's near and far; w: the nearest
                                          // caster's depth
  int shadowsOn SHADELAB_INIT(0);
  float shadowBias SHADELAB_INIT(1.0f);          // texels, toward the light
  float shadowNormalOffset SHADELAB_INIT(1.0f);  // texels, along the normal
  int shadowPcfRadius SHADELAB_INIT(1);          // (2r + 1)^2 taps, each a 2x2 comparison
};
#endif  // the uniform blocks

#ifdef __cplusplus
}  // namespace shadelab::abi
#endif
#undef SHADELAB_BLOCK
#undef SHADELAB_INIT
#undef SHADELAB_PAD

#endif  // SHADELAB_ABI_H
