// Model files (OBJ, glTF, GLB) as subtrees of a scene, and fitting one into a scene's space.
#pragma once

#include <string>
#include <vector>

#include "base/error.h"
#include "scene/scene.h"

namespace shadelab {

// Loads the model at `path` and adds its meshes, textures and materials to `scene`; returns its
// root node (not yet in the scene's tree). Each material starts from `material` and takes the
// file's colors, maps and specular (glTF by phongFromMetallicRoughness); a Phong surface that
// gains a normal map takes Technique::NormalMap. Parts without a material use
// `defaultMaterial`. Warnings are appended; `extensions`, when given, gets the glTF extensions the
// file uses.
Result<Node> importModel(Scene& scene, const std::string& path, const Material& material,
                         int defaultMaterial, std::vector<std::string>& warnings,
                         std::vector<std::string>* extensions = nullptr);

// The model's bounds in its parent's space (its own local transform applied); min > max when it
// has no vertices.
Bounds modelBounds(const Scene& scene, const Node& model);

// Scales and moves `model` (its local transform) so that its largest extent is `size`,
// centered in x and z, resting on y = 0. Fails on an empty or degenerate model.
Result<void> fitModel(const Scene& scene, Node& model, float size);

}  // namespace shadelab
