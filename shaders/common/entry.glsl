// The surface entry point: a fragment shader that includes this file writes only
//
//   vec3 brdf(Surface s, LightSample l)   // what one light reflects toward the eye
//
// and this file's main() does the rest, the same way for every such shader: it builds the
// Surface (world position, a unit normal facing the viewer, the view vector, uv, albedo, vertex
// color, tangent frame), shows a debug view where the scene asks for one, starts from the
// ambient light, loops the lights that are on — each one's type (point, spot, directional), cone
// and shadow compiled in by the renderer — adding brdf(s, l) / l.d2 * l.cone * l.visibility, and
// writes the sum plus the material's emission. The shader may also write, each enabled by
// defining its name before including this file:
//
//   #define SHADELAB_SURFACE_HOOK  void surface(inout Surface s)   change the surface first
//                                  (a normal map, a procedural albedo; may discard)
//   #define SHADELAB_AMBIENT_HOOK  vec3 ambientLight(Surface s)     what the sum starts from
//                                  (default: ambient * s.albedo)
//   #define SHADELAB_OUTPUT_HOOK   vec4 shade(Surface s, vec3 lit)  the output from the lit sum
//                                  (default: vec4(lit + emission(s.uv), 1.0))
//
// docs/shaders.md has the whole contract; examples/toon.frag is one such shader.
#include "common/blocks.glsl"
#include "common/color.glsl"
#include "common/lights.glsl"
#include "common/surface.glsl"

#ifdef SHADELAB_TRACE_RECORDS
// The reference tracer's hits (common/abi.h: SHADELAB_RECORD_*), a fragment each: what the
// vertex stage would have interpolated, read from the hit's record under the same names, and
// each light as the tracer's shadow rays found it.
uniform sampler2DArray shadelabRecords;
vec2 uv;
vec4 normal;
vec4 worldPos;
vec4 tangent;
bool shadelabFrontFacing;
vec2 shadelabUvDx, shadelabUvDy;  // d uv across the sample's footprint: texture lookups' LOD
vec4 shadelabRecord(int k) {  // texel k of this fragment's record
  ivec2 at = ivec2(gl_FragCoord.xy);
  int t = (at.y * SHADELAB_RECORD_WIDTH + at.x) * SHADELAB_RECORD_TEXELS(SHADELAB_LIGHTS) + k;
  return texelFetch(shadelabRecords,
                    ivec3(t % SHADELAB_RECORD_WIDTH, (t / SHADELAB_RECORD_WIDTH) % SHADELAB_RECORD_ROWS,
                          t / (SHADELAB_RECORD_WIDTH * SHADELAB_RECORD_ROWS)),
                    0);
}
void shadelabReadRecord() {
  vec4 p = shadelabRecord(SHADELAB_RECORD_POSITION), n = shadelabRecord(SHADELAB_RECORD_NORMAL);
  vec4 v = shadelabRecord(SHADELAB_RECORD_VIEW), f = shadelabRecord(SHADELAB_RECORD_FOOTPRINT);
  worldPos = vec4(p.xyz, 1.0);
  shadelabFrontFacing = p.w > 0.5;
  normal = vec4(n.xyz, 0.0);
  uv = vec2(n.w, v.w);
  tangent = shadelabRecord(SHADELAB_RECORD_TANGENT);
  vertexColor = shadelabRecord(SHADELAB_RECORD_COLOR);
  shadelabUvDx = f.xy;
  shadelabUvDy = f.zw;
}
#ifdef SHADELAB_TRACE_PROBE
uniform int shadelabProbeLight;  // -1: the shading as traced; else this light's brdf alone
#endif
#define SHADELAB_FRONT_FACING shadelabFrontFacing
#define SHADELAB_VIEW_VECTOR shadelabRecord(SHADELAB_RECORD_VIEW).xyz
// A lookup over the footprint d uv (dx, dy): as a GPU's anisotropic filter takes it (at most 8
// taps along the longer axis, each at the level of the footprint's width over the taps).
vec4 shadelabFootprint(sampler2D s, vec2 p, vec2 dx, vec2 dy) {
  vec2 size = vec2(textureSize(s, 0));
  float a = length(dx * size), b = length(dy * size);
  vec2 major = a > b ? dx : dy;
  float longer = max(a, b), shorter = min(a, b);
  float taps = clamp(ceil(longer / max(shorter, 1e-6)), 1.0, 8.0);
  float lod = log2(max(longer / taps, 1e-6));
  vec4 sum = vec4(0.0);
  for (float i = 0.5; i < taps; i += 1.0) sum += textureLod(s, p + major * (i / taps - 0.5), lod);
  return sum / taps;
}
#define SHADELAB_ALBEDO_TEXEL shadelabFootprint(pixels, uv, shadelabUvDx, shadelabUvDy)
#else
in vec2 uv;        // interpolated texture coordinates
in vec4 normal;    // interpolated normal, world space
in vec4 worldPos;  // world space position of the fragment
#ifdef SHADELAB_VERTEX_TANGENT  // the renderer's, where the vertex stage is shaders/surface.vert
in vec4 tangent;                // world space; w: handedness
#endif
#define SHADELAB_FRONT_FACING gl_FrontFacing
#define SHADELAB_VIEW_VECTOR normalize(cameraPos - worldPos.xyz)
#define SHADELAB_ALBEDO_TEXEL texture(pixels, uv)
#endif

