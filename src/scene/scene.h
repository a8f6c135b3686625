// Scene: plain data that both renderers read — nodes, meshes, materials, textures, lights, camera.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "base/image.h"
#include "scene/camera.h"
#include "scene/environment.h"
#include "scene/mesh.h"
#include "scene/node.h"

namespace shadelab {

// The rasterizer draws with up to this many lights (a uniform array); the rest are an error.
inline constexpr int kMaxLights = 8;

struct PointLight {
  glm::vec3 position{0.0f, 10.0f, 0.0f};
  glm::vec3 color{10.0f, 10.0f, 8.0f};     // diffuse intensity; irradiance falls off as 1/d^2
  glm::vec3 specular{10.0f, 10.0f, 8.0f};  // specular intensity (Phong, slide 34)
  bool enabled = true;
  bool operator==(const PointLight&) const = default;
};

struct Texture {
  std::string name;  // for messages: a file path or "procedural:wood"
  Image8 image;
  bool srgb = true;  // color data: decoded to linear when sampled
  // Most samples along a grazing footprint; 1: off. The fur's strands turn it off: seen edge-on
  // in every shell, they make llvmpipe's (software) anisotropic filtering over 100x slower
  // under MSAA, and alpha-tested strands should not be smeared along the view anyway.
  float anisotropy = 8.0f;
  bool operator==(const Texture&) const = default;
};

// Slide 47 decodes a normal map byte x as x/128 - 1; the exact inverse of the encoding
// round((n + 1) * 127.5) is x/127.5 - 1.
enum class NormalDecode { Exact, Slide47 };

// Shell fur (slides 54-60) on a node's mesh: `shells` copies pushed out along the normal.
struct Fur {
  int shells = 0;            // 0: no fur; shell i sits i * length / shells out (i = 0: skin)
  float length = 0.6f;       // model units (slide 59: 30 shells of 0.02)
  int strands = -1;          // Scene::textures: strand length per texel (1 channel, linear)
  float strandScale = 8.0f;  // strand texture repeats per UV unit: more, thinner strands
  float rootShade = 0.35f;   // brightness at the roots (they are shadowed), 1 at the tips
  glm::vec3 gravity{0.0f};   // world-space bend of the tips
  int lagShells = 4;         // slide 59's prevMat[19 - i/4]: shell i lags i/lagShells steps
  bool operator==(const Fur&) const = default;
};

// One material model for every shader; each shader reads the fields its technique uses.
struct Material {
  std::string shader = "diffuse";  // shaders/<shader>.vert + .frag
  glm::vec3 color{1.0f};           // diffuse color; multiplies the texture (linear)
  int texture = -1;                // index into Scene::textures; -1: white
  glm::vec3 specular{0.0f};        // Phong's specular color (slide 34)
  float shininess = 32.0f;         // Phong's exponent alpha
  bool blinnPhong = false;         // (N.H)^alpha instead of (R.L)^alpha
  float reflectivity = 0.0f;       // mirror reflectance at normal incidence, 0..1
  bool fresnel = false;            // Schlick: reflectance rises to 1 at grazing angles
  float glossiness = 0.0f;         // 0: a sharp mirror; else the exponent of the lobe of
                                   // reflected directions around R (lower: blurrier)
  float transmission = 0.0f;       // refraction: how much of the unreflected light is seen through
  float ior = 1.5f;                // index of refraction for `transmission`
  bool planarMirror = false;       // a flat mesh the renderer's mirror pass reflects the scene in
  int normalMap = -1;              // Scene::textures, linear RG8 or RGB8 tangent space; -1: none
  NormalDecode normalDecode = NormalDecode::Exact;
  bool normalGreenDown = false;  // DirectX-convention map: green points down the image
  float normalStrength = 1.0f;   // scales the map's x and y (0: flat)
  Fur fur;
  bool operator==(const Material&) const = default;
};

// How the rasterizer draws planar mirrors (slides 38-42); the tracer needs no such choice.
enum class MirrorMethod {
  Stencil,  // mark the mirror's pixels, draw the reflected scene there, blend the surface on top
  Texture,  // draw the reflected scene into a texture, which the mirror's surface looks up
};

// What the normal-mapping shader shows instead of shading (debug views).
enum class DebugView { Shaded, Normals, Tangents, Handedness, UVs };

// How many past poses a fur node keeps: the lecture's ring of 20 matrices.
inline constexpr int kFurHistory = 20;

struct Scene {
  std::vector<Mesh> meshes;
  std::vector<Texture> textures;
  std::vector<Material> materials;
  Node root{.name = "root"};
  std::vector<PointLight> lights;
  Camera camera;
  glm::vec3 ambient{0.0f};     // Phong's ambient light (times the diffuse color)
  Environment environment;     // the sky; empty: the background color, and black reflections
  glm::vec3 background{0.0f};  // linear clear color when there is no environment
  MirrorMethod mirrorMethod = MirrorMethod::Stencil;
  bool shadows = false;  // hard shadows where a renderer casts them (the tracer; not the raster)
  DebugView debugView = DebugView::Shaded;
  // Fur lag: pastWorlds[node][k] is the node's world transform k steps ago (k = 0: now), at most
  // kFurHistory of them. Filled by whoever animates the scene: buildDemo from animate at
  // t - k * lagStep; a viewer from its frames. Missing entries mean no lag.
  float lagStep = 0.0f;  // seconds per step; 0: no lag
  std::map<std::string, std::vector<glm::mat4>> pastWorlds;

  int addMesh(Mesh mesh) { return push(meshes, std::move(mesh)); }
  int addTexture(Texture texture) { return push(textures, std::move(texture)); }
  int addMaterial(Material material) { return push(materials, std::move(material)); }
  bool operator==(const Scene&) const = default;

 private:
  template <class T>
  static int push(std::vector<T>& v, T item) {
    v.push_back(std::move(item));
    return int(v.size()) - 1;
  }
};

}  // namespace shadelab
