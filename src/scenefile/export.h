// `shadelab export`: a scene — built-in or a file — written as a scene file that loads as the
// same scene (docs/scene-format.md, "Export").
#pragma once

#include <string>
#include <vector>

#include "base/error.h"
#include "builtin/scene_spec.h"

namespace shadelab {

// The scene file's text for `spec` with these Params: its nodes, built-in meshes and procedural
// textures by their recipes, materials, camera, lights, sky and settings. A scene whose motion
// the format can say (SceneSpec::motion) is written at rest with that animation, and the Params the
// animation names are declared in the file with their current values as defaults; any other is
// written posed at time t. Paths are written relative to `outputPath`'s folder. A mesh or
// texture with no recipe (from a model file) is an error naming it. The text is checked by
// loading it before it is returned.
Result<std::string> exportScene(const SceneSpec& spec, const Params& params, float t,
                                const std::string& outputPath, std::vector<std::string>& warnings);

}  // namespace shadelab
