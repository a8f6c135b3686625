// Filling the uniform blocks from the scene, and their layouts for the test.
#include "raster/blocks.h"

#include <cmath>
#include <iterator>
#include <string>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

namespace shadelab {

#define SHADELAB_MEMBER(block, member) \
  BlockMember {                        \
#member, offsetof(block, member)   \
  }

namespace {

BlockLayout viewLayout() {
  return {abi::kBlocks[0].name,
          BlockBinding::View,
          sizeof(ViewBlock),
          {SHADELAB_MEMBER(ViewBlock, viewMatrix), SHADELAB_MEMBER(ViewBlock, projection),
           SHADELAB_MEMBER(ViewBlock, viewProj), SHADELAB_MEMBER(ViewBlock, skyTransform),
           SHADELAB_MEMBER(ViewBlock, clipPlane), SHADELAB_MEMBER(ViewBlock, cameraPos),
           SHADELAB_MEMBER(ViewBlock, time), SHADELAB_MEMBER(ViewBlock, viewportSize),
           SHADELAB_MEMBER(ViewBlock, environmentIntensity),
           SHADELAB_MEMBER(ViewBlock, environmentSize), SHADELAB_MEMBER(ViewBlock, debugView)}};
}

BlockLayout materialLayout() {
  return {abi::kBlocks[2].name,
          BlockBinding::Material,
          sizeof(MaterialBlock),
          {SHADELAB_MEMBER(MaterialBlock, materialColor),
           SHADELAB_MEMBER(MaterialBlock, shininess),
           SHADELAB_MEMBER(MaterialBlock, specularColor),
           SHADELAB_MEMBER(MaterialBlock, reflectivity),
           SHADELAB_MEMBER(MaterialBlock, furGravity),
           SHADELAB_MEMBER(MaterialBlock, shellOffset),
           SHADELAB_MEMBER(MaterialBlock, transmission),
           SHADELAB_MEMBER(MaterialBlock, ior),
           SHADELAB_MEMBER(MaterialBlock, glossiness),
           SHADELAB_MEMBER(MaterialBlock, blinnPhong),
           SHADELAB_MEMBER(MaterialBlock, fresnel),
           SHADELAB_MEMBER(MaterialBlock, hasNormalMap),
           SHADELAB_MEMBER(MaterialBlock, normalMapChannels),
           SHADELAB_MEMBER(MaterialBlock, normalDecode),
           SHADELAB_MEMBER(MaterialBlock, normalGreenDown),
           SHADELAB_MEMBER(MaterialBlock, normalStrength),
           SHADELAB_MEMBER(MaterialBlock, shellCount),
           SHADELAB_MEMBER(MaterialBlock, lagShells),
           SHADELAB_MEMBER(MaterialBlock, strandScale),
           SHADELAB_MEMBER(MaterialBlock, rootShade),
           SHADELAB_MEMBER(MaterialBlock, emissiveColor),
           SHADELAB_MEMBER(MaterialBlock, hasEmissiveMap)}};
}

BlockLayout shadowLayout() {
  return {abi::kBlocks[3].name,
          BlockBinding::Shadow,
          sizeof(ShadowBlock),
          {{"shadowMatrix[0]", offsetof(ShadowBlock, shadowMatrix)},
           SHADELAB_MEMBER(ShadowBlock, shadowToLightWorld),
           {"shadowLight[0]", offsetof(ShadowBlock, shadowLight)},
           {"shadowTexel[0]", offsetof(ShadowBlock, shadowTexel)},
           {"shadowArea[0]", offsetof(ShadowBlock, shadowArea)},
           SHADELAB_MEMBER(ShadowBlock, shadowsOn),
           SHADELAB_MEMBER(ShadowBlock, shadowBias),
           SHADELAB_MEMBER(ShadowBlock, shadowNormalOffset),
           SHADELAB_MEMBER(ShadowBlock, shadowPcfRadius)}};
}

// The lights block (made once, by blockLayouts): its fields, then the light array's members,
// each element named as GL names them.
BlockLayout lightsLayout() {
  BlockLayout layout = {
      abi::kBlocks[1].name,
      BlockBinding::Lights,
      sizeof(LightsBlock),
      {SHADELAB_MEMBER(LightsBlock, ambient), SHADELAB_MEMBER(LightsBlock, lightCount)}};
  const std::pair<const char*, size_t> members[] = {
      {"position", offsetof(LightStd140, position)},  {"type", offsetof(LightStd140, type)},
      {"color", offsetof(LightStd140, color)},        {"cosOuter", offsetof(LightStd140, cosOuter)},
      {"specular", offsetof(LightStd140, specular)},  {"cosInner", offsetof(LightStd140, cosInner)},
      {"direction", offsetof(LightStd140, direction)}};
  static std::vector<std::string> names;
  names.reserve(std::size(members) * kMaxLights);  // no reallocation: the c_str()s are kept
  for (int i = 0; i < kMaxLights; ++i) {
    size_t base = offsetof(LightsBlock, lights) + size_t(i) * sizeof(LightStd140);
    std::string prefix = "lights[" + std::to_string(i) + "].";
    for (auto [member, offset] : members) {
      names.push_back(prefix + member);
      layout.members.push_back({names.back().c_str(), base + offset});
    }
  }
  return layout;
}

}  // namespace

const std::vector<BlockLayout>& blockLayouts() {
  static const std::vector<BlockLayout> layouts = {viewLayout(), lightsLayout(), materialLayout(),
                                                   shadowLayout()};
  return layouts;
}

#undef SHADELAB_MEMBER

MaterialBlock materialBlock(const Material& m, int normalMapChannels) {
  const Fur& fur = m.fur;
  return {.materialColor = m.color,
          .shininess = m.shininess,
          .specularColor = m.specular,
          .reflectivity = m.reflectivity,
          .furGravity = fur.gravity,
          .shellOffset = fur.length / float(std::max(1, fur.shells)),
          .transmission = m.transmission,
          .ior = m.ior,
          .glossiness = m.glossiness,
          .blinnPhong = m.technique == Technique::BlinnPhong,
          .fresnel = m.fresnel,
          .hasNormalMap = m.normalMap >= 0,
          .normalMapChannels = normalMapChannels,
          .normalDecode = int32_t(m.normalDecode),
          .normalGreenDown = m.normalGreenDown,
          .normalStrength = m.normalStrength,
          .shellCount = std::max(1, fur.shells),
          .lagShells = std::max(1, fur.lagShells),
          .strandScale = fur.strandScale,
          .rootShade = fur.rootShade,
          .emissiveColor = m.emissive,
          .hasEmissiveMap = m.emissiveMap >= 0};
}

LightsBlock lightsBlock(const std::vector<Light>& exposed, glm::vec3 ambient,
                        const glm::mat4& mirror) {
  LightsBlock b{.ambient = ambient};
  for (const Light& l : exposed) {
    if (b.lightCount == kMaxLights) break;
    glm::vec3 direction = lightDirection(l);
    b.lights[b.lightCount++] = {.position = glm::vec3(mirror * glm::vec4(l.position, 1.0f)),
                                .type = int32_t(l.type),
                                .color = l.color,
                                .cosOuter = std::cos(l.angle),
                                .specular = l.specular,
                                .cosInner = std::cos(l.angle * (1.0f - l.softness)),
                                .direction = glm::normalize(glm::mat3(mirror) * direction)};
  }
  // Slide 27's single light is lights[0]: black when no light is on (its position as a default
  // light's, so the diffuse shader's arithmetic stays finite).
  if (b.lightCount == 0) b.lights[0] = {.position = Light{}.position};
  return b;
}

}  // namespace shadelab
