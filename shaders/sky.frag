#version 330 core
// The skybox: each pixel looks up its own view direction in the environment.
#include "common/blocks.glsl"

in vec2 ndc;
uniform samplerCube environment;
out vec4 outputColor;

void main() {
  vec4 far = skyTransform * vec4(ndc, 1.0, 1.0);
  // Unit length: GL takes a cube map's level of detail from the face coordinates, whatever the
  // vector's length, but softpipe takes it from the vector itself — this one, at the far plane,
  // hundreds long, made it read the smallest level (an even gray sky).
  vec3 direction = normalize(far.xyz / far.w);
#ifdef SHADELAB_SKY_LEVEL0
  // No pixel of this view minifies the cube (the renderer's bound): level 0 is what the filter
  // reads, without the level of detail a cube map costs per pixel.
  vec3 sky = textureLod(environment, direction, 0.0).rgb;
#else
  vec3 sky = texture(environment, direction).rgb;
#endif
  outputColor = vec4(sky * environmentIntensity, 1.0);
}
