// Pieces every demo shares: common Params, the hero mesh (teapot or --set mesh=file.obj), textures.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "base/error.h"
#include "base/params.h"
#include "scene/scene.h"

namespace shadelab {

// Defaults a demo gives the common Params.
struct CommonDefaults {
  glm::vec3 eye{0.0f, 2.6f, 4.2f};
  glm::vec3 target{0.0f, 0.7f, 0.0f};
  float fov = 1.2f;  // radians, the course template's
  glm::vec3 lightPos{0.0f, 10.0f, 0.0f};
  glm::vec3 lightColor{10.0f, 10.0f, 8.0f};  // slide 27
  float exposure = 5.0f;
};

// camera.eye, camera.target, camera.up, camera.fov, light0.pos, light0.color, light0.on,
// exposure, mesh.
void declareCommonParams(Params& params, const CommonDefaults& defaults = {});
// Camera and light 0 from the Params (light color times exposure).
void applyCommonParams(Scene& scene, const Params& params);

// The object a demo shows: Newell's teapot scaled by `scale`, or the OBJ named by the `mesh`
// Param, fitted to the teapot's size and set on y = 0. Its parts use `material` unless the OBJ
// brings its own. Returns the node (name `name`), not yet added to the scene's tree.
Result<Node> createHeroNode(Scene& scene, const Params& params, const std::string& name,
                            float scale, const Material& material,
                            std::vector<std::string>& warnings);

// Texture from the path Param `param`, or `fallback()` when it is empty. Returns its index.
Result<int> addTextureParam(Scene& scene, const Params& params, const std::string& param,
                            const std::function<Image8()>& fallback);

}  // namespace shadelab
