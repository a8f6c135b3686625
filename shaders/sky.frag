#version 330 core
// The skybox: each pixel looks up its own view direction in the environment.
#include "common/blocks.glsl"

in vec2 ndc;
uniform samplerCube environment;
out vec4 outputColor;

void main() {
  vec4 far = skyTransform * vec4(ndc, 1.0, 1.0);
  vec3 direction = far.xyz / far.w;
  outputColor = vec4(texture(environment, direction).rgb * environmentIntensity, 1.0);
}
