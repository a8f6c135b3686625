// Pieces every built-in scene shares: common Params, the hero mesh (teapot or --set mesh=file.obj),
// textures.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "base/error.h"
#include "base/params.h"
#include "scene/scene.h"

namespace shadelab {

// The Params every built-in scene shares (declareCommonParams) and those the shared helpers read.
inline const Vec3Key kCameraEye{"camera.eye"};
inline const FloatKey kCameraFov{"camera.fov"};
inline const Vec3Key kCameraTarget{"camera.target"};
inline const Vec3Key kCameraUp{"camera.up"};
inline const FloatKey kExposure{"exposure"};
inline const StringKey kFloorTexture{"floor.texture"};
inline const StringKey kMesh{"mesh"};
inline const FloatKey kOrbit{"orbit"};
inline const BoolKey kShadows{"shadows"};
inline const IntKey kShadowSize{"shadow.size"};
inline const FloatKey kShadowBias{"shadow.bias"};
inline const FloatKey kShadowNormalOffset{"shadow.normal_offset"};
inline const IntKey kShadowPcf{"shadow.pcf"};
inline const IntKey kShadowSamples{"shadow.samples"};
inline const StringKey kShadowDebug{"shadow.debug"};
inline const IntKey kShadowDebugLight{"shadow.debug_light"};
inline const StringKey kSkyFile{"sky.file"};
inline const FloatKey kSkyIntensity{"sky.intensity"};
inline const Vec3Key kSkySun{"sky.sun"};
inline const FloatKey kSpin{"spin"};

struct LightDefaults {
  glm::vec3 position{0.0f, 10.0f, 0.0f};
  glm::vec3 color{10.0f, 10.0f, 8.0f};  // slide 27
  bool on = true;
  std::optional<glm::vec3> specular;  // with CommonDefaults::specular; default: the color
  LightType type = LightType::Point;
  glm::vec3 direction = Light{}.direction;
  float angle = Light{}.angle;
  float softness = Light{}.softness;
  float radius = Light{}.radius;
};

// lightN.pos, lightN.color, lightN.specular, lightN.on, lightN.type, lightN.direction,
// lightN.angle, lightN.softness, lightN.radius for light N < kMaxLights.
struct LightKeys {
  Vec3Key pos, color, specular;
  BoolKey on;
  StringKey type;
  Vec3Key direction;
  FloatKey angle, softness, radius;
};
const LightKeys& lightKeys(int i);

// Defaults a scene gives the common Params.
struct CommonDefaults {
  glm::vec3 eye{0.0f, 2.6f, 4.2f};
  glm::vec3 target{0.0f, 0.7f, 0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fov = 1.2f;                                       // radians, the course template's
  std::vector<LightDefaults> lights = {LightDefaults{}};  // light0, light1, ...
  bool specular = false;  // the lights get a separate specular color (Phong scenes)
  float exposure = 5.0f;
  bool shadows = false;
  ShadowSettings shadowMap;  // shadow.size, shadow.bias, shadow.normal_offset, shadow.pcf
  bool mesh = true;          // the `mesh` Param (createHeroNode's model); scene files have none
};

// camera.eye, camera.target, camera.up, camera.fov; for each light N: lightN.pos, lightN.color,
// lightN.on (and lightN.specular with `specular`); exposure; mesh.
void declareCommonParams(Params& params, const CommonDefaults& defaults = {});
// Camera, lights, exposure and shadows from the Params. The registry calls both, once: a scene
// declares and reads only its own Params.
void applyCommonParams(Scene& scene, const Params& params);

// The node named "spinner", if any, turned about y by the `spin` Param (radians per second)
// times t, after `offset`: the teapot that spins in most scenes.
void spinSpinner(Scene& scene, const Params& params, float t, glm::vec3 offset = glm::vec3(0.0f));

// Whole animate() functions several scenes share: the spinner turned by `spin` (diffuse, mirror,
// fur), or every light turned about y by `orbit` (phong, normalmap).
void animateSpinner(Scene& scene, const Params& params, float t);
void animateOrbitingLights(Scene& scene, const Params& params, float t);
// The same as SceneSpec::motion, for export.
inline constexpr const char* kSpinnerMotion =
    R"([{"node": "spinner", "spin": {"axis": [0, 1, 0], "speed": "$spin"}}])";
inline constexpr const char* kOrbitingLightsMotion =
    R"([{"lights": "all", "orbit": {"axis": [0, 1, 0], "speed": "$orbit"}}])";

// sky.file, sky.sun, sky.intensity: the environment, procedural unless a file is named.
void declareSkyParams(Params& params);
Result<void> applySkyParams(Scene& scene, const Params& params);

// The object a scene shows: Newell's teapot scaled by `scale`, or the OBJ named by the `mesh`
// Param, fitted to the teapot's size and set on y = 0. Its parts use `material` unless the OBJ
// brings its own. Returns the node (name `name`), not yet added to the scene's tree.
Result<Node> createHeroNode(Scene& scene, const Params& params, const std::string& name,
                            float scale, const Material& material,
                            std::vector<std::string>& warnings);

// A copy of `node` whose every material is a new copy, changed by `edit`: the same meshes with
// other materials (a row of teapots of different exponents).
Node withMaterials(Scene& scene, const Node& node, const std::function<void(Material&)>& edit);

// The wooden floor most scenes stand on: a plane at y = 0 (moved by `offset`) named "floor",
// textured with procedural wood, or with the floor.texture Param's image where the scene
// declares that Param. `material` gives the rest (its texture is replaced).
struct WoodFloorDesc {
  float halfSize = 8.0f;
  float uvRepeat = 1.6f;  // wood texture repeats across the floor
  glm::vec3 offset{0.0f};
  Material material{
      .technique = Technique::Phong, .specular = glm::vec3(0.06f), .shininess = 24.0f};
};
Result<void> addWoodFloor(Scene& scene, const Params& params, const WoodFloorDesc& desc);

// Texture from the path Param `param`, or the `fallback` recipe's when it is empty. Returns its
// index.
Result<int> addTextureParam(Scene& scene, const Params& params, const StringKey& param,
                            const TextureRecipe& fallback);
// The texture a procedural recipe makes (not a file: that can fail). Returns its index.
int addProceduralTexture(Scene& scene, const TextureRecipe& recipe);

}  // namespace shadelab
