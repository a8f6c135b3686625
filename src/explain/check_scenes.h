// The small scenes check's properties are made of: slide 27's floor, a sphere, a bumped plane,
// a plane under the sky, a furred sphere; each with the checked shader on its subject.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "explain/check.h"
#include "scene/material.h"
#include "scene/scene.h"

namespace shadelab::checking {

inline constexpr const char* kSubject = "subject";  // the node (or nodes) a property judges

bool lit(Technique t);
bool specular(Technique t);
std::function<bool(Technique)> only(Technique want);

// What a property's scene is made from: the checked technique, and its shader's files.
struct Maker {
  Technique technique;
  const CheckedShader& shader;
  std::map<std::string, UniformValue> uniforms;  // its annotated Params, at their defaults

  Material material(glm::vec3 color = {0.8f, 0.55f, 0.35f}) const;
};

Scene emptyScene(glm::vec3 eye, glm::vec3 target, float fov);
// A point light of slide 27's intensity, (10, 10, 8).
Light pointLight(glm::vec3 position);
void addNode(Scene& s, const std::string& name, Mesh mesh, Material m, glm::mat4 local);
Mesh floorMesh();
// The floor of slide 27: a plane under a point light, seen from above at a slant.
Scene floorScene(Material m, glm::vec3 offset = glm::vec3(0.0f));
Scene sphereScene(const Maker& k, Material m, glm::mat4 local, glm::vec3 light,
                  glm::vec3 eye = {0, 0.4f, 3.2f});
// A plain floor without its specular term: irradiance alone.
Material matte(const Maker& k);
// A tangent-space normal map leaning by `tilt`; green-down: stored as DirectX writes it.
Texture bumpMap(int channels, bool greenDown = false, glm::vec2 tilt = {0.45f, -0.3f});
// The matte floor under a light of another type, pointing along `direction`.
Scene floorLitBy(const Maker& k, LightType type, glm::vec3 direction);
// A normal-mapped plane at `local`, under a light close enough to rake the bumps.
Scene bumpScene(const Maker& k, Texture map, glm::mat4 local, Mesh mesh,
                std::function<void(Material&)> tweak = {});
Mesh bumpPlane();
// The sky a reflection or a refraction looks up.
Scene skyScene(glm::vec3 eye);
// Every material's color moved into a one-color texture (the lecture's shaders read it alone).
Scene albedoInTextures(Scene s);
// A dark plane at `local` under the sky, its material as `tweak` makes it (a mirror, glass).
Scene skyPlane(const Maker& k, glm::vec3 eye, float halfSize, glm::mat4 local,
               const std::function<void(Material&)>& tweak);
// A strand texture of `lengths` (a square of cells, row by row), read as the nearest texel.
Texture strandTexture(const std::vector<float>& lengths);
// A furred sphere, every strand as long as the fur, `tweak` for gravity or lag.
Scene furSphere(const Maker& k, const std::function<void(Scene&, Material&)>& tweak = {});

}  // namespace shadelab::checking
