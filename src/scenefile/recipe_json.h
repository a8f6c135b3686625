// A scene file's recipes — built-in shapes, procedural textures, the procedural sky — read and
// written by one table of fields per recipe, so that what `shadelab export` writes is exactly
// what loading reads back.
#pragma once

#include <functional>
#include <string>

#include "scene/recipes.h"
#include "scenefile/values.h"

namespace shadelab::scene_file {

// {"shape": "plane", "half_size": 8, ...}
Result<MeshRecipe> meshRecipe(const JsonValue& v);
OrderedJson writeMeshRecipe(const MeshRecipe& recipe);  // a shape's, not monostate

// {"procedural": "wood", "planks": 8, ...} or {"file": "x.png", "channels": 3}, with the
// texture's own keys (`extraKeys`: srgb, anisotropy) allowed beside the recipe's. A file's path
// is as written.
Result<TextureRecipe> textureRecipe(const JsonValue& v, std::span<const char* const> extraKeys);
// `path` maps a file's path to what the written file says.
OrderedJson writeTextureRecipe(const TextureRecipe& recipe,
                               const std::function<std::string(const std::string&)>& path);

// The procedural sky's fields ("sun", "zenith", ...) of an "environment" object, which may also
// hold `extraKeys`.
Result<SkyDesc> skyRecipe(const JsonValue& v, std::span<const char* const> extraKeys);
OrderedJson writeSkyRecipe(const SkyDesc& sky);

// A float as the shortest decimal that reads back as the same float; a vec3 as [x, y, z].
OrderedJson floatJson(float f);
OrderedJson vec3Json(glm::vec3 v);

}  // namespace shadelab::scene_file
