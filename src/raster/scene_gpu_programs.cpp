// SceneGpu: the programs a scene's materials are drawn with, a variant per set of features
// compiled in (raster/techniques.h), made at upload and on first use.
#include "raster/scene_gpu.h"

#include <algorithm>
#include <regex>

#include <fmt/format.h>

#include "base/shader_source.h"
#include "raster/pass_screen.h"

namespace shadelab {

namespace {

std::vector<std::pair<std::string, GLuint>> attributeLocations(
    const std::vector<std::string>& bindings) {
  std::vector<std::pair<std::string, GLuint>> out;
  for (const std::string& b : bindings) {
    size_t eq = b.find('=');
    out.emplace_back(b.substr(0, eq), GLuint(std::stoul(b.substr(eq + 1))));
  }
  return out;
}

// Every program gets the same block bindings and sampler units (one sampler type per unit),
// as common/abi.h names them.
ProgramDesc programDesc(const std::string& shaderDir, const ProgramFiles& files) {
  ProgramDesc desc{.shaderDir = shaderDir, .vertex = files.vertex, .fragment = files.fragment};
  for (const abi::NamedSlot& b : abi::kBlocks)
    desc.blockBindings.emplace_back(b.name, GLuint(b.slot));
  for (const abi::NamedSlot& s : abi::kSamplers) desc.samplerUnits.emplace_back(s.name, s.slot);
  desc.defines = files.defines;
  desc.attributeLocations = attributeLocations(files.attributes);
  return desc;
}

}  // namespace

// Whether a vertex stage other than the lab's writes the world-space tangent frame the entry
// point reads (`out vec4 tangent`, as common/vertex.glsl declares it): a student's copy of
// surface.vert in a technique's place (`check`) must get the frame as the original does.
static bool writesTangent(const std::string& shaderDir, const std::string& vertex) {
  auto source = loadShaderSource(shaderDir, vertex);
  static const std::regex declared(R"((^|\n)\s*out\s+vec4\s+tangent\s*;)");
  return source && std::regex_search(source->text, declared);
}

Result<Program> SceneGpu::loadProgram(const ProgramFiles& files) const {
  ProgramDesc desc = programDesc(desc_.shaderDir, files);
  const char* tangent = variant::vertexTangent;
  if (std::find(desc.defines.begin(), desc.defines.end(), tangent) == desc.defines.end() &&
      files.vertex != kSurfaceVertexShader && files.vertex != kCustomVertexShader &&
      writesTangent(desc_.shaderDir, files.vertex))
    desc.defines.push_back(tangent);
  desc.instruments = desc_.instruments;
  return Program::create(desc);
}

Result<std::map<ProgramFiles, Program>> SceneGpu::loadPrograms(
    const std::vector<ProgramFiles>& files) const {
  std::map<ProgramFiles, Program> programs;
  for (const ProgramFiles& f : files) {
    if (programs.count(f)) continue;
    auto program = loadProgram(f);
    if (!program) return program.error();
    programs.emplace(f, std::move(*program));
  }
  return programs;
}

// The normal map's channels a material's draw binds (the white texture without one).
static int normalMapChannels(const Material& m, const std::vector<Texture>& textures,
                             int whiteChannels) {
  return m.normalMap >= 0 ? textures[size_t(m.normalMap)].image.channels : whiteChannels;
}

Program& SceneGpu::programFor(const Material& material, int mirrorMode) {
  int channels = material.normalMap >= 0 ? textures_[size_t(material.normalMap)].channels()
                                         : white_.channels();
  auto it = programs_.find(
      programFiles(material, features_, {.normalMapChannels = channels, .mirrorMode = mirrorMode}));
  assert(it != programs_.end() && "upload() the scene after changing its materials' techniques");
  return it->second;
}

std::vector<ProgramFiles> SceneGpu::sceneProgramFiles(const Scene& scene,
                                                      FrameFeatures features) const {
  std::vector<ProgramFiles> files = {programFiles(kDefaultMaterial, features)};
  // A mirror's surface: over its reflection (by the scene's method) from the front, alone from
  // behind or in another mirror's reflection.
  int mirrorFront = scene.mirrorMethod == MirrorMethod::Stencil ? SHADELAB_MIRROR_BLENDED
                                                                : SHADELAB_MIRROR_TEXTURE;
  for (const Material& m : scene.materials) {
    DrawFeatures draw{.normalMapChannels = normalMapChannels(m, scene.textures, white_.channels())};
    files.push_back(programFiles(m, features, draw));
    if (m.technique == Technique::PlanarMirror) {
      draw.mirrorMode = mirrorFront;
      files.push_back(programFiles(m, features, draw));
    }
  }
  for (const ScreenPass& pass : scene.passes) files.push_back(screenPassFiles(scene, pass));
  return files;
}

// Lights changed after upload() (shadows turned on, a spot): the programs for them are made on
// first use. They are the same files with other defines, which upload() compiled with its own;
// should one still fail, the frame is drawn with upload()'s.
FrameFeatures SceneGpu::ensurePrograms(const Scene& scene) {
  FrameFeatures wanted = frameFeatures(scene);
  std::vector<ProgramFiles> missing;
  for (const ProgramFiles& f : sceneProgramFiles(scene, wanted))
    if (!programs_.count(f)) missing.push_back(f);
  if (missing.empty()) return wanted;
  auto programs = loadPrograms(missing);
  if (!programs) return uploadFeatures_;
  programs_.merge(*programs);
  return wanted;
}

}  // namespace shadelab
