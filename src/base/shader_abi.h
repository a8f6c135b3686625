// The C++ side of shaders/common/abi.h, the one header the renderer and every shader include:
// its blocks as structs in shadelab::abi, with glm for the GLSL types, checked against std140.
#pragma once

#include <cstddef>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace shadelab::abi {
using vec2 = glm::vec2;
using vec3 = glm::vec3;
using vec4 = glm::vec4;
using mat4 = glm::mat4;
}  // namespace shadelab::abi

#include "common/abi.h"  // shaders/common/abi.h (the shader folder is on the include path)

namespace shadelab::abi {

// std140: vec3 and vec4 on 16 bytes, mat4 columns on 16, arrays of structs on 16; GLSL's int
// is 4 bytes.
static_assert(sizeof(int) == 4 && sizeof(float) == 4);
static_assert(offsetof(ViewBlock, skyTransform) == 192 && offsetof(ViewBlock, clipPlane) == 256 &&
              offsetof(ViewBlock, cameraPos) == 272 && offsetof(ViewBlock, time) == 284 &&
              offsetof(ViewBlock, viewportSize) == 288 && offsetof(ViewBlock, debugView) == 304 &&
              sizeof(ViewBlock) == 320);
static_assert(sizeof(Light) == 64 && offsetof(Light, type) == 12 && offsetof(Light, color) == 16 &&
              offsetof(Light, cosOuter) == 28 && offsetof(Light, specular) == 32 &&
              offsetof(Light, cosInner) == 44 && offsetof(Light, direction) == 48);
static_assert(offsetof(LightsBlock, ambient) == 64 * SHADELAB_MAX_LIGHTS &&
              offsetof(LightsBlock, lightCount) == 64 * SHADELAB_MAX_LIGHTS + 12 &&
              sizeof(LightsBlock) == 64 * SHADELAB_MAX_LIGHTS + 16);
static_assert(offsetof(MaterialBlock, specularColor) == 16 &&
              offsetof(MaterialBlock, furGravity) == 32 &&
              offsetof(MaterialBlock, shellOffset) == 44 &&
              offsetof(MaterialBlock, transmission) == 48 &&
              offsetof(MaterialBlock, rootShade) == 100 &&
              offsetof(MaterialBlock, emissiveColor) == 112 &&
              offsetof(MaterialBlock, hasEmissiveMap) == 124 && sizeof(MaterialBlock) == 128);
static_assert(offsetof(ShadowBlock, shadowToLightWorld) == 64 * SHADELAB_MAX_SHADOW_LAYERS &&
              offsetof(ShadowBlock, shadowLight) == 64 * SHADELAB_MAX_SHADOW_LAYERS + 64 &&
              offsetof(ShadowBlock, shadowArea) ==
                  64 * SHADELAB_MAX_SHADOW_LAYERS + 64 + 32 * SHADELAB_MAX_LIGHTS &&
              offsetof(ShadowBlock, shadowsOn) ==
                  64 * SHADELAB_MAX_SHADOW_LAYERS + 64 + 48 * SHADELAB_MAX_LIGHTS &&
              sizeof(ShadowBlock) ==
                  64 * SHADELAB_MAX_SHADOW_LAYERS + 64 + 48 * SHADELAB_MAX_LIGHTS + 16);

}  // namespace shadelab::abi
