// Technique -> program and pass. Blinn-Phong shares Phong's program (MaterialBlock::blinnPhong).
#include "raster/techniques.h"

#include <array>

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

ProgramFiles programFiles(const Material& material) {
  const Entry& e = kTable[size_t(material.technique)];
  if (!e.program) return {material.vertexShader, material.fragmentShader};
  return {std::string(e.program) + ".vert", std::string(e.program) + ".frag"};
}

RasterPass rasterPass(Technique technique) {
  return kTable[size_t(technique)].pass;
}

}  // namespace shadelab
