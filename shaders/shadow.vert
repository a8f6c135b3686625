#version 330 core
// Shadow maps: depth alone, from a light (src/raster/renderer_shadows.cpp).
#define SHADELAB_ABI_NO_BLOCKS  // it reads none: WebGL2 would refuse the draw while one is unbound
#include "common/abi.h"

layout(location = SHADELAB_ATTRIBUTE_POSITION) in vec3 vPosition;

uniform mat4 transform;  // model space to the light's clip space

void main() {
  gl_Position = transform * vec4(vPosition, 1.0);
}
