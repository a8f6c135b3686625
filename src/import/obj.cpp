// OBJ import: a strict pre-scan (line-numbered errors), then tinyobjloader, then mesh building.
#include "import/obj.h"
#include "import/obj_materials.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "base/file.h"
#include "base/image_io.h"

namespace shadelab {

namespace {

namespace fs = std::filesystem;

// Checks what tinyobjloader accepts silently: numbers that are not finite, indices of 0, past
// the end, before the start or beyond int; and warns of missing material libraries.
class PreScan {
 public:
  PreScan(const std::string& name, const std::string& baseDir, const ObjLibraries* libraries,
          std::vector<std::string>& warnings)
      : name_(name), baseDir_(baseDir), libraries_(libraries), warnings_(warnings) {}

  Result<void> run(std::string_view text) {
    int lineNumber = 0;
    size_t pos = 0;
    // Lines end at \n, \r\n or a lone \r (old Mac files), as tinyobjloader reads them.
    while (pos <= text.size()) {
      size_t end = text.find_first_of("\r\n", pos);
      if (end == std::string_view::npos) end = text.size();
      ++lineNumber;
      if (auto r = line(text.substr(pos, end - pos), lineNumber); !r) return r;
      pos = end + (text.substr(end, 2) == "\r\n" ? 2 : 1);
    }
    if (colored_ > 0 && colored_ < positions_)
      warnings_.push_back(fmt::format(
          "{}: {} of the {} vertices have colors (v x y z r g b); drawn without vertex colors",
          name_, colored_, positions_));
    return {};
  }

 private:
  Result<void> line(std::string_view text, int n) {
    auto words = splitWords(text);
    if (words.empty() || words[0].front() == '#') return {};
    std::string_view key = words[0];
    if (key == "v" || key == "vt" || key == "vn") {
      size_t need = key == "vt" ? 1 : 3;
      if (words.size() < need + 1)
        return makeError("{}:{}: '{}' needs {} numbers, found {}", name_, n, printable(key), need,
                         words.size() - 1);
      for (size_t i = 1; i < words.size(); ++i)
        if (auto r = finite(words[i], n); !r) return r;
      (key == "v" ? positions_ : key == "vt" ? uvs_ : normals_)++;
      if (key == "v" && words.size() >= 7) ++colored_;
    } else if (key == "f" || key == "l" || key == "p") {
      for (size_t i = 1; i < words.size(); ++i)
        if (auto r = faceVertex(words[i], n); !r) return r;
    } else if (key == "mtllib") {
      for (size_t i = 1; i < words.size(); ++i)
        if (libraries_ ? !libraries_->count(std::string(words[i]))
                       : !findReferencedFile(baseDir_, std::string(words[i])))
          warnings_.push_back(fmt::format(
              "{}:{}: material library '{}' not found (looked in {}); its materials are drawn "
              "in the base material",
              name_, n, printable(words[i]), printable(baseDir_.empty() ? "." : baseDir_)));
    }
    return {};
  }

  Result<void> finite(std::string_view word, int n) {
    std::string s(word);
    char* end = nullptr;
    errno = 0;
    double v = std::strtod(s.c_str(), &end);
    if (end == s.c_str() || *end != '\0')
      return makeError("{}:{}: '{}' is not a number", name_, n, printable(word));
    if (!std::isfinite(v) || errno == ERANGE || std::abs(v) > 3.4e38)
      return makeError("{}:{}: '{}' is not a finite 32-bit number", name_, n, printable(word));
    // tinyobjloader reads decimal forms only (1, -1.5, .5, 5., 1e+2, 1E-3): a hexadecimal
    // float, which strtod takes, would be read as its leading 0.
    if (word.find_first_not_of("0123456789+-.eE") != std::string_view::npos)
      return makeError("{}:{}: '{}' is not a decimal number (hexadecimal numbers are not read)",
                       name_, n, printable(word));
    return {};
  }

