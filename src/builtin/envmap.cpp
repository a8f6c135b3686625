// Scene `envmap` (slide 43): a mirror-finish teapot and a glass sphere floating in the sky; each
// pixel reflects the view vector about the normal and looks the result up in the sky's cube map.
#include <glm/gtc/matrix_transform.hpp>

#include "builtin/common.h"
#include "builtin/scene_spec.h"
#include "scene/shapes.h"
#include "scene/transform.h"

namespace shadelab {

namespace {

// An object's finish: <object>.finish, .reflectivity, .ior, .color, .gloss.
struct FinishKeys {
  explicit FinishKeys(const std::string& object)
      : finish{object + ".finish"},
        reflectivity{object + ".reflectivity"},
        ior{object + ".ior"},
        gloss{object + ".gloss"},
        color{object + ".color"} {}
  StringKey finish;
  FloatKey reflectivity, ior, gloss;
  Vec3Key color;
};
const FinishKeys kTeapotFinish{"teapot"}, kSphereFinish{"sphere"};
const glm::vec3 kSpinnerOffset{-1.3f, 0.0f, 0.0f};  // the teapot spins about its own axis there

void declareFinish(Params& p, const FinishKeys& k, const std::string& finish, glm::vec3 color) {
  p.addChoice(k.finish, finish, {"mirror", "fresnel", "glass"},
              "mirror: constant reflectance; fresnel: Schlick, stronger at grazing angles; "
              "glass: Fresnel reflection over refracted sky");
  p.addFloat(k.reflectivity, 0.9f, 0.0f, 1.0f,
             "reflectance facing the eye (mirror and fresnel finishes)");
  p.addFloat(k.ior, 1.5f, 1.0f, 3.0f, "index of refraction (glass)");
  p.addColor(k.color, color, 1.0f, "diffuse color under the reflection (linear)");
  p.addFloat(
      k.gloss, 0.0f, 0.0f, 100000.0f,
      "0: a sharp reflection; else the exponent of a glossy lobe around R (lower: blurrier)");
}

Material finishMaterial(const Params& p, const FinishKeys& k) {
  Material m{.technique = Technique::EnvironmentMap,
             .color = p.get(k.color),
             .specular = glm::vec3(0.5f),
             .shininess = 200.0f,
             .reflectivity = p.get(k.reflectivity),
             .glossiness = p.get(k.gloss),
             .ior = p.get(k.ior)};
  const std::string& finish = p.get(k.finish);
  m.fresnel = finish != "mirror";
  if (finish == "glass") {
    float f0 = (m.ior - 1.0f) / (m.ior + 1.0f);
    m.reflectivity = f0 * f0;  // 0.04 for ior 1.5
    m.transmission = 1.0f;
  }
  return m;
}

void declare(Params& p) {
  declareSkyParams(p);
  declareFinish(p, kTeapotFinish, "mirror", {0.05f, 0.05f, 0.05f});
  declareFinish(p, kSphereFinish, "glass", {0.0f, 0.0f, 0.0f});
  p.addFloat(kSpin, 0.5f, -20.0f, 20.0f, "teapot rotation speed about y, radians per second");
}

Result<Scene> build(const Params& p, std::vector<std::string>& warnings) {
  Scene scene;
  if (auto r = applySkyParams(scene, p); !r) return r.error();
  auto hero = createHeroNode(scene, p, "teapot", 0.4f, finishMaterial(p, kTeapotFinish), warnings);
  if (!hero) return hero.error();
  // An OBJ's own materials keep their colors and textures and take the finish.
  scene.root.add(
      {.name = "spinner", .local = translate(kSpinnerOffset), .children = {std::move(*hero)}});
  scene.root.add({.name = "sphere",
                  .local = translate({1.9f, 0.9f, 0.3f}) * scale(glm::vec3(0.9f)),
                  .mesh = scene.addMesh(createSphere({.slices = 96, .stacks = 48})),
                  .material = scene.addMaterial(finishMaterial(p, kSphereFinish))});
  return scene;
}

void animate(Scene& scene, const Params& p, float t) {
  spinSpinner(scene, p, t, kSpinnerOffset);
}

}  // namespace

SceneSpec envmapSpec() {
  return {.name = "envmap",
          .description =
              "slide 43: a mirror teapot and a glass sphere in the sky, reflecting "
              "(and refracting) a cube map",
          .common = {.eye = {0.0f, 1.4f, 6.2f},
                     .target = {0.2f, 0.8f, 0.0f},
                     .fov = 0.9f,
                     .lights = {{.position = {3.0f, 6.0f, 4.0f}}},
                     .specular = true,
                     .exposure = 3.0f},
          .declare = declare,
          .build = build,
          .animate = animate,
          .motion = kSpinnerMotion};
}

}  // namespace shadelab
