// Technique names and the lights both renderers draw with.
#include "scene/material.h"

#include <array>

namespace shadelab {

namespace {

constexpr std::array<std::string_view, kTechniqueCount> kNames = {
    "diffuse", "phong", "blinn-phong", "envmap", "mirror", "normalmap", "fur", "custom"};

}  // namespace

std::string_view techniqueName(Technique technique) {
  return kNames[size_t(technique)];
}

std::optional<Technique> parseTechnique(std::string_view name) {
  for (size_t i = 0; i < kNames.size(); ++i)
    if (kNames[i] == name) return Technique(i);
  return std::nullopt;
}

std::vector<Light> exposedLights(const std::vector<Light>& lights, float exposure) {
  std::vector<Light> out;
  for (const Light& l : lights)
    if (l.enabled) {
      out.push_back(l);
      out.back().color = l.color * exposure;
      out.back().specular = l.specular * exposure;
    }
  return out;
}

Technique withNormalMap(Technique technique) {
  return technique == Technique::Phong || technique == Technique::BlinnPhong ? Technique::NormalMap
                                                                             : technique;
}

}  // namespace shadelab
