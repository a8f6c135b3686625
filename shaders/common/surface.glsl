// What the surface techniques (diffuse, phong, normalmap, envmap) read beyond their lights: a
// model's vertex colors, which multiply the material's color, and the light the surface gives
// off itself (MaterialBlock::emissiveColor, times the emissive map), added unlit.
#include "common/blocks.glsl"

#ifdef SHADELAB_TRACE_RECORDS
vec4 vertexColor;  // the tracer's record of the hit (common/entry.glsl)
#else
in vec4 vertexColor;            // linear RGBA; white where the mesh has none
#endif
uniform sampler2D emissiveMap;  // sRGB color: decoded to linear on sampling

// Compiled in only for a material that emits (SHADELAB_EMISSION, set by the renderer): on a
// software rasterizer every branch costs, taken or not.
vec3 emission(vec2 uv) {
#ifdef SHADELAB_EMISSION
  return hasEmissiveMap != 0 ? emissiveColor * texture(emissiveMap, uv).rgb : emissiveColor;
#else
  return vec3(0.0);
#endif
}
