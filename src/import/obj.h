// Wavefront OBJ import through tinyobjloader, with every index and number checked first.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "base/error.h"
#include "base/image.h"
#include "scene/mesh.h"

namespace shadelab {

inline constexpr float kObjAlphaCutoff = 0.5f;

struct ObjMaterial {
  std::string name;
  glm::vec3 diffuse{0.8f};            // Kd, linear
  std::string texturePath;            // map_Kd resolved against the .mtl's folder; "" when none
  Image8 texture;                     // loaded map_Kd, empty when none
  std::optional<glm::vec3> specular;  // Ks, when the file gives a non-zero one
  float shininess = 32.0f;            // Ns, with Ks
  std::string normalMapPath;          // `norm` (or a `bump` that is one): tangent space, green up
  Image8 normalMap;                   // loaded `norm`, empty when none
  float normalScale = 1.0f;           // the normal map's -bm
  glm::vec3 emissive{0.0f};           // Ke, linear
  std::string emissiveMapPath;        // map_Ke
  Image8 emissiveMap;                 // loaded map_Ke, empty when none
  // map_Kd's -s and -o (u, v), in OBJ's UV space (v up), baked into the parts' UVs; the other
  // maps are drawn with them too (a warning where theirs differ).
  glm::vec2 uvScale{1.0f}, uvOffset{0.0f};
  // d (or 1 - Tr). shadelab does not blend: a material is alpha-tested at 0.5 as a whole, its
  // faces left out below it and opaque above it (a warning either way).
  float opacity = 1.0f;
};

// One shape's faces that share a material.
struct ObjPart {
  std::string name;
  Mesh mesh;
  int material = -1;  // index into ObjModel::materials, -1 for none
};

struct ObjModel {
  std::vector<ObjPart> parts;
  std::vector<ObjMaterial> materials;
  std::vector<std::string> warnings;  // e.g. degenerate faces dropped
};

// Fails with "file:line: what, expected what" on: an index past the end, before the start or
// overflowing int; a nan/inf/overflowing number; no faces at all (only points or lines, or an
// empty file); UTF-16 or binary input. A missing or unreadable .mtl or texture is a warning (the
// materials keep their colors); files are looked for as findReferencedFile does, so paths with
// '\' or from another machine are found next to the model. Normals are generated when missing;
// v is flipped so that v = 0 is the top row of an image, as everywhere in shadelab.
Result<ObjModel> loadObj(const std::string& path);
// Material libraries' texts by the name `mtllib` gives: in place of files (the fuzzer's).
using ObjLibraries = std::map<std::string, std::string>;
Result<ObjModel> parseObj(const std::string& text, const std::string& name,
                          const std::string& baseDir, const ObjLibraries* libraries = nullptr);

}  // namespace shadelab
