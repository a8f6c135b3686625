// The tracer's records pass: the records' texture array and target, a program per material, and
// one draw a batch.
#include "raster/pass_records.h"

#include <algorithm>
#include <regex>

#include <fmt/format.h>

#include "base/glsl_text.h"

namespace shadelab {

namespace {

bool labFile(const std::string& path) {
  return path.find("common/") != std::string::npos && path.ends_with(".glsl");
}

// The built-in techniques whose whole shading is a brdf on the entry point (their output hooks
// read the sky or the mirror's reflection, which the tracer traces for real instead).
bool builtinBrdf(Technique t) {
  return t == Technique::Phong || t == Technique::BlinnPhong || t == Technique::NormalMap;
}

// The material's program in the records variant: its own fragment shader over records.vert, in
// the frame's lights (their count and types) without the shadow maps, shaded, not a debug view.
ProgramFiles recordFiles(const Scene& scene, const Material& m, int normalMapChannels,
                         bool probe = false) {
  FrameFeatures f = frameFeatures(scene);
  f.shadows = f.softShadows = false;
  f.debugView = SHADELAB_DEBUG_SHADED;
  ProgramFiles files = programFiles(m, f, {.normalMapChannels = normalMapChannels});
  files.vertex = RecordPass::kVertexShader;
  files.attributes.clear();
  std::erase_if(files.defines, [](const std::string& d) { return d.starts_with("MODEL_VERTEX_"); });
  files.defines.push_back(variant::traceRecords);
  if (probe) files.defines.push_back(variant::traceProbe);
  return files;
}

}  // namespace

bool onSurfaceEntry(const std::string& shaderDir, const Material& material) {
  if (material.fragmentShader.empty()) return false;
  auto source = loadShaderSource(shaderDir, material.fragmentShader);
  if (!source) return false;
  return std::any_of(source->files.begin(), source->files.end(),
                     [](const std::string& f) { return f.ends_with("common/entry.glsl"); });
}

std::vector<std::string> rasterOnlyReads(const ShaderSource& source) {
  static const std::regex line(R"(^#line (\d+) (\d+)$)");
  static const std::regex function(R"(^\s*[A-Za-z_]\w*\s+([A-Za-z_]\w*)\s*\()");
  struct Read {
    const char* word;
    const char* why;
  };
  static const Read kReads[] = {
      {"gl_FragCoord", "the record's place in a batch, not a pixel of the picture"},
      {"dFdx", "0 or noise: a record's neighbours in a batch are other hits"},
      {"dFdy", "0 or noise: a record's neighbours in a batch are other hits"},
      {"fwidth", "0 or noise: a record's neighbours in a batch are other hits"},
      {"gl_FrontFacing", "the batch's triangle's, always true (read s.frontFacing)"},
      {"reflection", "the rasterizer's mirror texture (the tracer traces the reflection)"}};
  std::vector<std::string> notes;
  std::vector<std::string> seen;
  int file = 0, number = 1, depth = 0;
  std::string candidate, current;
  for (const std::string& raw : splitLines(source.text)) {
    std::smatch m;
    if (std::regex_match(raw, m, line)) {
      number = std::stoi(m[1]), file = std::stoi(m[2]);
      continue;
    }
    int here = number++;
    std::string code = raw.substr(0, raw.find("//"));
    if (depth == 0 && std::regex_search(code, m, function)) candidate = m[1];
    for (char c : code) {
      if (c == '{' && depth++ == 0) current = candidate;
      if (c == '}' && depth > 0 && --depth == 0) current.clear();
    }
    const std::string& name = size_t(file) < source.files.size() ? source.files[size_t(file)] : "";
    if (labFile(name) || current.empty()) continue;
    for (const Read& r : kReads) {
      if (!hasWord(code, r.word) || std::count(seen.begin(), seen.end(), current + r.word))
        continue;
      seen.push_back(current + r.word);
      notes.push_back(
          fmt::format("{}:{}: {}() reads {}, which the tracer's records pass gives as {}", name,
                      here, current, r.word, r.why));
    }
  }
  return notes;
}

Result<RecordPass> RecordPass::create(SceneGpu& gpu, const Scene& scene,
                                      const std::string& shaderDir, bool builtins) {
  RecordPass pass;
  for (size_t i = 0; i < scene.materials.size(); ++i) {
    const Material& m = scene.materials[i];
    bool custom = m.technique == Technique::Custom && onSurfaceEntry(shaderDir, m);
    if (!custom && !(builtins && builtinBrdf(m.technique) && m.fragmentShader.empty())) continue;
    int channels =
        m.normalMap >= 0 ? scene.textures[size_t(m.normalMap)].image.channels : gpu.whiteChannels();
    auto program = gpu.loadProgram(recordFiles(scene, m, channels));
    if (!program)
      return makeError("material {} ({}), run on the tracer's hits: {}", i,
                       m.fragmentShader.empty() ? "built-in" : m.fragmentShader,
                       program.error().message);
    if (custom)
      if (auto source = loadShaderSource(shaderDir, m.fragmentShader))
        for (std::string& note : rasterOnlyReads(*source))
          if (std::find(pass.notes_.begin(), pass.notes_.end(), note) == pass.notes_.end())
            pass.notes_.push_back(std::move(note));
    pass.programs_.emplace(int(i), std::move(*program));
  }
  if (pass.programs_.empty()) return pass;
  auto target = Framebuffer::create({.width = SHADELAB_RECORD_WIDTH,
                                     .height = SHADELAB_RECORD_ROWS,
                                     .colorFormat = GL_RGBA32F,
                                     .depth = FramebufferDesc::Depth::None});
  if (!target) return makeError("the tracer's records pass: {}", target.error().message);
  pass.target_ = std::move(*target);
  pass.vao_ = VertexArray::create();
  return pass;
}

Result<void> RecordPass::ensureRecords(int layers) {
  if (layers <= layers_) return {};
  while (glGetError() != GL_NO_ERROR) {
  }  // an earlier call's, reported by the debug output: not this one's
  GLuint id = 0;
  glGenTextures(1, &id);
  records_ = TextureName(id);
  glActiveTexture(GL_TEXTURE0 + SHADELAB_UNIT_RECORDS);
  glBindTexture(GL_TEXTURE_2D_ARRAY, id);
  glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA32F, SHADELAB_RECORD_WIDTH, SHADELAB_RECORD_ROWS,
               layers, 0, GL_RGBA, GL_FLOAT, nullptr);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  if (GLenum e = glGetError(); e != GL_NO_ERROR)
    return makeError(
        "the tracer's records: a {}x{}x{} float texture array failed (GL error 0x{:x})",
        SHADELAB_RECORD_WIDTH, SHADELAB_RECORD_ROWS, layers, e);
  layers_ = layers;
  return {};
}