  // "v", "v/t", "v//n", "v/t/n": each index 1-based, or negative (relative to the end so far).
  Result<void> faceVertex(std::string_view word, int n) {
    const long counts[3] = {positions_, uvs_, normals_};
    const char* what[3] = {"vertex", "texture coordinate", "normal"};
    for (int slot = 0; slot < 3 && !word.empty(); ++slot) {
      size_t slash = word.find('/');
      std::string_view part = word.substr(0, slash);
      word = slash == std::string_view::npos ? std::string_view() : word.substr(slash + 1);
      if (part.empty()) continue;
      long long idx = 0;
      auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), idx);
      if (ec == std::errc::result_out_of_range ||
          (ec == std::errc() && (idx > INT32_MAX || idx < INT32_MIN)))
        return makeError("{}:{}: {} index {} overflows a 32-bit integer", name_, n, what[slot],
                         part);
      if (ec != std::errc() || ptr != part.data() + part.size())
        return makeError("{}:{}: '{}' is not a {} index", name_, n, printable(part), what[slot]);
      if (idx == 0)
        return makeError("{}:{}: {} index 0 is invalid (OBJ indices start at 1)", name_, n,
                         what[slot]);
      if (idx > counts[slot])
        return makeError("{}:{}: {} index {} is past the end ({} defined so far)", name_, n,
                         what[slot], idx, counts[slot]);
      if (idx < 0 && -idx > counts[slot])
        return makeError("{}:{}: relative {} index {} reaches before the first ({} defined so far)",
                         name_, n, what[slot], idx, counts[slot]);
    }
    return {};
  }

  const std::string& name_;
  const std::string& baseDir_;
  const ObjLibraries* libraries_;
  std::vector<std::string>& warnings_;
  long positions_ = 0, uvs_ = 0, normals_ = 0, colored_ = 0;
};

struct VertexKey {
  int v, t, n;
  bool operator==(const VertexKey&) const = default;
};
struct VertexKeyHash {
  size_t operator()(const VertexKey& k) const {
    return (size_t(uint32_t(k.v)) * 73856093u) ^ (size_t(uint32_t(k.t)) * 19349663u) ^
           (size_t(uint32_t(k.n)) * 83492791u);
  }
};

// Builds one part's mesh from tinyobj faces; drops degenerate triangles.
struct PartBuilder {
  Mesh mesh;
  bool missingNormals = false;
  std::unordered_map<VertexKey, uint32_t, VertexKeyHash> map;

  uint32_t vertex(const tinyobj::attrib_t& a, const tinyobj::index_t& i) {
    VertexKey key{i.vertex_index, i.texcoord_index, i.normal_index};
    auto [it, inserted] = map.try_emplace(key, uint32_t(mesh.positions.size()));
    if (!inserted) return it->second;
    const float* p = &a.vertices[3 * size_t(i.vertex_index)];
    mesh.positions.emplace_back(p[0], p[1], p[2]);
    if (i.normal_index >= 0) {
      const float* q = &a.normals[3 * size_t(i.normal_index)];
      glm::vec3 nrm(q[0], q[1], q[2]);
      float len = glm::length(nrm);
      missingNormals |= !(len > 0.0f);
      mesh.normals.push_back(len > 0.0f ? nrm / len : glm::vec3(0.0f));
    } else {
      missingNormals = true;
      mesh.normals.emplace_back(0.0f);
    }
    if (!a.colors.empty()) {  // every `v` gave r g b (else tinyobjloader keeps none)
      const float* c = &a.colors[3 * size_t(i.vertex_index)];
      mesh.colors.emplace_back(c[0], c[1], c[2], 1.0f);
    }
    if (i.texcoord_index >= 0) {
      const float* t = &a.texcoords[2 * size_t(i.texcoord_index)];
      mesh.uvs.emplace_back(t[0], 1.0f - t[1]);
    } else {
      mesh.uvs.emplace_back(0.0f);
    }
    return it->second;
  }
};

