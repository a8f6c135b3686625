// Making what a recipe describes: the one place a recipe becomes a mesh, a texture or a sky.
#include "scene/recipes.h"

#include <cassert>

#include "base/image_io.h"
#include "scene/environment.h"
#include "scene/material.h"
#include "scene/procedural.h"
#include "scene/shapes.h"
#include "scene/surface_maps.h"
#include "scene/teapot.h"

namespace shadelab {

namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

// The red and green of an RGB(A) image: a 2-channel normal map (slide 48).
Image8 redGreen(const Image8& rgb) {
  Image8 rg = Image8::create(rgb.width, rgb.height, 2);
  for (int y = 0; y < rgb.height; ++y)
    for (int x = 0; x < rgb.width; ++x) {
      rg.at(x, y)[0] = rgb.at(x, y)[0];
      rg.at(x, y)[1] = rgb.at(x, y)[1];
    }
  return rg;
}

Result<Texture> fileTexture(const ImageFileDesc& d) {
  auto image = loadImage8(d.path);
  if (!image) return image.error();
  Texture t{.name = d.path};
  if (d.channels == 0) {
    t.image = std::move(*image);
  } else if (image->channels < 3) {
    return makeError("{}: has {} channel(s); expected RGB (3 or 4)", d.path, image->channels);
  } else {
    Image8 rgb = convertChannels(*image, 3);
    t.image = d.channels == 2 ? redGreen(rgb) : std::move(rgb);
  }
  return t;
}

const char* heightName(const NormalMapDesc& d) {
  return std::visit(Overloaded{[](const BrickDesc&) { return "bricks"; },
                               [](const RivetDesc&) { return "rivets"; },
                               [](const NoiseDesc&) { return "noise"; }},
                    d.height);
}

ImageF height(const NormalMapDesc& d) {
  return std::visit(Overloaded{[](const BrickDesc& b) { return createBricks(b).height; },
                               [](const RivetDesc& r) { return createRivetHeight(r); },
                               [](const NoiseDesc& n) { return createNoiseHeight(n); }},
                    d.height);
}

}  // namespace

Mesh createMesh(const MeshRecipe& recipe) {
  assert(!std::holds_alternative<std::monostate>(recipe));
  return std::visit(Overloaded{[](std::monostate) { return Mesh{}; },
                               [](const TeapotDesc& d) { return createTeapot(d); },
                               [](const PlaneDesc& d) { return createPlane(d); },
                               [](const SphereDesc& d) { return createSphere(d); },
                               [](const CubeDesc& d) { return createCube(d); },
                               [](const TorusDesc& d) { return createTorus(d); }},
                    recipe);
}

Result<Texture> createTexture(const TextureRecipe& recipe) {
  assert(!std::holds_alternative<std::monostate>(recipe));
  Texture t;
  if (const auto* file = std::get_if<ImageFileDesc>(&recipe)) {
    auto loaded = fileTexture(*file);
    if (!loaded) return loaded.error();
    t = std::move(*loaded);
  } else if (const auto* wood = std::get_if<WoodDesc>(&recipe)) {
    t = {.name = "procedural:wood", .image = createWoodTexture(*wood)};
  } else if (const auto* checker = std::get_if<CheckerDesc>(&recipe)) {
    t = {.name = "procedural:checker", .image = createCheckerTexture(*checker)};
  } else if (const auto* bricks = std::get_if<BrickDesc>(&recipe)) {
    t = {.name = "procedural:bricks", .image = createBricks(*bricks).color};
  } else if (const auto* normals = std::get_if<NormalMapDesc>(&recipe)) {
    t = {.name = std::string("procedural:") + heightName(*normals) + "-normals",
         .image = heightToNormalMap(height(*normals), normals->depth, normals->channels),
         .srgb = false};
  } else if (const auto* strands = std::get_if<StrandDesc>(&recipe)) {
    // Linear data, and no anisotropic filtering (see Texture::anisotropy).
    t = {.name = "procedural:strands",
         .image = createStrandTexture(*strands),
         .srgb = false,
         .anisotropy = 1.0f};
  }
  t.recipe = recipe;
  return t;
}

Result<Environment> createEnvironment(const EnvironmentRecipe& recipe) {
  if (const auto* sky = std::get_if<SkyDesc>(&recipe)) return createSky(*sky);
  if (const auto* file = std::get_if<SkyFileDesc>(&recipe)) return loadEnvironment(file->spec);
  return Environment{};
}

}  // namespace shadelab