// `count` texels from place `first` on (abi.h: SHADELAB_RECORD_*) into the records' array: the
// part of a row where a run starts or ends, whole rows between, a call a layer.
static void uploadTexels(const glm::vec4* texels, size_t first, size_t count) {
  constexpr size_t kRow = SHADELAB_RECORD_WIDTH, kLayer = kRow * SHADELAB_RECORD_ROWS;
  while (count > 0) {
    const size_t x = first % kRow, y = first % kLayer / kRow, z = first / kLayer;
    size_t rows = 1, width = std::min(count, kRow - x);
    if (x == 0 && count >= kRow)
      rows = std::min(count / kRow, SHADELAB_RECORD_ROWS - y), width = kRow;
    glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, GLint(x), GLint(y), GLint(z), GLsizei(width),
                    GLsizei(rows), 1, GL_RGBA, GL_FLOAT, texels);
    const size_t n = rows * width;
    texels += n, first += n, count -= n;
  }
}

// The batch's pieces, one after another, where the tracer wrote them (no copy on the way).
void RecordPass::uploadRecords(const RecordBatch& batch) {
  glActiveTexture(GL_TEXTURE0 + SHADELAB_UNIT_RECORDS);
  glBindTexture(GL_TEXTURE_2D_ARRAY, records_.id());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  const size_t k = size_t(batch.texelsPerRecord());
  size_t place = 0;
  for (const RecordBatch::Piece& p : batch.pieces) {
    uploadTexels(p.texels, place, p.records * k);
    place += p.records * k;
  }
}

Result<Program*> RecordPass::program(SceneGpu& gpu, const Scene& scene, int material, bool probe) {
  auto it = programs_.find(material);
  if (it == programs_.end())
    return makeError("material {}: not a material the records pass shades", material);
  if (!probe) return &it->second;
  if (auto p = probePrograms_.find(material); p != probePrograms_.end()) return &p->second;
  const Material& m = scene.materials[size_t(material)];
  int channels =
      m.normalMap >= 0 ? scene.textures[size_t(m.normalMap)].image.channels : gpu.whiteChannels();
  auto made = gpu.loadProgram(recordFiles(scene, m, channels, true));
  if (!made) return made.error();
  return &probePrograms_.emplace(material, std::move(*made)).first->second;
}

Result<void> RecordPass::shade(SceneGpu& gpu, const Scene& scene, const RecordBatch& batch,
                               std::vector<glm::vec4>& out, int probeLight) {
  auto found = program(gpu, scene, batch.material, probeLight >= 0);
  if (!found) return found.error();
  if (auto r = ensureRecords(batch.texelsPerRecord()); !r) return r;  // room for a full batch
  const int rows = int((batch.count + SHADELAB_RECORD_WIDTH - 1) / SHADELAB_RECORD_WIDTH);
  out.resize(size_t(rows) * SHADELAB_RECORD_WIDTH);
  if (rows == 0) return {};
  uploadRecords(batch);

  gpu.beginFrame(scene);
  gpu.bindFrame(scene);
  RenderView view{.view = scene.camera.view(),
                  .projection = scene.camera.projection(1.0f),
                  .eye = scene.camera.eye};
  gpu.setView(scene, view);
  std::vector<Drawable> drawables = gpu.collect(scene);
  auto d = std::find_if(drawables.begin(), drawables.end(),
                        [&](const Drawable& x) { return x.materialSlot == batch.material; });
  Program& program = **found;
  GLint framebuffer = 0, viewport[4] = {};  // the caller's, again after (a window's frame)
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &framebuffer);
  glGetIntegerv(GL_VIEWPORT, viewport);
  target_.bind();
  glViewport(0, 0, SHADELAB_RECORD_WIDTH, rows);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  program.bind();
  if (probeLight >= 0) program.set("shadelabProbeLight", probeLight);
  const Material& m = scene.materials[size_t(batch.material)];
  if (d != drawables.end()) {
    gpu.bindMaterial(*d);
    for (const auto& [name, value] : m.uniforms) setCustomUniform(program, name, value);
    if (ownShaders(m)) gpu.applyCustomFeeds(program, *d, view);
  }
  vao_.bind();
  gpu.setAnisotropic(false);  // entry.glsl filters along the footprint itself
  glDrawArrays(GL_TRIANGLES, 0, 3);
  gpu.setAnisotropic(true);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, SHADELAB_RECORD_WIDTH, rows, GL_RGBA, GL_FLOAT, out.data());
  glBindVertexArray(0);
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(framebuffer));
  glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  if (GLenum e = glGetError(); e != GL_NO_ERROR)
    return makeError("the tracer's records pass: GL error 0x{:x}", e);
  return {};
}

}  // namespace shadelab
