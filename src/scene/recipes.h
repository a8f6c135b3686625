// Recipes: the descriptions that built-in shapes, procedural textures and skies are made from.
// What a recipe made keeps it (Mesh::recipe, Texture::recipe, Environment::recipe), so a scene
// can be written out as a file that makes it again (shadelab export, docs/scene-format.md).
#pragma once

#include <cstdint>
#include <string>
#include <variant>

#include <glm/vec3.hpp>

#include "base/error.h"

namespace shadelab {

// ---- Meshes (scene/shapes.h, scene/teapot.h) ----

// Newell's teapot, `subdivisions` quads per patch side.
struct TeapotDesc {
  int subdivisions = 12;
  bool operator==(const TeapotDesc&) const = default;
};

// A square in the xz plane facing +y, centered at the origin.
struct PlaneDesc {
  float halfSize = 1.0f;
  float uvRepeat = 1.0f;  // UVs run 0..uvRepeat across the plane
  int subdivisions = 1;   // quads per side
  bool operator==(const PlaneDesc&) const = default;
};

struct SphereDesc {
  float radius = 1.0f;
  int slices = 48;  // around y
  int stacks = 24;  // pole to pole
  bool operator==(const SphereDesc&) const = default;
};

struct CubeDesc {
  float halfSize = 1.0f;
  bool operator==(const CubeDesc&) const = default;
};

// A ring around the y axis.
struct TorusDesc {
  float majorRadius = 1.0f;
  float minorRadius = 0.35f;
  int majorSegments = 48;
  int minorSegments = 24;
  bool operator==(const TorusDesc&) const = default;
};

// monostate: the mesh's data came from elsewhere (a model file, a transform).
using MeshRecipe =
    std::variant<std::monostate, TeapotDesc, PlaneDesc, SphereDesc, CubeDesc, TorusDesc>;

// ---- Textures (scene/procedural.h, scene/surface_maps.h) ----

// An image file, converted to `channels` (0: as the file has them).
struct ImageFileDesc {
  std::string path;
  int channels = 0;
  bool operator==(const ImageFileDesc&) const = default;
};

// A wooden floor: planks running along u, each board with its own grain (warped growth-ring
// lines along the board plus fine fibres), tone and staggered end joints, dark seams between.
struct WoodDesc {
  int size = 512;
  int planks = 8;                        // boards across the texture (along v)
  float grainLines = 7.0f;               // growth-ring lines across one board
  glm::vec3 light{0.74f, 0.52f, 0.31f};  // sRGB colors of early and late wood
  glm::vec3 dark{0.50f, 0.31f, 0.16f};
  glm::vec3 seam{0.16f, 0.10f, 0.06f};
  uint64_t seed = 1;
  bool operator==(const WoodDesc&) const = default;
};

struct CheckerDesc {
  int size = 256;
  int squares = 8;  // per side
  glm::vec3 a{0.9f, 0.9f, 0.9f};
  glm::vec3 b{0.2f, 0.2f, 0.2f};
  bool operator==(const CheckerDesc&) const = default;
};

// A running-bond brick wall: a height field and a matching sRGB color texture.
struct BrickDesc {
  int size = 512;                        // texels a side; tiles seamlessly
  int rows = 8;                          // courses of bricks
  int perRow = 4;                        // bricks per course (odd courses shifted by half a brick)
  float mortar = 0.05f;                  // mortar width, in brick heights
  float bevel = 0.12f;                   // rounded brick edges, in brick heights
  glm::vec3 brick{0.55f, 0.22f, 0.14f};  // sRGB
  glm::vec3 joint{0.62f, 0.60f, 0.56f};
  uint64_t seed = 5;
  bool operator==(const BrickDesc&) const = default;
};

// Riveted plates: a grid of domed rivets, grooves between plates, a little hammered noise.
struct RivetDesc {
  int size = 256;
  int perSide = 4;        // rivets per side (one plate per texture)
  float radius = 0.045f;  // rivet radius, fraction of the texture
  uint64_t seed = 9;
  bool operator==(const RivetDesc&) const = default;
};

// Fractal value noise, tiling: a bumpy, hammered surface.
struct NoiseDesc {
  int size = 256;
  int cells = 8;
  uint64_t seed = 3;
  bool operator==(const NoiseDesc&) const = default;
};

// A tangent-space normal map from a height field, its full range `depth` texels deep, stored in
// 3 channels (RGB8) or 2 (RG8: slide 48).
struct NormalMapDesc {
  std::variant<BrickDesc, RivetDesc, NoiseDesc> height;
  float depth = 5.0f;
  int channels = 3;
  bool operator==(const NormalMapDesc&) const = default;
};

// Fur strands (slides 54-58): per texel a strand with probability `density`.
struct StrandDesc {
  int size = 128;
  float density = 0.6f;
  uint64_t seed = 1;
  bool operator==(const StrandDesc&) const = default;
};

// monostate: the image came from elsewhere (a model's file, made in code). BrickDesc alone is
// the bricks' color texture.
using TextureRecipe = std::variant<std::monostate, ImageFileDesc, WoodDesc, CheckerDesc, BrickDesc,
                                   NormalMapDesc, StrandDesc>;

// ---- Skies (scene/environment.h) ----

// A clear day: zenith to horizon gradient, a checkered ground plane fading into haze, a soft
// horizon line and a sun disc with a glow. Colors are linear radiance.
struct SkyDesc {
  int size = 256;  // texels per face side
  glm::vec3 zenith{0.10f, 0.25f, 0.62f};
  glm::vec3 horizon{0.72f, 0.80f, 0.90f};
  glm::vec3 ground{0.16f, 0.14f, 0.12f};
  glm::vec3 sunDirection{0.45f, 0.55f, -0.70f};  // toward the sun; need not be unit
  glm::vec3 sunColor{60.0f, 54.0f, 44.0f};
  float sunRadius = 0.035f;  // angular radius, radians
  bool operator==(const SkyDesc&) const = default;
};

// One 2:1 equirectangular image, or six faces named by a pattern with '*' (loadEnvironment).
struct SkyFileDesc {
  std::string spec;
  bool operator==(const SkyFileDesc&) const = default;
};

using EnvironmentRecipe = std::variant<std::monostate, SkyDesc, SkyFileDesc>;

// What a recipe makes (scene/recipes.cpp), its recipe kept in it. A mesh's recipe must be a
// shape; a texture's must not be monostate. A texture is named "procedural:wood" (or its file),
// linear and unfiltered where its kind is data (normal maps, strands); a file may not load.
struct Mesh;
struct Texture;
struct Environment;
Mesh createMesh(const MeshRecipe& recipe);
Result<Texture> createTexture(const TextureRecipe& recipe);
Result<Environment> createEnvironment(const EnvironmentRecipe& recipe);

}  // namespace shadelab
