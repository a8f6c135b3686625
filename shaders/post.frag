#version 330 core
// Linear HDR in, display sRGB out: lighting stays linear until this last step.
#include "common/color.glsl"

in vec2 uv;
uniform sampler2D pixels;  // the resolved scene, linear
out vec4 outputColor;

void main() {
  vec3 linear = texture(pixels, uv).rgb;
  outputColor = vec4(linearToSrgb(linear), 1.0);
}
