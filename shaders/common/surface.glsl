// What the surface techniques (diffuse, phong, normalmap, envmap) read beyond their lights: a
// model's vertex colors, which multiply the material's color, and the light the surface gives
// off itself (MaterialBlock::emissiveColor, times the emissive map), added unlit.
#include "common/blocks.glsl"

in vec4 vertexColor;            // linear RGBA; white where the mesh has none
uniform sampler2D emissiveMap;  // sRGB color: decoded to linear on sampling

vec3 emission(vec2 uv) {
  return hasEmissiveMap != 0 ? emissiveColor * texture(emissiveMap, uv).rgb : emissiveColor;
}
