// Scene-file recipes: a table of (key, member, range) per recipe, read by readFields and written
// by writeFields, so a field cannot be read under one name and written under another.
#include "scenefile/recipe_json.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <span>
#include <vector>

#include <glm/geometric.hpp>

namespace shadelab::scene_file {

namespace {

template <class D>
struct Field {
  const char* key;
  std::variant<int D::*, uint64_t D::*, float D::*, glm::vec3 D::*> member;
  float lo, hi;
};

template <class D>
struct Recipe;

template <>
struct Recipe<TeapotDesc> {
  static constexpr const char* name = "teapot";
  static inline const Field<TeapotDesc> fields[] = {
      {"subdivisions", &TeapotDesc::subdivisions, 1, 64}};
};
template <>
struct Recipe<PlaneDesc> {
  static constexpr const char* name = "plane";
  static inline const Field<PlaneDesc> fields[] = {
      {"half_size", &PlaneDesc::halfSize, 1e-4f, 1e5f},
      {"uv_repeat", &PlaneDesc::uvRepeat, 1e-4f, 1e5f},
      {"subdivisions", &PlaneDesc::subdivisions, 1, 1024}};
};
template <>
struct Recipe<SphereDesc> {
  static constexpr const char* name = "sphere";
  static inline const Field<SphereDesc> fields[] = {{"radius", &SphereDesc::radius, 1e-4f, 1e5f},
                                                    {"slices", &SphereDesc::slices, 3, 1024},
                                                    {"stacks", &SphereDesc::stacks, 2, 1024}};
};
template <>
struct Recipe<CubeDesc> {
  static constexpr const char* name = "cube";
  static inline const Field<CubeDesc> fields[] = {{"half_size", &CubeDesc::halfSize, 1e-4f, 1e5f}};
};
template <>
struct Recipe<TorusDesc> {
  static constexpr const char* name = "torus";
  static inline const Field<TorusDesc> fields[] = {
      {"major_radius", &TorusDesc::majorRadius, 1e-4f, 1e5f},
      {"minor_radius", &TorusDesc::minorRadius, 1e-4f, 1e5f},
      {"major_segments", &TorusDesc::majorSegments, 3, 1024},
      {"minor_segments", &TorusDesc::minorSegments, 3, 1024}};
};
template <>
struct Recipe<WoodDesc> {
  static constexpr const char* name = "wood";
  static inline const Field<WoodDesc> fields[] = {{"size", &WoodDesc::size, 4, 4096},
                                                  {"planks", &WoodDesc::planks, 1, 256},
                                                  {"grain_lines", &WoodDesc::grainLines, 0, 1e3f},
                                                  {"light", &WoodDesc::light, 0, 1},
                                                  {"dark", &WoodDesc::dark, 0, 1},
                                                  {"seam", &WoodDesc::seam, 0, 1},
                                                  {"seed", &WoodDesc::seed, 0, 1e6f}};
};
template <>
struct Recipe<CheckerDesc> {
  static constexpr const char* name = "checker";
  static inline const Field<CheckerDesc> fields[] = {{"size", &CheckerDesc::size, 2, 4096},
                                                     {"squares", &CheckerDesc::squares, 1, 1024},
                                                     {"a", &CheckerDesc::a, 0, 1},
                                                     {"b", &CheckerDesc::b, 0, 1}};
};
template <>
struct Recipe<BrickDesc> {
  static constexpr const char* name = "bricks";
  static inline const Field<BrickDesc> fields[] = {
      {"size", &BrickDesc::size, 4, 4096},     {"rows", &BrickDesc::rows, 1, 256},
      {"per_row", &BrickDesc::perRow, 1, 256}, {"mortar", &BrickDesc::mortar, 0, 1},
      {"bevel", &BrickDesc::bevel, 0, 1},      {"brick", &BrickDesc::brick, 0, 1},
      {"joint", &BrickDesc::joint, 0, 1},      {"seed", &BrickDesc::seed, 0, 1e6f}};
};
template <>
struct Recipe<RivetDesc> {
  static constexpr const char* name = "rivets";
  static inline const Field<RivetDesc> fields[] = {{"size", &RivetDesc::size, 4, 4096},
                                                   {"per_side", &RivetDesc::perSide, 1, 256},
                                                   {"radius", &RivetDesc::radius, 0, 0.5f},
                                                   {"seed", &RivetDesc::seed, 0, 1e6f}};
};
template <>
struct Recipe<NoiseDesc> {
  static constexpr const char* name = "noise";
  static inline const Field<NoiseDesc> fields[] = {{"size", &NoiseDesc::size, 4, 4096},
                                                   {"cells", &NoiseDesc::cells, 1, 256},
                                                   {"seed", &NoiseDesc::seed, 0, 1e6f}};
};
template <>
struct Recipe<NormalMapDesc> {
  static inline const Field<NormalMapDesc> fields[] = {
      {"depth", &NormalMapDesc::depth, 0, 1e4f}, {"channels", &NormalMapDesc::channels, 2, 3}};
};
template <>
struct Recipe<StrandDesc> {
  static constexpr const char* name = "strands";
  static inline const Field<StrandDesc> fields[] = {{"size", &StrandDesc::size, 4, 4096},
                                                    {"density", &StrandDesc::density, 0, 1},
                                                    {"seed", &StrandDesc::seed, 0, 1e6f}};
};
template <>
struct Recipe<SkyDesc> {
  static inline const Field<SkyDesc> fields[] = {
      {"sun", &SkyDesc::sunDirection, -1, 1},      {"size", &SkyDesc::size, 8, 2048},
      {"zenith", &SkyDesc::zenith, 0, 1e4f},       {"horizon", &SkyDesc::horizon, 0, 1e4f},
      {"ground", &SkyDesc::ground, 0, 1e4f},       {"sun_color", &SkyDesc::sunColor, 0, 1e6f},
      {"sun_radius", &SkyDesc::sunRadius, 0, 1.5f}};
};

template <class D>
std::vector<const char*> keysOf(std::span<const char* const> extra) {
  std::vector<const char*> keys(extra.begin(), extra.end());
  for (const Field<D>& f : Recipe<D>::fields) keys.push_back(f.key);
  return keys;
}

// GCC 12 warns that a vec3 member pointer could reach past a small D in readFields and
// writeFields: every D's variant has that alternative, though no field of it holds one.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Warray-bounds"
#if !defined(__clang__)  // GCC's alone; clang (the fuzz build) has no such warning
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
template <class D>
Result<void> readFields(const JsonValue& v, D& d) {
  for (const Field<D>& f : Recipe<D>::fields) {
    if (!v.has(f.key)) continue;
    JsonValue x = v.at(f.key);
    auto r = std::visit(
        [&](auto member) -> Result<void> {
          using T = std::remove_cvref_t<decltype(d.*member)>;
          if constexpr (std::is_same_v<T, float>) {
            auto n = x.number(f.lo, f.hi);
            if (!n) return n.error();
            d.*member = *n;
          } else if constexpr (std::is_same_v<T, glm::vec3>) {
            auto c = x.vec3(f.lo, f.hi);
            if (!c) return c.error();
            d.*member = *c;
          } else {
            auto i = x.integer(int(f.lo), int(f.hi));
            if (!i) return i.error();
            d.*member = T(*i);
          }
          return {};
        },
        f.member);
    if (!r) return r;
  }
  return {};
}

// The fields that differ from D's defaults (a reader takes those for the rest).
template <class D>
void writeFields(const D& d, OrderedJson& out) {
  const D defaults{};
  for (const Field<D>& f : Recipe<D>::fields)
    std::visit(
        [&](auto member) {
          using T = std::remove_cvref_t<decltype(d.*member)>;
          if (d.*member == defaults.*member) return;
          if constexpr (std::is_same_v<T, float>)
            out[f.key] = floatJson(d.*member);
          else if constexpr (std::is_same_v<T, glm::vec3>)
            out[f.key] = vec3Json(d.*member);
          else
            out[f.key] = int64_t(d.*member);
        },
        f.member);
}
#pragma GCC diagnostic pop

// The recipe named `name` among the alternatives D..., read from `v`; nothing when none is.
template <class V, class D>
bool tryRead(std::string_view name, const JsonValue& v, std::span<const char* const> extra,
             std::optional<Result<V>>& out) {
  if (name != Recipe<D>::name) return false;
  if (auto r = v.checkObject(keysOf<D>(extra)); !r) return out.emplace(r.error()), true;
  D d;
  if (auto r = readFields(v, d); !r) return out.emplace(r.error()), true;
  out.emplace(V(d));
  return true;
}

const char* const kShapeKey[] = {"shape"};
const char* const kNormalKeys[] = {"depth", "channels"};

}  // namespace

OrderedJson floatJson(float f) {
  if (std::abs(f) < 1e9f && f == float(int64_t(f)) && (f != 0.0f || !std::signbit(f)))
    return int64_t(f);
  char text[32];
  for (int digits = 6; digits <= 9; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, double(f));
    double d = std::strtod(text, nullptr);
    if (float(d) == f) return d;
  }
  return double(f);
}