bool indexInRange(const tinyobj::index_t& i, const tinyobj::attrib_t& a) {
  auto ok = [](int idx, size_t count, bool optional) {
    return (optional && idx == -1) || (idx >= 0 && size_t(idx) < count);
  };
  return ok(i.vertex_index, a.vertices.size() / 3, false) &&
         ok(i.normal_index, a.normals.size() / 3, true) &&
         ok(i.texcoord_index, a.texcoords.size() / 2, true);
}

// The text as tinyobjloader should read it. It reads '\\' in an mtllib line as an escape ("\\ "
// is a space in a name), so a Windows path's separators would vanish: they become '/'. It
// loads a library where the line stands, so a `usemtl` above it would find no material: then
// every library is named on a first line and the lines themselves become comments (line
// numbers in tinyobjloader's own messages are then one more; ours come from the pre-scan).
std::string textForTinyobj(std::string_view text) {
  std::string out(text);
  std::vector<size_t> libraryLines;  // where each mtllib line's keyword starts
  bool usedBeforeLoaded = false, sawUse = false;
  for (size_t line = 0; line < out.size();) {
    size_t end = out.find_first_of("\r\n", line);
    if (end == std::string::npos) end = out.size();
    size_t start = out.find_first_not_of(" \t", line);
    if (start < end && out.compare(start, 7, "usemtl ") == 0) sawUse = true;
    if (start < end && out.compare(start, 7, "mtllib ") == 0) {
      for (size_t i = start; i + 1 < end; ++i)
        if (out[i] == '\\' && out[i + 1] != ' ') out[i] = '/';
      usedBeforeLoaded |= sawUse;
      libraryLines.push_back(start);
    }
    line = end + 1;
  }
  if (!usedBeforeLoaded) return out;
  std::string first = "mtllib";
  for (size_t start : libraryLines) {
    size_t end = std::min(out.find_first_of("\r\n", start), out.size());
    first.append(" ").append(out, start + 7, end - start - 7);  // (GCC 12 -O3 misreads " " + s)
    out[start] = '#';
  }
  return first + "\n" + out;
}

// One part per material used by the shape; degenerate faces are counted, not kept.
Result<void> addShapeParts(const tinyobj::shape_t& shape, const tinyobj::attrib_t& attrib,
                           const std::string& name, ObjModel& model, size_t& degenerate,
                           size_t& cutOut) {
  std::map<int, PartBuilder> parts;  // by material id, in a stable order
  size_t offset = 0;
  for (size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
    size_t count = shape.mesh.num_face_vertices[f];
    int material = f < shape.mesh.material_ids.size() ? shape.mesh.material_ids[f] : -1;
    if (material < -1 || material >= int(model.materials.size())) material = -1;
    const tinyobj::index_t* idx = &shape.mesh.indices[offset];
    offset += count;
    if (count != 3) continue;  // tinyobj triangulates; anything else is not a face
    if (material >= 0 && model.materials[size_t(material)].opacity < kObjAlphaCutoff) {
      ++cutOut;
      continue;
    }
    for (int k = 0; k < 3; ++k)
      if (!indexInRange(idx[k], attrib)) return makeError("{}: face index out of range", name);
    PartBuilder& part = parts[material];
    uint32_t a = part.vertex(attrib, idx[0]), b = part.vertex(attrib, idx[1]),
             c = part.vertex(attrib, idx[2]);
    const auto& p = part.mesh.positions;
    if (glm::length(glm::cross(p[b] - p[a], p[c] - p[a])) <= 0.0f) {
      ++degenerate;
      continue;
    }
    part.mesh.indices.insert(part.mesh.indices.end(), {a, b, c});
  }
  for (auto& [material, part] : parts) {
    if (part.mesh.indices.empty()) continue;
    const ObjMaterial* m = material >= 0 ? &model.materials[size_t(material)] : nullptr;
    if (m && (m->uvScale != glm::vec2(1.0f) || m->uvOffset != glm::vec2(0.0f))) {
      // -s and -o act in OBJ's UV space, whose v runs up: ours is 1 - v.
      for (glm::vec2& uv : part.mesh.uvs)
        uv = {uv.x * m->uvScale.x + m->uvOffset.x,
              1.0f - ((1.0f - uv.y) * m->uvScale.y + m->uvOffset.y)};
    }
    if (part.missingNormals) computeNormals(part.mesh);
    computeTangents(part.mesh);
    model.parts.push_back({shape.name, std::move(part.mesh), material});
  }
  return {};
}

