// Common demo Params and assets.
#include "demos/common.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <map>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "base/file.h"
#include "base/image_io.h"
#include "scene/gltf.h"
#include "scene/obj.h"
#include "scene/teapot.h"

namespace shadelab {

const LightKeys& lightKeys(int i) {
  static const std::vector<LightKeys> keys = [] {
    std::vector<LightKeys> k;
    for (int n = 0; n < kMaxLights; ++n) {
      std::string prefix = fmt::format("light{}.", n);
      k.push_back({{prefix + "pos"}, {prefix + "color"}, {prefix + "specular"}, {prefix + "on"}});
    }
    return k;
  }();
  assert(i >= 0 && i < kMaxLights);
  return keys[size_t(i)];
}

void declareCommonParams(Params& p, const CommonDefaults& d) {
  p.addVec3(kCameraEye, d.eye, -1000.0f, 1000.0f, "camera position, world space");
  p.addVec3(kCameraTarget, d.target, -1000.0f, 1000.0f, "point the camera looks at");
  p.addVec3(kCameraUp, {0.0f, 1.0f, 0.0f}, -1.0f, 1.0f, "camera up direction (need not be unit)");
  p.addFloat(kCameraFov, d.fov, 0.05f, 3.0f, "vertical field of view, radians");
  assert(d.lights.size() <= size_t(kMaxLights));
  for (size_t i = 0; i < d.lights.size(); ++i) {
    const LightDefaults& l = d.lights[i];
    const LightKeys& k = lightKeys(int(i));
    p.addVec3(k.pos, l.position, -1000.0f, 1000.0f, "point light position, world space");
    p.addColor(k.color, l.color, 1000.0f,
               d.specular ? "point light diffuse intensity (linear RGB)"
                          : "point light intensity (linear RGB)");
    if (d.specular)
      p.addColor(k.specular, l.color, 1000.0f, "point light specular intensity (linear RGB)");
    p.addBool(k.on, l.on, "point light on/off");
  }
  p.addFloat(kExposure, d.exposure, 0.0f, 1000.0f, "multiplies every light's color");
  p.addBool(kShadows, false, "hard shadows in `shadelab trace` (the rasterizer casts none)");
  p.addPath(kMesh, "OBJ, glTF or GLB file shown instead of the teapot (empty: Newell's teapot)");
}

void applyCommonParams(Scene& scene, const Params& p) {
  scene.camera.eye = p.get(kCameraEye);
  scene.camera.target = p.get(kCameraTarget);
  scene.camera.up = p.get(kCameraUp);
  scene.camera.fovY = p.get(kCameraFov);
  scene.exposure = p.get(kExposure);
  scene.shadows = p.get(kShadows);
  scene.lights.clear();
  for (int i = 0; i < kMaxLights; ++i) {
    const LightKeys& k = lightKeys(i);
    if (!p.has(k.pos)) break;
    Light& l = scene.lights.emplace_back();
    l.position = p.get(k.pos);
    l.color = p.get(k.color);
    l.specular = p.has(k.specular) ? p.get(k.specular) : l.color;
    l.enabled = p.get(k.on);
  }
}

void spinSpinner(Scene& scene, const Params& p, float t, glm::vec3 offset) {
  if (Node* spinner = findNode(scene.root, "spinner"))
    spinner->local = glm::translate(glm::mat4(1.0f), offset) *
                     glm::rotate(glm::mat4(1.0f), p.get(kSpin) * t, {0.0f, 1.0f, 0.0f});
}

void animateSpinner(Scene& scene, const Params& p, float t) {
  spinSpinner(scene, p, t);
}

void animateOrbitingLights(Scene& scene, const Params& p, float t) {
  glm::mat4 orbit = glm::rotate(glm::mat4(1.0f), p.get(kOrbit) * t, {0.0f, 1.0f, 0.0f});
  for (Light& l : scene.lights) l.position = glm::vec3(orbit * glm::vec4(l.position, 1.0f));
}

void declareSkyParams(Params& p) {
  p.addPath(kSkyFile,
            "sky: a 2:1 equirectangular .hdr/.png, or six faces as a pattern with '*' for "
            "px nx py ny pz nz (empty: procedural)");
  p.addVec3(kSkySun, SkyDesc{}.sunDirection, -1.0f, 1.0f,
            "direction toward the procedural sky's sun");
  p.addFloat(kSkyIntensity, 1.0f, 0.0f, 100.0f, "multiplies the sky's radiance");
}

Result<void> applySkyParams(Scene& scene, const Params& p) {
  const std::string& file = p.get(kSkyFile);
  if (file.empty()) {
    glm::vec3 sun = p.get(kSkySun);
    if (!(glm::length(sun) > 0.0f)) return makeError("sky.sun: must not be the zero vector");
    scene.environment = createSky({.sunDirection = sun});
  } else {
    auto env = loadEnvironment(file);
    if (!env) return makeError("sky.file: {}", env.error().message);
    scene.environment = std::move(*env);
  }
  scene.environment.intensity = p.get(kSkyIntensity);
  return {};
}

namespace {

// An OBJ's parts as children of one node; its materials give color and texture, and where the
// .mtl has them, specular (Ks, Ns) and a normal map (`norm`).
Node objNode(Scene& scene, ObjModel& model, const Material& material, int defaultMaterial) {
  std::vector<int> materials;
  for (const ObjMaterial& m : model.materials) {
    Material mat = material;
    mat.color = m.diffuse;
    if (!m.texture.empty())
      mat.texture = scene.addTexture({.name = m.texturePath, .image = m.texture});
    if (m.specular) {
      mat.specular = *m.specular;
      mat.shininess = m.shininess;
    }
    if (!m.normalMap.empty()) {
      mat.normalMap =
          scene.addTexture({.name = m.normalMapPath, .image = m.normalMap, .srgb = false});
      mat.technique = withNormalMap(mat.technique);
    }
    materials.push_back(scene.addMaterial(mat));
  }
  Node root{.name = "model"};
  for (ObjPart& part : model.parts) {
    int mat = part.material >= 0 ? materials[size_t(part.material)] : defaultMaterial;
    root.add({.name = part.name, .mesh = scene.addMesh(std::move(part.mesh)), .material = mat});
  }
  return root;
}

// A glTF's node hierarchy as it is; its materials give color, texture, normal map and, by
// phongFromMetallicRoughness, specular and shininess. The scene keeps its own technique,
// except that a Phong or Blinn-Phong surface with a normal map becomes NormalMap (withNormalMap).
Node gltfNode(Scene& scene, GltfModel& model, const Material& material, int defaultMaterial) {
  std::vector<int> textures(model.images.size(), -1);
  auto texture = [&](int image, bool srgb) {
    if (image < 0) return -1;
    if (textures[size_t(image)] < 0)
      textures[size_t(image)] = scene.addTexture({.name = model.imageNames[size_t(image)],
                                                  .image = model.images[size_t(image)],
                                                  .srgb = srgb});
    return textures[size_t(image)];
  };
  std::vector<int> materials;
  for (const GltfMaterial& m : model.materials) {
    Material mat = material;
    if (m.normalImage >= 0) mat.technique = withNormalMap(mat.technique);
    PhongTerms phong = phongFromMetallicRoughness(glm::vec3(m.baseColor), m.metallic, m.roughness,
                                                  mat.technique == Technique::BlinnPhong);
    mat.color = phong.color;
    mat.specular = phong.specular;
    mat.shininess = phong.shininess;
    mat.texture = texture(m.baseColorImage, true);
    if (m.normalImage >= 0) {
      mat.normalMap = texture(m.normalImage, false);
      mat.normalStrength = material.normalStrength * m.normalScale;
      mat.normalDecode = NormalDecode::Exact;
      mat.normalGreenDown = false;  // glTF maps are green-up
    }
    materials.push_back(scene.addMaterial(mat));
  }
  std::vector<int> meshes;
  for (Mesh& mesh : model.meshes) meshes.push_back(scene.addMesh(std::move(mesh)));
  std::function<void(Node&)> remap = [&](Node& n) {
    if (n.mesh >= 0) {
      n.mesh = meshes[size_t(n.mesh)];
      n.material = n.material >= 0 ? materials[size_t(n.material)] : defaultMaterial;
    }
    for (Node& child : n.children) remap(child);
  };
  Node root = std::move(model.root);
  remap(root);
  return root;
}

}  // namespace

Result<Node> createHeroNode(Scene& scene, const Params& params, const std::string& name,
                            float scale, const Material& material,
                            std::vector<std::string>& warnings) {
  Node node{.name = name, .local = glm::scale(glm::mat4(1.0f), glm::vec3(scale))};
  const std::string& path = params.get(kMesh);
  int defaultMaterial = scene.addMaterial(material);
  if (path.empty()) {
    node.mesh = scene.addMesh(createTeapot());
    node.material = defaultMaterial;
    return node;
  }
  std::string ext = fileExtension(path);
  Node model;
  if (ext == "gltf" || ext == "glb") {
    auto gltf = loadGltf(path);
    if (!gltf) return makeError("mesh: {}", gltf.error().message);
    warnings.insert(warnings.end(), gltf->warnings.begin(), gltf->warnings.end());
    model = gltfNode(scene, *gltf, material, defaultMaterial);
  } else {
    auto obj = loadObj(path);
    if (!obj) return makeError("mesh: {}", obj.error().message);
    warnings.insert(warnings.end(), obj->warnings.begin(), obj->warnings.end());
    model = objNode(scene, *obj, material, defaultMaterial);
  }

  // Fit: the largest extent matches the teapot's (6.43 wide), centered, resting on y = 0.
  Bounds b{glm::vec3(INFINITY), glm::vec3(-INFINITY)};
  traverse(model, [&](const Node& n, const glm::mat4& world) {
    if (n.mesh < 0) return;
    for (const glm::vec3& p : scene.meshes[size_t(n.mesh)].positions) {
      glm::vec3 w(world * glm::vec4(p, 1.0f));
      b.min = glm::min(b.min, w);
      b.max = glm::max(b.max, w);
    }
  });
  float extent = std::max({b.size().x, b.size().y, b.size().z});
  if (!std::isfinite(extent) || !(extent > 0.0f))
    return makeError("mesh: {}: the model's extent ({}) cannot be fitted to the scene", path,
                     extent);
  float fit = 6.43f / extent;
  glm::vec3 offset(-b.center().x, -b.min.y, -b.center().z);
  model.local = glm::translate(glm::scale(glm::mat4(1.0f), glm::vec3(fit)), offset) * model.local;
  node.add(std::move(model));
  return node;
}

Node withMaterials(Scene& scene, const Node& node, const std::function<void(Material&)>& edit) {
  Node copy = node;
  std::map<int, int> remap;  // old material -> its edited copy
  std::function<void(Node&)> visit = [&](Node& n) {
    if (n.material >= 0) {
      auto [it, fresh] = remap.emplace(n.material, 0);
      if (fresh) {
        Material m = scene.materials[size_t(n.material)];
        edit(m);
        it->second = scene.addMaterial(std::move(m));
      }
      n.material = it->second;
    }
    for (Node& child : n.children) visit(child);
  };
  visit(copy);
  return copy;
}

Result<int> addTextureParam(Scene& scene, const Params& params, const StringKey& param,
                            const std::function<Image8()>& fallback) {
  const std::string& path = params.get(param);
  if (path.empty())
    return scene.addTexture({.name = "procedural:" + param.name, .image = fallback()});
  auto image = loadImage8(path);
  if (!image) return makeError("{}: {}", param.name, image.error().message);
  return scene.addTexture({.name = path, .image = std::move(*image)});
}

}  // namespace shadelab