uniform sampler2D pixels;  // the material's texture (sRGB: decoded to linear on sampling)

out vec4 outputColor;

// The point being shaded, world space.
struct Surface {
  vec3 position;
  vec3 normal;        // unit; flipped on a back face, so that it faces the viewer's side
  vec3 view;          // unit, toward the eye
  vec2 uv;
  vec3 albedo;        // the texture times materialColor times the vertex color
  vec4 vertexColor;   // linear RGBA; white where the mesh has none
  vec3 tangent;       // unit, perpendicular to the normal (dp/du); 0 where the mesh has none
  vec3 bitangent;     // handedness * cross(the front face's normal, tangent)
  float handedness;   // +1, or -1 where the UVs are mirrored
  bool frontFacing;
};

// One light as it reaches the surface (common/lights.glsl: lightIncidence).
struct LightSample {
  int index;         // in lights[]
  int type;          // SHADELAB_LIGHT_POINT, _SPOT or _DIRECTIONAL
  vec3 L;            // unit, toward the light
  float d2;          // what the light is divided by here: the squared distance (directional: 1)
  float cone;        // a spot's cone, else 1
  float visibility;  // the shadow: 1 lit, 0 in shadow, between at the edges; 1 without shadows
  vec3 color;        // diffuse intensity (the scene's exposure included)
  vec3 specular;     // specular intensity
};

vec3 brdf(Surface s, LightSample l);
#ifdef SHADELAB_SURFACE_HOOK
void surface(inout Surface s);
#endif
#ifdef SHADELAB_AMBIENT_HOOK
vec3 ambientLight(Surface s);
#endif
#ifdef SHADELAB_OUTPUT_HOOK
vec4 shade(Surface s, vec3 lit);
#endif

// The front face's normal: the interpolated one, unit (interpolation shortens it).
vec3 frontNormal(Surface s) {
  return s.frontFacing ? s.normal : -s.normal;
}

// A tangent-space normal n (slide 50: N' = x T + y B + z N) in world space, facing the viewer.
vec3 tangentToWorld(Surface s, vec3 n) {
  vec3 mapped = normalize(n.x * s.tangent + n.y * s.bitangent + n.z * frontNormal(s));
  return s.frontFacing ? mapped : -mapped;
}

Surface shadelabSurface() {
  Surface s;
  s.frontFacing = SHADELAB_FRONT_FACING;
  vec3 N = normalize(normal.xyz);
  s.position = worldPos.xyz;
  s.normal = N * (s.frontFacing ? 1.0 : -1.0);  // the teapot is open: its inside is lit too
  s.view = SHADELAB_VIEW_VECTOR;
  s.uv = uv;
  s.vertexColor = vertexColor;
  s.albedo = SHADELAB_ALBEDO_TEXEL.rgb * materialColor * vertexColor.rgb;
#if defined(SHADELAB_VERTEX_TANGENT) || defined(SHADELAB_TRACE_RECORDS)
  // Interpolation bends the frame: make T perpendicular to N again; B follows from both.
  vec3 T = tangent.xyz - N * dot(N, tangent.xyz);
  float lengthT = length(T);
  s.tangent = lengthT > 1e-6 ? T / lengthT : vec3(0.0);
  s.handedness = tangent.w < 0.0 ? -1.0 : 1.0;
  s.bitangent = s.handedness * cross(N, s.tangent);
#else
  s.tangent = vec3(0.0);
  s.bitangent = vec3(0.0);
  s.handedness = 1.0;
#endif
  return s;
}

