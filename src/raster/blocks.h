// The C++ side of the contract with the shaders: std140 uniform blocks, member for member as
// shaders/common/blocks.glsl declares them. Offsets are checked here at compile time and
// against every linked program in tests/gl/test_gl_blocks.cpp.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "scene/material.h"

namespace shadelab {

// Binding points, the same for every program (bound by name after linking: GLSL 330 and
// GLSL ES 3.00 have no binding qualifier).
enum class BlockBinding : unsigned { View = 0, Lights = 1, Material = 2, Shadow = 3 };

// Per view: the direct one, or a mirror's reflected one.
struct ViewBlock {
  glm::mat4 viewMatrix{1.0f};    // world to eye space
  glm::mat4 projection{1.0f};    // eye to clip space
  glm::mat4 viewProj{1.0f};      // world to clip space
  glm::mat4 skyTransform{1.0f};  // clip space to world direction, for the sky
  glm::vec4 clipPlane{0, 0, 0, 1};
  glm::vec3 cameraPos{0.0f};
  float time = 0.0f;
  glm::vec2 viewportSize{1.0f};
  float environmentIntensity = 0.0f;
  float environmentSize = 1.0f;
  int32_t debugView = 0;
  int32_t pad[3] = {};
};

// A light as std140 lays out its struct: each vec3 on a 16-byte boundary, a scalar after it.
struct LightStd140 {
  glm::vec3 position{0.0f};
  int32_t type = 0;  // LightType
  glm::vec3 color{0.0f};
  float cosOuter = 0.0f;  // spot: cos(angle)
  glm::vec3 specular{0.0f};
  float cosInner = 1.0f;                   // spot: cos(angle * (1 - softness))
  glm::vec3 direction{0.0f, -1.0f, 0.0f};  // unit, world space (mirrored in a mirror's view)
  float pad = 0.0f;
};

struct LightsBlock {
  LightStd140 lights[kMaxLights];  // the enabled ones; lights[0] black when none is
  glm::vec3 ambient{0.0f};
  int32_t lightCount = 0;
};

// Per material; bools are 4-byte ints in std140.
struct MaterialBlock {
  glm::vec3 materialColor{1.0f};
  float shininess = 32.0f;
  glm::vec3 specularColor{0.0f};
  float reflectivity = 0.0f;
  glm::vec3 furGravity{0.0f};
  float shellOffset = 0.0f;
  float transmission = 0.0f;
  float ior = 1.5f;
  float glossiness = 0.0f;
  int32_t blinnPhong = 0;
  int32_t fresnel = 0;
  int32_t hasNormalMap = 0;
  int32_t normalMapChannels = 3;
  int32_t normalDecode = 0;
  int32_t normalGreenDown = 0;
  float normalStrength = 1.0f;
  int32_t shellCount = 1;
  int32_t lagShells = 4;
  float strandScale = 8.0f;
  float rootShade = 0.35f;
  int32_t pad[2] = {};
  glm::vec3 emissiveColor{0.0f};
  int32_t hasEmissiveMap = 0;
};

// The shadow maps' layers: one per spot or directional light, six per point light.
inline constexpr int kMaxShadowLayers = 6 * kMaxLights;

// Per view: where the shadow maps are and how to look them up (shaders/common/shadows.glsl).
struct ShadowBlock {
  glm::mat4 shadowMatrix[kMaxShadowLayers];  // the maps' world to each layer's clip space
  glm::mat4 shadowToLightWorld{1.0f};  // the view's world to the maps' (a mirror's reflection)
  glm::vec4 shadowLight[kMaxLights];   // xyz: the light's position in the maps' world; w: its first
                                       // layer, -1 without a map
  glm::vec4 shadowTexel[kMaxLights];   // x: a texel's world size (at distance 1 for perspective
                                       // maps); y: 1 for an orthographic map
  glm::vec4 shadowArea[kMaxLights];    // soft shadows: x, the light's size K in the penumbra's
                                       // radius in texels, K (zr - zb) / (zb zr) perspective,
                                       // K (zr - zb) orthographic (0: a point light); y, z: the
                                       // map's near and far; w: the nearest caster's depth
  int32_t shadowsOn = 0;
  float shadowBias = 1.0f;          // texels, toward the light
  float shadowNormalOffset = 1.0f;  // texels, along the normal
  int32_t shadowPcfRadius = 1;      // (2r + 1)^2 taps, each a 2x2 comparison
};

// std140: vec3 and vec4 on 16 bytes, mat4 columns on 16, arrays of structs on 16.
static_assert(offsetof(ViewBlock, skyTransform) == 192 && offsetof(ViewBlock, clipPlane) == 256 &&
              offsetof(ViewBlock, cameraPos) == 272 && offsetof(ViewBlock, time) == 284 &&
              offsetof(ViewBlock, viewportSize) == 288 && offsetof(ViewBlock, debugView) == 304 &&
              sizeof(ViewBlock) == 320);
static_assert(sizeof(LightStd140) == 64 && offsetof(LightStd140, type) == 12 &&
              offsetof(LightStd140, color) == 16 && offsetof(LightStd140, cosOuter) == 28 &&
              offsetof(LightStd140, specular) == 32 && offsetof(LightStd140, cosInner) == 44 &&
              offsetof(LightStd140, direction) == 48);
static_assert(offsetof(LightsBlock, ambient) == 64 * kMaxLights &&
              offsetof(LightsBlock, lightCount) == 64 * kMaxLights + 12 &&
              sizeof(LightsBlock) == 64 * kMaxLights + 16);
static_assert(offsetof(MaterialBlock, specularColor) == 16 &&
              offsetof(MaterialBlock, furGravity) == 32 &&
              offsetof(MaterialBlock, shellOffset) == 44 &&
              offsetof(MaterialBlock, transmission) == 48 &&
              offsetof(MaterialBlock, rootShade) == 100 &&
              offsetof(MaterialBlock, emissiveColor) == 112 &&
              offsetof(MaterialBlock, hasEmissiveMap) == 124 && sizeof(MaterialBlock) == 128);
static_assert(offsetof(ShadowBlock, shadowToLightWorld) == 64 * kMaxShadowLayers &&
              offsetof(ShadowBlock, shadowLight) == 64 * kMaxShadowLayers + 64 &&
              offsetof(ShadowBlock, shadowArea) == 64 * kMaxShadowLayers + 64 + 32 * kMaxLights &&
              offsetof(ShadowBlock, shadowsOn) == 64 * kMaxShadowLayers + 64 + 48 * kMaxLights &&
              sizeof(ShadowBlock) == 64 * kMaxShadowLayers + 64 + 48 * kMaxLights + 16);

// A member's name and offset, for the test against the linked program.
struct BlockMember {
  const char* name;
  size_t offset;
};
struct BlockLayout {
  const char* name;  // the GLSL block name
  BlockBinding binding;
  size_t size;
  std::vector<BlockMember> members;
};
// Every block, with the members the shaders declare (padding left out).
const std::vector<BlockLayout>& blockLayouts();

// The material as the shaders read it; `normalMapChannels`: the bound map's channels.
MaterialBlock materialBlock(const Material& material, int normalMapChannels);
// The lights block for one view: the exposed, enabled lights, positions through `mirror`.
LightsBlock lightsBlock(const std::vector<Light>& exposed, glm::vec3 ambient,
                        const glm::mat4& mirror);

}  // namespace shadelab