OrderedJson vec3Json(glm::vec3 v) {
  return OrderedJson::array({floatJson(v.x), floatJson(v.y), floatJson(v.z)});
}

Result<MeshRecipe> meshRecipe(const JsonValue& v) {
  if (!v.isObject() || !v.has("shape")) return v.fail("a mesh names its \"shape\"");
  auto shape = v.at("shape").choice({"teapot", "plane", "sphere", "cube", "torus"});
  if (!shape) return shape.error();
  std::optional<Result<MeshRecipe>> out;
  (tryRead<MeshRecipe, TeapotDesc>(*shape, v, kShapeKey, out) ||
   tryRead<MeshRecipe, PlaneDesc>(*shape, v, kShapeKey, out) ||
   tryRead<MeshRecipe, SphereDesc>(*shape, v, kShapeKey, out) ||
   tryRead<MeshRecipe, CubeDesc>(*shape, v, kShapeKey, out) ||
   tryRead<MeshRecipe, TorusDesc>(*shape, v, kShapeKey, out));
  return std::move(*out);
}

OrderedJson writeMeshRecipe(const MeshRecipe& recipe) {
  OrderedJson out = OrderedJson::object();
  std::visit(
      [&](const auto& d) {
        using D = std::decay_t<decltype(d)>;
        if constexpr (!std::is_same_v<D, std::monostate>) {
          out["shape"] = Recipe<D>::name;
          writeFields(d, out);
        }
      },
      recipe);
  return out;
}