// The text without a UTF-8 byte order mark, or an error for what is not OBJ text at all.
Result<std::string_view> checkText(const std::string& raw, const std::string& name) {
  if (raw.empty()) return makeError("{}: file is empty, expected an OBJ mesh", name);
  bool utf16Bom = raw.size() >= 2 && (uint8_t(raw[0]) == 0xFF || uint8_t(raw[0]) == 0xFE);
  if (utf16Bom || raw.find('\0') != std::string::npos)
    return makeError("{}: looks like UTF-16 or binary data; expected an ASCII/UTF-8 OBJ text file",
                     name);
  std::string_view text = raw;
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  return text;
}

}  // namespace

Result<ObjModel> parseObj(const std::string& rawText, const std::string& name,
                          const std::string& baseDir, const ObjLibraries* libraries) {
  auto text = checkText(rawText, name);
  if (!text) return text.error();
  ObjModel model;
  if (auto r = PreScan(name, baseDir, libraries, model.warnings).run(*text); !r) return r.error();

  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  std::istringstream stream{textForTinyobj(*text)};
  LibraryReader reader(baseDir, libraries);
  if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &stream, &reader,
                        /*triangulate=*/true, /*default_vcols_fallback=*/false)) {
    size_t start = err.find_first_not_of(" \r\n"), end = err.find_first_of("\r\n", start);
    std::string first = start == std::string::npos ? "" : err.substr(start, end - start);
    return makeError("{}: {}", name,
                     first.empty() ? std::string("cannot parse OBJ") : printable(first));
  }

  std::vector<std::string> materialWarnings;
  auto mats = convertMaterials(materials, baseDir, materialWarnings);
  if (!mats) return makeError("{}: {}", name, mats.error().message);
  model.materials = std::move(*mats);
  for (const std::string& w : materialWarnings) model.warnings.push_back(name + ": " + w);
  // tinyobjloader's own, once each; a missing library was named by the pre-scan.
  std::istringstream warnings(warn);
  std::set<std::string> seen;
  for (std::string line; std::getline(warnings, line);)
    if (!line.empty() && !line.starts_with("Failed to load material file") &&
        seen.insert(line).second)
      model.warnings.push_back(fmt::format("{}: {}", name, printable(line)));

  size_t degenerate = 0, linesOrPoints = 0, cutOut = 0;
  for (const tinyobj::shape_t& shape : shapes) {
    linesOrPoints += shape.lines.indices.size() + shape.points.indices.size();
    if (auto r = addShapeParts(shape, attrib, name, model, degenerate, cutOut); !r)
      return r.error();
  }
  if (degenerate)
    model.warnings.push_back(
        fmt::format("{}: dropped {} degenerate face(s) of zero area", name, degenerate));
  if (model.parts.empty()) {
    if (cutOut)
      return makeError("{}: every face's material has d < {} (alpha-tested out); nothing to draw",
                       name, kObjAlphaCutoff);
    if (linesOrPoints)
      return makeError("{}: has only points or lines, no faces; expected a triangle mesh", name);
    return makeError("{}: has no faces; expected a triangle mesh", name);
  }
  return model;
}

Result<ObjModel> loadObj(const std::string& path) {
  auto text = readTextFile(path);
  if (!text) return text.error();
  return parseObj(*text, path, fs::path(path).parent_path().string());
}

}  // namespace shadelab
