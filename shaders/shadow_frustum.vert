#version 330 core
// shadow.debug=frustum (src/raster/renderer_debug.cpp): the edges of a light's shadow-map
// frusta, as world-space lines.
#include "common/blocks.glsl"

layout(location = 0) in vec3 vPosition;  // world space

void main() {
  gl_Position = viewProj * vec4(vPosition, 1.0);
}
