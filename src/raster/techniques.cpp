// Technique -> program and pass. Blinn-Phong shares Phong's program (MaterialBlock::blinnPhong).
#include "raster/techniques.h"

#include <array>
#include <string>

#include <glm/vec3.hpp>

namespace shadelab {

namespace {

struct Entry {
  const char* program;  // shaders/<program>.vert + .frag; null: the material's own files
  RasterPass pass;
};

constexpr std::array<Entry, kTechniqueCount> kTable = {{
    {"diffuse", RasterPass::Opaque},    // Diffuse
    {"phong", RasterPass::Opaque},      // Phong
    {"phong", RasterPass::Opaque},      // BlinnPhong
    {"envmap", RasterPass::Opaque},     // EnvironmentMap
    {"mirror", RasterPass::Mirror},     // PlanarMirror
    {"normalmap", RasterPass::Opaque},  // NormalMap
    {"fur", RasterPass::Fur},           // Fur
    {nullptr, RasterPass::Opaque},      // Custom
}};

}  // namespace

ProgramFiles programFiles(const Material& material, FrameFeatures features) {
  const Entry& e = kTable[size_t(material.technique)];
  ProgramFiles files =
      e.program ? ProgramFiles{std::string(e.program) + ".vert", std::string(e.program) + ".frag"}
                : ProgramFiles{material.vertexShader, material.fragmentShader};
  if (features.shadows) files.defines.push_back("SHADELAB_SHADOWS");
  if (features.lightTypes) files.defines.push_back("SHADELAB_LIGHT_TYPES");
  if (features.shadows && features.softShadows) files.defines.push_back("SHADELAB_SOFT_SHADOWS");
  // The material's choices that the shaders would branch on, compiled in: a software
  // rasterizer runs both sides of a branch, even on a uniform (phong: 40.8 -> 34.3 ms at
  // 1280x720 on llvmpipe for the specular model). A program per combination a scene uses.
  if (material.technique != Technique::Custom) {
    auto flag = [&](const char* name, bool on) {
      files.defines.push_back(std::string(name) + (on ? " 1" : " 0"));
    };
    flag("SHADELAB_SPECULAR", material.technique == Technique::BlinnPhong);
    flag("SHADELAB_FRESNEL", material.fresnel);
    if (material.technique == Technique::EnvironmentMap) {
      flag("SHADELAB_GLOSSY", material.glossiness > 0.0f);
      flag("SHADELAB_TRANSMISSION", material.transmission > 0.0f);
    }
  }
  if (features.lightCount >= 0)
    files.defines.push_back("SHADELAB_LIGHT_COUNT " + std::to_string(features.lightCount));
  if (material.emissive != glm::vec3(0.0f) || material.emissiveMap >= 0)
    files.defines.push_back("SHADELAB_EMISSION");
  return files;
}

RasterPass rasterPass(Technique technique) {
  return kTable[size_t(technique)].pass;
}

}  // namespace shadelab