LightSample lightSample(int i, Surface s) {
  LightSample l;
  l.index = i;
  l.type = lights[i].type;
#ifdef SHADELAB_TRACE_RECORDS
  vec4 a = shadelabRecord(SHADELAB_RECORD_LIGHT(i));
  vec4 b = shadelabRecord(SHADELAB_RECORD_SHADOW(SHADELAB_LIGHTS, i));
  l.L = a.xyz;
  l.d2 = a.w;
  vec2 shadow = i % 2 == 0 ? b.xy : b.zw;
  l.cone = shadow.x;
  l.visibility = shadow.y;
#else
  l.cone = lightIncidence(i, s.position, l.L, l.d2);
  l.visibility = shadowVisibility(i, s.position, s.normal, l.L);
#endif
  l.color = lights[i].color;
  l.specular = lights[i].specular;
  return l;
}

// The debug views (ViewBlock::debugView, compiled in as SHADELAB_DEBUG_VIEW): vectors as the
// bytes a normal map would store them.
#ifdef SHADELAB_DEBUG_VIEW
vec3 debugColor(Surface s) {
#if SHADELAB_DEBUG_VIEW == SHADELAB_DEBUG_NORMALS
  return s.normal * 0.5 + 0.5;
#elif SHADELAB_DEBUG_VIEW == SHADELAB_DEBUG_TANGENTS
  return s.tangent * 0.5 + 0.5;
#elif SHADELAB_DEBUG_VIEW == SHADELAB_DEBUG_HANDEDNESS
  return s.handedness < 0.0 ? vec3(0.9, 0.1, 0.1) : vec3(0.1, 0.8, 0.1);
#else
  return vec3(fract(s.uv), 0.0);
#endif
}
#define SHADELAB_DEBUG_SHOWN (SHADELAB_DEBUG_VIEW != SHADELAB_DEBUG_SHADED)
#else
#define SHADELAB_DEBUG_SHOWN 0
#endif

void main() {
#ifdef SHADELAB_TRACE_RECORDS
  shadelabReadRecord();
#endif
  Surface s = shadelabSurface();
#ifdef SHADELAB_SURFACE_HOOK
  surface(s);
#endif
#if defined(SHADELAB_TRACE_RECORDS) && defined(SHADELAB_TRACE_PROBE)
  if (shadelabProbeLight >= 0) {  // the probe's: one light's brdf(s, l) alone
    outputColor = vec4(brdf(s, lightSample(shadelabProbeLight, s)), 1.0);
    return;
  }
#endif
#if SHADELAB_DEBUG_SHOWN
  outputColor = vec4(srgbToLinear(debugColor(s)), 1.0);
#else
#ifdef SHADELAB_AMBIENT_HOOK
  vec3 lit = ambientLight(s);
#else
  vec3 lit = ambient * s.albedo;
#endif
  for (int i = 0; i < SHADELAB_LIGHTS; ++i) {
    LightSample l = lightSample(i, s);
    lit += brdf(s, l) / l.d2 * l.cone * l.visibility;
  }
#ifdef SHADELAB_OUTPUT_HOOK
  outputColor = shade(s, lit);
#else
  outputColor = vec4(lit + emission(s.uv), 1.0);
#endif
#endif
#ifdef SHADELAB_TRACE_RECORDS
  outputColor.a = 1.0;  // written: the batch's target is cleared to 0, so 0 marks a discard
#endif
}

#ifdef SHADELAB_TRACE_RECORDS
// The shader's own lookups at the record's footprint too: a fragment of the records pass has no
// neighbours on the same surface to take derivatives from. (Other coordinates than uv get uv's.)
vec4 shadelabTexture(sampler2D s, vec2 p) {
  return shadelabFootprint(s, p, shadelabUvDx, shadelabUvDy);
}
vec4 shadelabTexture(sampler2D s, vec2 p, float bias) {
  return shadelabFootprint(s, p, shadelabUvDx * exp2(bias), shadelabUvDy * exp2(bias));
}
vec4 shadelabTexture(samplerCube s, vec3 d) {
  return textureLod(s, d, 0.0);
}
vec4 shadelabTexture(samplerCube s, vec3 d, float bias) {
  return textureLod(s, d, max(bias, 0.0));
}
vec4 shadelabTexture(sampler3D s, vec3 p) {
  return textureLod(s, p, 0.0);
}
vec4 shadelabTexture(sampler2DArray s, vec3 p) {
  return textureLod(s, p, 0.0);
}
#define texture shadelabTexture
#endif
