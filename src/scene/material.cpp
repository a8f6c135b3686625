// Technique names and the lights both renderers draw with.
#include "scene/material.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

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

glm::vec3 lightDirection(const Light& light) {
  float len = glm::length(light.direction);
  return len > 1e-20f ? light.direction / len : glm::vec3(0.0f, -1.0f, 0.0f);
}

float spotCone(const Light& light, glm::vec3 fromLight) {
  float c = glm::dot(fromLight, lightDirection(light));
  float outer = std::cos(light.angle), inner = std::cos(light.angle * (1.0f - light.softness));
  if (inner - outer < 1e-6f) return c >= outer ? 1.0f : 0.0f;
  float x = std::clamp((c - outer) / (inner - outer), 0.0f, 1.0f);
  return x * x * (3.0f - 2.0f * x);  // GLSL's smoothstep
}

Technique withNormalMap(Technique technique) {
  return technique == Technique::Phong || technique == Technique::BlinnPhong ? Technique::NormalMap
                                                                             : technique;
}

}  // namespace shadelab
