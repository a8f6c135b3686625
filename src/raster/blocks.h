// The uniform blocks the renderer fills (declared once for C++ and GLSL in
// shaders/common/abi.h), and the table of their members that tests/gl/test_gl_blocks.cpp checks
// against every linked program.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>

#include "base/shader_abi.h"
#include "scene/material.h"

namespace shadelab {

// Binding points, the same for every program (shaders/common/abi.h).
enum class BlockBinding : unsigned {
  View = SHADELAB_BINDING_VIEW,
  Lights = SHADELAB_BINDING_LIGHTS,
  Material = SHADELAB_BINDING_MATERIAL,
  Shadow = SHADELAB_BINDING_SHADOW,
};

// The blocks as shaders/common/abi.h declares them for both languages.
using ViewBlock = abi::ViewBlock;
using LightStd140 = abi::Light;
using LightsBlock = abi::LightsBlock;
using MaterialBlock = abi::MaterialBlock;
using ShadowBlock = abi::ShadowBlock;

// The shadow maps' layers: one per spot or directional light, six per point light.
inline constexpr int kMaxShadowLayers = SHADELAB_MAX_SHADOW_LAYERS;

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
