// glTF import: a material's colors, maps, UV set and transform, alpha test and emission, as
// shadelab's (the converter's half that reads materials and textures; gltf_converter.h).
#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <glm/gtc/type_ptr.hpp>

#include "base/file.h"
#include "base/image_io.h"
#include "import/gltf_converter.h"

namespace shadelab::gltf_detail {

// The texture `index` refers to, as an image index; checks both indices.
Result<int> Converter::textureImage(int index, const std::string& where) {
  if (index < 0) return -1;
  if (size_t(index) >= m_.textures.size())
    return fail("{}: texture {} does not exist (the file has {})", where, index,
                m_.textures.size());
  int source = m_.textures[size_t(index)].source;
  if (source < 0 || size_t(source) >= m_.images.size())
    return fail("{}: texture {} uses image {}, but the file has {} images", where, index, source,
                m_.images.size());
  if (unusable_.count(source)) return -1;
  if (out_.images[size_t(source)].empty()) {
    // A missing or undecodable image is a warning: the material keeps its factors.
    const tinygltf::Image& image = m_.images[size_t(source)];
    std::string problem = "has no data (a missing or unreadable file)";
    if (!image.image.empty()) {
      auto decoded = decodeImage8(image.image, out_.imageNames[size_t(source)]);
      if (decoded) {
        out_.images[size_t(source)] = std::move(*decoded);
        return source;
      }
      problem = decoded.error().message;
    }
    unusable_.insert(source);
    out_.warnings.push_back(fmt::format("{}: image {}{} {}; drawn without it", name_, source,
                                        image.uri.empty() || image.uri.starts_with("data:")
                                            ? ""
                                            : fmt::format(" ('{}')", printable(image.uri)),
                                        problem));
    return -1;
  }
  return source;
}

// emissiveFactor times KHR_materials_emissive_strength, and the emissive texture.
Result<void> Converter::emission(const tinygltf::Material& src, const std::string& where,
                                 GltfMaterial& mat) {
  if (src.emissiveFactor.size() != 3 || !finite(src.emissiveFactor))
    return fail("{}: emissiveFactor must be 3 finite numbers", where);
  float strength = 1.0f;
  if (auto it = src.extensions.find("KHR_materials_emissive_strength");
      it != src.extensions.end() && it->second.Has("emissiveStrength")) {
    const tinygltf::Value& s = it->second.Get("emissiveStrength");
    double d = s.IsNumber() ? s.GetNumberAsDouble() : -1.0;
    if (!finiteFloat(d) || d < 0.0)
      return fail(
          "{}: KHR_materials_emissive_strength: emissiveStrength must be a finite "
          "number >= 0",
          where);
    strength = float(d);
  }
  mat.emissive =
      glm::clamp(glm::vec3(glm::make_vec3(src.emissiveFactor.data())), 0.0f, 1.0f) * strength;
  auto image = textureImage(src.emissiveTexture.index, where + " emissiveTexture");
  if (!image) return image.error();
  mat.emissiveImage = *image;
  return {};
}

// alphaMode: shadelab does not blend. MASK tests baseColorFactor's alpha against alphaCutoff
// for the whole material; BLEND is tested at 0.5; texture alpha is not read.
Result<void> Converter::alphaTest(const tinygltf::Material& src, const std::string& where,
                                  GltfMaterial& mat) {
  if (src.alphaMode.empty() || src.alphaMode == "OPAQUE") return {};
  if (src.alphaMode != "MASK" && src.alphaMode != "BLEND")
    return fail("{}: alphaMode \"{}\", expected OPAQUE, MASK or BLEND", where,
                printable(src.alphaMode));
  bool mask = src.alphaMode == "MASK";
  if (!finiteFloat(src.alphaCutoff) || src.alphaCutoff < 0.0)
    return fail("{}: alphaCutoff must be a finite number >= 0", where);
  float cutoff = mask ? float(src.alphaCutoff) : 0.5f;
  mat.cutOut = mat.baseColor.w < cutoff;
  out_.warnings.push_back(fmt::format(
      "{}: {} alphaMode {}: shadelab {}alpha-tests the whole material (alpha {} against {}, "
      "texture alpha not read): {}",
      name_, where, src.alphaMode, mask ? "" : "does not blend; it ", mat.baseColor.w, cutoff,
      mat.cutOut ? "left out" : "drawn opaque"));
  return {};
}

// A textureInfo's UV set and KHR_texture_transform.
Result<UvTransform> Converter::uvTransform(const tinygltf::ExtensionMap& extensions, int texCoord,
                                           const std::string& where) {
  UvTransform uv{.set = texCoord};
  glm::vec2 offset(0.0f), scale(1.0f);
  float rotation = 0.0f;
  if (auto it = extensions.find("KHR_texture_transform"); it != extensions.end()) {
    const tinygltf::Value& t = it->second;
    auto pair = [&](const char* key, glm::vec2& out) -> Result<void> {
      if (!t.Has(key)) return {};
      const tinygltf::Value& v = t.Get(key);
      if (!v.IsArray() || v.ArrayLen() != 2 || !v.Get(0).IsNumber() || !v.Get(1).IsNumber() ||
          !finiteFloat(v.Get(0).GetNumberAsDouble()) || !finiteFloat(v.Get(1).GetNumberAsDouble()))
        return fail("{}: KHR_texture_transform {} must be 2 finite numbers", where, key);
      out = {float(v.Get(0).GetNumberAsDouble()), float(v.Get(1).GetNumberAsDouble())};
      return {};
    };
    if (auto r = pair("offset", offset); !r) return r.error();
    if (auto r = pair("scale", scale); !r) return r.error();
    if (t.Has("rotation")) {
      const tinygltf::Value& r = t.Get("rotation");
      if (!r.IsNumber() || !finiteFloat(r.GetNumberAsDouble()))
        return fail("{}: KHR_texture_transform rotation must be a finite number", where);
      rotation = float(r.GetNumberAsDouble());
    }
    if (t.Has("texCoord")) {
      const tinygltf::Value& c = t.Get("texCoord");
      if (!c.IsInt()) return fail("{}: KHR_texture_transform texCoord must be an integer", where);
      uv.set = c.GetNumberAsInt();
    }
  }
  if (uv.set < 0 || uv.set > kMaxTexCoord)
    return fail("{}: texCoord {}, expected 0 to {}", where, uv.set, kMaxTexCoord);
  uv.matrix = textureTransform(offset, rotation, scale);
  return uv;
}

// The UVs the material's meshes get: those of its first texture (base color, normal,
// emissive); a texture that reads others is drawn with them too, with a warning.
Result<void> Converter::uvChoice(const tinygltf::Material& src, const std::string& where,
                                 GltfMaterial& mat) {
  const auto& base = src.pbrMetallicRoughness.baseColorTexture;
  const auto& normal = src.normalTexture;
  const auto& emissive = src.emissiveTexture;
  struct Used {
    const char* what;
    int index;
    const tinygltf::ExtensionMap* extensions;
    int texCoord;
  };
  std::optional<UvTransform> chosen;
  const char* chosenBy = "";
  for (const Used& u :
       {Used{"baseColorTexture", base.index, &base.extensions, base.texCoord},
        Used{"normalTexture", normal.index, &normal.extensions, normal.texCoord},
        Used{"emissiveTexture", emissive.index, &emissive.extensions, emissive.texCoord}}) {
    if (u.index < 0) continue;
    auto uv = uvTransform(*u.extensions, u.texCoord, fmt::format("{} {}", where, u.what));
    if (!uv) return uv.error();
    if (!chosen) {
      chosen = *uv;
      chosenBy = u.what;
    } else if (*uv != *chosen) {
      out_.warnings.push_back(
          fmt::format("{}: {} {} reads other UVs (set or KHR_texture_transform) than its {}; drawn "
                      "with the {}'s",
                      name_, where, u.what, chosenBy, chosenBy));
    }
  }
  mat.uv = chosen.value_or(UvTransform{});
  return {};
}

Result<void> Converter::material(int index) {
  const tinygltf::Material& src = m_.materials[size_t(index)];
  std::string where = fmt::format("material {}", index);
  const auto& pbr = src.pbrMetallicRoughness;
  GltfMaterial mat{.name = src.name};
  if (pbr.baseColorFactor.size() != 4 || !finite(pbr.baseColorFactor))
    return fail("{}: baseColorFactor must be 4 finite numbers", where);
  if (!finiteFloat(pbr.metallicFactor) || !finiteFloat(pbr.roughnessFactor) ||
      !finiteFloat(src.normalTexture.scale))
    return fail("{}: metallicFactor, roughnessFactor and normalTexture.scale must be finite",
                where);
  mat.baseColor = glm::clamp(glm::vec4(glm::make_vec4(pbr.baseColorFactor.data())), 0.0f, 1.0f);
  mat.metallic = std::clamp(float(pbr.metallicFactor), 0.0f, 1.0f);
  mat.roughness = std::clamp(float(pbr.roughnessFactor), 0.0f, 1.0f);
  mat.normalScale = float(src.normalTexture.scale);
  auto base = textureImage(pbr.baseColorTexture.index, where + " baseColorTexture");
  if (!base) return base.error();
  mat.baseColorImage = *base;
  auto normal = textureImage(src.normalTexture.index, where + " normalTexture");
  if (!normal) return normal.error();
  mat.normalImage = *normal;
  if (auto r = emission(src, where, mat); !r) return r.error();
  if (auto r = uvChoice(src, where, mat); !r) return r.error();
  if (auto r = alphaTest(src, where, mat); !r) return r.error();
  // The metallic-roughness map: its mean scales the factors (our material has no such map).
  auto mr = textureImage(pbr.metallicRoughnessTexture.index, where + " metallicRoughnessTexture");
  if (!mr) return mr.error();
  if (*mr >= 0) {
    const Image8& map = out_.images[size_t(*mr)];
    double g = 0, b = 0;
    size_t n = size_t(map.width) * size_t(map.height);
    int gc = std::min(1, map.channels - 1), bc = std::min(2, map.channels - 1);
    for (size_t i = 0; i < n; ++i) {
      g += map.pixels[i * size_t(map.channels) + size_t(gc)];
      b += map.pixels[i * size_t(map.channels) + size_t(bc)];
    }
    mat.roughness *= float(g / (255.0 * double(n)));
    mat.metallic *= float(b / (255.0 * double(n)));
  }
  out_.materials.push_back(mat);
  return {};
}

}  // namespace shadelab::gltf_detail
