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
  if (material.technique != Technique::Custom)
    files.defines.push_back(material.technique == Technique::BlinnPhong ? "SHADELAB_SPECULAR 1"
                                                                        : "SHADELAB_SPECULAR 0");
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
