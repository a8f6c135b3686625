// A loaded scene file's document and what building it needs (internal to scenefile/).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "base/shader_params.h"
#include "builtin/common.h"
#include "scene/scene.h"
#include "scenefile/values.h"

namespace shadelab::scene_file {

struct Doc {
  std::string path;  // the file, for messages
  std::string dir;   // paths in the file are relative to it
  Json json;
  // Per custom material: its shaders' annotated uniforms (each also a Param of the same name).
  std::map<std::string, std::vector<ShaderParam>> annotated;
  // A folder no path in the file may leave (`grade`: a submission's); empty: anywhere. The
  // first path that leaves it (symbolic links followed) is kept, and loading fails with it.
  std::string confine;
  mutable std::string escaped;
  // What reading it warned of (Shadertoy's JSON: an input not fed), given with every build.
  std::vector<std::string> warnings;
};

// Indices of what the document names (textures, materials, meshes), by name.
struct Names {
  std::map<std::string, int> textures, materials, meshes, volumes;
};

// The index `v` names in `table` (what: "texture", "mesh", ...), or an error listing the names.
Result<int> lookup(const std::map<std::string, int>& table, const JsonValue& v, const char* what);
// A field of an object into `out` when the key is there (typed and range-checked).
Result<void> field(const JsonValue& v, const char* key, float& out, float lo, float hi);
Result<void> field(const JsonValue& v, const char* key, bool& out);
Result<void> field(const JsonValue& v, const char* key, glm::vec3& out, float lo, float hi);
Result<Texture> texture(const Doc& doc, const JsonValue& v, const std::string& name);
// Doc::annotated's key for the i-th screen pass (materials are keyed by their names).
inline std::string passKey(size_t i) {
  return "passes[" + std::to_string(i) + "]";
}
// The values the Params give the annotated uniforms of Doc::annotated[key].
std::map<std::string, UniformValue> annotatedValues(const Doc& doc, const std::string& key,
                                                    const Params& params);
// A material's (or a pass's) "bind" and "attributes" (raster/feeds.h), each value checked here.
Result<void> feedBindings(const JsonValue& v, Material& m);
Result<Material> material(const Doc& doc, const JsonValue& v, const std::string& name,
                          const Names& names, const Params& params);
Result<Mesh> mesh(const JsonValue& v);
// A GLSL-style name: a letter or _, then letters, digits or _ (at most 64).
bool isIdentifier(const std::string& s);
// A node's translate * rotate (degrees about x, then y, then z) * scale, or its "matrix".
Result<glm::mat4> nodeTransform(const JsonValue& v);
// translate(t) * rotate(z) * rotate(y) * rotate(x) * scale(s), rotations in degrees: how a
// node's and a keyframe's transforms are composed.
glm::mat4 composeTransform(glm::vec3 t, glm::vec3 degrees, glm::vec3 s);

// The common Params' defaults from the file's camera, lights and shadow map.
Result<CommonDefaults> commonDefaults(const JsonValue& root);
// The file's own Params, then those its custom shaders annotate (recorded in doc.annotated).
Result<std::vector<Param>> fileParams(Doc& doc, const JsonValue& root, const Params& common);

// The file's path for a path written in it.
std::string resolvePath(const Doc& doc, const std::string& path);

// Builds the scene from the document with these Params (textures, materials, meshes, nodes,
// environment); the camera, lights and exposure come from the common Params.
Result<Scene> build(const Doc& doc, const Params& params, std::vector<std::string>& warnings);
// (The "animation": scenefile/animation.h, parsed once.)

}  // namespace shadelab::scene_file
