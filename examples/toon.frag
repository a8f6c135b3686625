#version 330 core
// Cel shading: the diffuse term of slide 27, cut into flat bands, plus a hard-edged highlight.
// The uniforms with a "param" annotation become Params: widgets in the viewer, --set keys.
#include "common/blocks.glsl"

in vec2 uv;
in vec4 normal;
in vec4 worldPos;

uniform sampler2D pixels;
uniform int bands;       // param 4 [1, 8] number of flat bands the light falls into
uniform float edge;      // param 0.35 [0, 1] how dark the silhouette outline is (0: black)
uniform vec3 shadowTint; // color 0.25,0.2,0.35 the color the darkest band takes

out vec4 outputColor;

void main() {
  vec3 N = normalize(normal.xyz) * (gl_FrontFacing ? 1.0 : -1.0);
  vec3 V = normalize(cameraPos - worldPos.xyz);
  vec3 albedo = texture(pixels, uv).rgb * materialColor;
  vec3 color = ambient * albedo;
  for (int i = 0; i < lightCount; ++i) {
    vec3 L = lights[i].position - worldPos.xyz;
    float dist = length(L);
    L /= dist;
    float lit = max(0.0, dot(N, L));
    // Quantize the lighting, not the color: each band a flat level.
    float band = ceil(lit * float(bands)) / float(bands);
    vec3 level = mix(shadowTint, vec3(1.0), band);
    color += albedo * level * lights[i].color / (dist * dist);
    float highlight = pow(max(0.0, dot(reflect(-L, N), V)), shininess);
    color += specularColor * step(0.5, highlight) * lights[i].specular / (dist * dist);
  }
  float rim = dot(N, V) < 0.25 ? edge : 1.0;  // an outline where the surface turns away
  outputColor = vec4(color * rim, 1.0);
}
