// OBJ import: an .mtl's materials as shadelab's (import/obj_materials.h) — colors, maps found
// beside the model or by name, the normal map told from a bump map, UV options, opacity.
#include "import/obj_materials.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>

#include "base/file.h"
#include "base/image_io.h"

namespace shadelab {

namespace {

namespace fs = std::filesystem;

bool isNumber(std::string_view word) {
  std::string s(word);
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return !s.empty() && end == s.c_str() + s.size();
}

// The .mtl as tinyobjloader should read it: a map's -s, -o and -t take one to three numbers
// ("-s u [v [w]]"), but it always reads three, so "-s 2 2 tex.png" would lose the file name.
// Each is completed with its defaults (1 for -s, 0 for the others).
std::string completeMapOptions(std::string_view mtl) {
  std::string out;
  size_t pos = 0;
  while (pos < mtl.size()) {
    size_t end = mtl.find('\n', pos);
    std::string_view line =
        mtl.substr(pos, end == std::string_view::npos ? mtl.size() - pos : end - pos);
    pos = end == std::string_view::npos ? mtl.size() : end + 1;
    auto words = splitWords(line);
    bool map = !words.empty() &&
               (words[0].starts_with("map_") || words[0] == "norm" || words[0] == "bump" ||
                words[0] == "disp" || words[0] == "decal" || words[0] == "refl");
    if (!map) {
      out.append(line).append("\n");
      continue;
    }
    std::string rebuilt(words[0]);
    for (size_t i = 1; i < words.size(); ++i) {
      rebuilt.append(" ").append(words[i]);
      if (words[i] != "-s" && words[i] != "-o" && words[i] != "-t") continue;
      std::string_view option = words[i];
      int given = 0;
      while (given < 3 && i + 1 < words.size() && isNumber(words[i + 1])) {
        rebuilt.append(" ").append(words[++i]);
        ++given;
      }
      for (; given < 3; ++given) rebuilt.append(option == "-s" ? " 1" : " 0");
    }
    out.append(rebuilt).append("\n");
  }
  return out;
}

// A material's map (`key`: map_Kd, norm) named `written`: found as findReferencedFile finds it
// and loaded, else empty with a warning — the material keeps its color.
Image8 loadMap(const std::string& material, const char* key, const std::string& written,
               const std::string& baseDir, std::string& path, std::vector<std::string>& warnings) {
  auto found = findReferencedFile(baseDir, written);
  if (!found) {
    warnings.push_back(fmt::format(
        "material '{}': {} '{}' not found (looked in {}); drawn without it", printable(material),
        key, printable(written), printable(baseDir.empty() ? "." : baseDir)));
    return {};
  }
  auto image = loadImage8(*found);
  if (!image) {
    warnings.push_back(fmt::format("material '{}': {}: {}; drawn without it", printable(material),
                                   key, image.error().message));
    return {};
  }
  path = *found;
  return std::move(*image);
}

// A tangent-space normal map's texels average about (0.5, 0.5, 1): mostly straight up. A
// grayscale height map (what `bump` classically is) does not.
bool looksLikeNormalMap(const Image8& image) {
  if (image.channels < 3) return false;
  double sum[3] = {0, 0, 0};
  size_t n = size_t(image.width) * size_t(image.height);
  for (size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) sum[c] += image.pixels[i * size_t(image.channels) + size_t(c)];
  auto mean = [&](int c) { return sum[c] / (255.0 * double(std::max<size_t>(n, 1))); };
  return std::abs(mean(0) - 0.5) < 0.15 && std::abs(mean(1) - 0.5) < 0.15 && mean(2) > 0.7;
}

// The normal map: `norm`, else a `bump`/`map_Bump` that is one (Blender writes normal maps
// there), with its -bm.
void normalMapOf(const tinyobj::material_t& m, const std::string& baseDir, ObjMaterial& mat,
                 std::vector<std::string>& warnings) {
  if (!m.normal_texname.empty()) {
    mat.normalMap = loadMap(m.name, "norm", m.normal_texname, baseDir, mat.normalMapPath, warnings);
    mat.normalScale = m.normal_texopt.bump_multiplier;
    return;
  }
  if (m.bump_texname.empty()) return;
  std::string path;
  Image8 bump = loadMap(m.name, "bump", m.bump_texname, baseDir, path, warnings);
  if (bump.empty()) return;
  if (!looksLikeNormalMap(bump)) {
    warnings.push_back(fmt::format(
        "material '{}': bump '{}' looks like a height map, not a tangent-space normal map "
        "(shadelab reads only those); drawn without it",
        printable(m.name), printable(m.bump_texname)));
    return;
  }
  mat.normalMap = std::move(bump);
  mat.normalMapPath = path;
  mat.normalScale = m.bump_texopt.bump_multiplier;
}

// The UV transform (-s, -o) of the material's first map; the other maps read the same UVs.
void uvOptions(const tinyobj::material_t& m, ObjMaterial& mat, std::vector<std::string>& warnings) {
  struct Map {
    const char* key;
    const std::string& name;
    const tinyobj::texture_option_t& option;
  };
  const Map maps[] = {{"map_Kd", m.diffuse_texname, m.diffuse_texopt},
                      {"norm", m.normal_texname, m.normal_texopt},
                      {"bump", m.bump_texname, m.bump_texopt},
                      {"map_Ke", m.emissive_texname, m.emissive_texopt}};
  const char* first = nullptr;
  for (const Map& map : maps) {
    if (map.name.empty()) continue;
    glm::vec2 scale(map.option.scale[0], map.option.scale[1]);
    glm::vec2 offset(map.option.origin_offset[0], map.option.origin_offset[1]);
    if (!first) {
      first = map.key;
      mat.uvScale = scale;
      mat.uvOffset = offset;
    } else if (scale != mat.uvScale || offset != mat.uvOffset) {
      warnings.push_back(fmt::format("material '{}': {}'s -s/-o differ from {}'s; drawn with {}'s",
                                     printable(m.name), map.key, first, first));
    }
  }
}

// d / Tr, alpha-tested at 0.5 for the whole material; map_d is not read.
void opacity(const tinyobj::material_t& m, ObjMaterial& mat, std::vector<std::string>& warnings) {
  mat.opacity = std::clamp(m.dissolve, 0.0f, 1.0f);
  if (mat.opacity < 1.0f)
    warnings.push_back(fmt::format(
        "material '{}': d {} (or Tr {}): shadelab does not blend, it alpha-tests at 0.5; its "
        "faces are {}",
        printable(m.name), mat.opacity, 1.0f - mat.opacity,
        mat.opacity < kObjAlphaCutoff ? "left out" : "drawn opaque"));
  if (!m.alpha_texname.empty())
    warnings.push_back(fmt::format("material '{}': map_d '{}' is not read (only d is)",
                                   printable(m.name), printable(m.alpha_texname)));
}

bool finiteMaterial(const tinyobj::material_t& m) {
  const tinyobj::texture_option_t* options[] = {&m.diffuse_texopt, &m.normal_texopt, &m.bump_texopt,
                                                &m.emissive_texopt};
  std::vector<float> values = {m.shininess, m.dissolve};
  for (int c = 0; c < 3; ++c)
    values.insert(values.end(), {m.diffuse[c], m.specular[c], m.emission[c]});
  for (const tinyobj::texture_option_t* o : options)
    values.insert(values.end(), {o->scale[0], o->scale[1], o->origin_offset[0], o->origin_offset[1],
                                 o->bump_multiplier});
  return std::all_of(values.begin(), values.end(), [](float v) { return std::isfinite(v); });
}

}  // namespace

Result<std::vector<ObjMaterial>> convertMaterials(const std::vector<tinyobj::material_t>& in,
                                                  const std::string& baseDir,
                                                  std::vector<std::string>& warnings) {
  std::vector<ObjMaterial> out;
  for (const tinyobj::material_t& m : in) {
    ObjMaterial mat{.name = m.name, .diffuse = {m.diffuse[0], m.diffuse[1], m.diffuse[2]}};
    glm::vec3 ks(m.specular[0], m.specular[1], m.specular[2]);
    if (!finiteMaterial(m))
      return makeError(
          "material '{}': Kd, Ks, Ke, Ns and the maps' -s, -o and -bm must be finite "
          "numbers",
          printable(m.name));
    if (ks != glm::vec3(0.0f)) {  // tinyobjloader reads a missing Ks as 0: keep the scene's
      mat.specular = ks;
      mat.shininess = std::max(m.shininess, 1.0f);
    }
    mat.emissive = glm::max(glm::vec3(m.emission[0], m.emission[1], m.emission[2]), 0.0f);
    if (!m.diffuse_texname.empty())
      mat.texture =
          loadMap(m.name, "map_Kd", m.diffuse_texname, baseDir, mat.texturePath, warnings);
    normalMapOf(m, baseDir, mat, warnings);
    if (!m.emissive_texname.empty())
      mat.emissiveMap =
          loadMap(m.name, "map_Ke", m.emissive_texname, baseDir, mat.emissiveMapPath, warnings);
    uvOptions(m, mat, warnings);
    opacity(m, mat, warnings);
    out.push_back(std::move(mat));
  }
  return out;
}

std::vector<std::string_view> splitWords(std::string_view line) {
  std::vector<std::string_view> words;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

bool LibraryReader::operator()(const std::string& id, std::vector<tinyobj::material_t>* materials,
                               std::map<std::string, int>* names, std::string* warn,
                               std::string* err) {
  std::string text;
  if (libraries_) {
    auto it = libraries_->find(id);
    if (it == libraries_->end()) return false;
    text = it->second;
  } else {
    auto path = findReferencedFile(dir_, id);
    if (!path) return false;
    auto read = readTextFile(*path);
    if (!read) return false;
    text = std::move(*read);
  }
  std::istringstream in(completeMapOptions(text));
  tinyobj::LoadMtl(names, materials, &in, warn, err);
  return true;
}

}  // namespace shadelab
