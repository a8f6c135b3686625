// A loaded scene file's document and what building and animating it need (internal to demos/).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "base/shader_params.h"
#include "demos/scene_values.h"
#include "scene/scene.h"

namespace shadelab::scene_file {

struct Doc {
  std::string path;  // the file, for messages
  std::string dir;   // paths in the file are relative to it
  Json json;
  // Per custom material: its shaders' annotated uniforms (each also a Param of the same name).
  std::map<std::string, std::vector<ShaderParam>> annotated;
};

// The file's path for a path written in it.
std::string resolvePath(const Doc& doc, const std::string& path);

// Builds the scene from the document with these Params (textures, materials, meshes, nodes,
// environment); the camera, lights and exposure come from the common Params.
Result<Scene> build(const Doc& doc, const Params& params, std::vector<std::string>& warnings);
// Poses it at time t: each "animation" entry in order.
Result<void> animate(const Doc& doc, Scene& scene, const Params& params, float t);

}  // namespace shadelab::scene_file