namespace {

// "bricks-normals", "rivets-normals", "noise-normals": a normal map from that height field.
template <class H>
bool tryReadNormals(std::string_view name, const JsonValue& v, std::span<const char* const> extra,
                    std::optional<Result<TextureRecipe>>& out) {
  if (name != std::string(Recipe<H>::name) + "-normals") return false;
  std::vector<const char*> keys = keysOf<H>(extra);
  keys.insert(keys.end(), std::begin(kNormalKeys), std::end(kNormalKeys));
  if (auto r = v.checkObject(keys); !r) return out.emplace(r.error()), true;
  H height;
  NormalMapDesc d;
  if (auto r = readFields(v, height); !r) return out.emplace(r.error()), true;
  if (auto r = readFields(v, d); !r) return out.emplace(r.error()), true;
  d.height = height;
  out.emplace(TextureRecipe(d));
  return true;
}

Result<TextureRecipe> fileRecipe(const JsonValue& v, std::span<const char* const> extra) {
  std::vector<const char*> keys(extra.begin(), extra.end());
  keys.push_back("channels");
  if (auto r = v.checkObject(keys); !r) return r.error();
  auto path = v.at("file").string();
  if (!path) return path.error();
  ImageFileDesc d{.path = *path};
  if (v.has("channels")) {
    auto c = v.at("channels").integer(2, 3);
    if (!c) return c.error();
    d.channels = *c;
  }
  return TextureRecipe(d);
}

}  // namespace

Result<TextureRecipe> textureRecipe(const JsonValue& v, std::span<const char* const> extraKeys) {
  if (!v.isObject()) return v.fail("expected an object");
  if (v.has("file") == v.has("procedural"))
    return v.fail("a texture is a \"file\" or a \"procedural\" one, exactly one of them");
  std::vector<const char*> extra(extraKeys.begin(), extraKeys.end());
  extra.push_back(v.has("file") ? "file" : "procedural");
  if (v.has("file")) return fileRecipe(v, extra);
  auto kind = v.at("procedural")
                  .choice({"wood", "checker", "bricks", "bricks-normals", "rivets-normals",
                           "noise-normals", "strands"});
  if (!kind) return kind.error();
  std::optional<Result<TextureRecipe>> out;
  (tryRead<TextureRecipe, WoodDesc>(*kind, v, extra, out) ||
   tryRead<TextureRecipe, CheckerDesc>(*kind, v, extra, out) ||
   tryRead<TextureRecipe, BrickDesc>(*kind, v, extra, out) ||
   tryRead<TextureRecipe, StrandDesc>(*kind, v, extra, out) ||
   tryReadNormals<BrickDesc>(*kind, v, extra, out) ||
   tryReadNormals<RivetDesc>(*kind, v, extra, out) ||
   tryReadNormals<NoiseDesc>(*kind, v, extra, out));
  return std::move(*out);
}

OrderedJson writeTextureRecipe(const TextureRecipe& recipe,
                               const std::function<std::string(const std::string&)>& path) {
  OrderedJson out = OrderedJson::object();
  std::visit(
      [&](const auto& d) {
        using D = std::decay_t<decltype(d)>;
        if constexpr (std::is_same_v<D, ImageFileDesc>) {
          out["file"] = path(d.path);
          if (d.channels) out["channels"] = d.channels;
        } else if constexpr (std::is_same_v<D, NormalMapDesc>) {
          std::visit(
              [&](const auto& h) {
                out["procedural"] =
                    std::string(Recipe<std::decay_t<decltype(h)>>::name) + "-normals";
                writeFields(h, out);
              },
              d.height);
          writeFields(d, out);
        } else if constexpr (!std::is_same_v<D, std::monostate>) {
          out["procedural"] = Recipe<D>::name;
          writeFields(d, out);
        }
      },
      recipe);
  return out;
}

Result<SkyDesc> skyRecipe(const JsonValue& v, std::span<const char* const> extraKeys) {
  if (auto r = v.checkObject(keysOf<SkyDesc>(extraKeys)); !r) return r.error();
  SkyDesc sky;
  if (auto r = readFields(v, sky); !r) return r.error();
  if (!(glm::length(sky.sunDirection) > 0.0f)) return v.at("sun").fail("the zero vector");
  return sky;
}

OrderedJson writeSkyRecipe(const SkyDesc& sky) {
  OrderedJson out = OrderedJson::object();
  writeFields(sky, out);
  return out;
}

}  // namespace shadelab::scene_file
