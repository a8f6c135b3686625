// Scene files: the document checked at load, its Params (declared, and annotated in its
// shaders), the common Params' defaults from its camera and lights, and the SceneSpec that builds
// it.
#include "scenefile/scene_file.h"

#include <filesystem>
#include <regex>
#include <set>
#include <sstream>
#include <tuple>

#include <glm/geometric.hpp>

#include "base/file.h"
#include "base/glsl_text.h"
#include "base/shader_dialect.h"
#include "base/shader_source.h"
#include "scenefile/animation.h"
#include "scenefile/document.h"
#include "scenefile/shadertoy_directives.h"
#include "scenefile/shadertoy_json.h"

namespace shadelab {

namespace {

namespace fs = std::filesystem;
using scene_file::Doc;

constexpr uint64_t kMaxSceneFileBytes = 16u << 20;

}  // namespace

namespace {

// The document's JSON (Shadertoy's own file as the scene file it says) and its folder.
Result<void> readDocument(Doc& doc, std::string_view text) {
  std::error_code ec;
  fs::path absolute = fs::absolute(fs::path(doc.path), ec);
  doc.dir = (ec ? fs::path(doc.path) : absolute).parent_path().string();
  auto json = parseJson(text, doc.path);
  if (!json) return json.error();
  doc.json = std::move(*json);
  if (!scene_file::isShadertoyJson(doc.json)) return {};
  auto scene = scene_file::shadertoyScene(doc.json, doc.path, doc.warnings);
  if (!scene) return scene.error();
  doc.json = std::move(*scene);
  return {};
}

Result<SceneSpec> parseDocument(std::shared_ptr<Doc> doc, std::string_view text) {
  const std::string& path = doc->path;
  if (auto r = readDocument(*doc, text); !r) return r.error();
  JsonValue root(doc->json, path, nullptr);
  if (auto r = root.checkObject(
          {"shadelab",   "description", "params",      "camera",        "exposure",   "ambient",
           "background", "lights",      "environment", "textures",      "shadow_map", "materials",
           "meshes",     "nodes",       "animation",   "mirror_method", "fur_lag",    "debug_view",
           "shadows",    "output",      "passes",      "volumes"});
      !r)
    return r.error();
  if (root.has("shadelab")) {
    auto version = root.at("shadelab").integer(1, 1);
    if (!version) return root.at("shadelab").fail("this shadelab reads scene files of version 1");
  }
  auto common = scene_file::commonDefaults(root);
  if (!common) return common.error();
  Params commonParams;
  declareCommonParams(commonParams, *common);
  auto params = scene_file::fileParams(*doc, root, commonParams);
  if (!params) return params.error();
  std::string description = "scene file " + path;
  if (root.has("description")) {
    auto d = root.at("description").string();
    if (!d) return d.error();
    description = *d;
  }
  SceneSpec spec{.name = path,
                 .description = description,
                 .common = *common,
                 .declare =
                     [params = *params](Params& p) {
                       for (const Param& q : params) declareParam(p, q);
                     },
                 .build =
                     [doc](const Params& p, std::vector<std::string>& warnings) {
                       return scene_file::build(*doc, p, warnings);
                     },
                 .motion = doc->json.contains("animation") ? doc->json["animation"].dump() : ""};
  // The animation parsed once, with the file's Params: every Param it reads checked over its
  // whole range, so that posing (with any values they take) cannot fail.
  auto animation = scene_file::parseAnimation(*doc, defaultParams(spec));
  if (!animation) return animation.error();
  spec.animate = [animation = std::make_shared<const scene_file::Animation>(std::move(*animation))](
                     Scene& scene, const Params& p, float t) {
    scene_file::animate(*animation, scene, p, t);
  };
  // Everything the file names is read and checked now, at its defaults.
  std::vector<std::string> warnings;
  if (auto scene = spec.build(defaultParams(spec), warnings); !scene) return scene.error();
  return spec;
}

}  // namespace

Result<SceneSpec> parseSceneFile(std::string_view text, const std::string& path,
                                 const std::string& confine) {
  auto doc = std::make_shared<Doc>();
  doc->path = path;
  doc->confine = confine;
  auto spec = parseDocument(doc, text);
  if (!doc->escaped.empty())  // what was read in its place (nothing) is not the mistake
    return makeError("{}: the path '{}' leaves the folder {}", path, doc->escaped, confine);
  return spec;
}

Result<SceneSpec> loadSceneFile(const std::string& path, const std::string& confine) {
  if (!confine.empty() && !within(confine, path))
    return makeError("{}: the scene file lies outside the folder {}", path, confine);
  auto bytes = readFile(path, kMaxSceneFileBytes);
  if (!bytes) return bytes.error();
  return parseSceneFile(
      std::string_view(reinterpret_cast<const char*>(bytes->data()), bytes->size()), path, confine);
}

bool isSceneFile(const std::string& nameOrPath) {
  return nameOrPath.size() > 5 && nameOrPath.ends_with(".json");
}

bool isScreenShaderFile(const std::string& nameOrPath) {
  for (const char* ext : {".glsl", ".frag", ".fs"})
    if (nameOrPath.size() > std::string_view(ext).size() && nameOrPath.ends_with(ext)) return true;
  return false;
}

std::string sceneStem(const SceneSpec& spec) {
  return isSceneFile(spec.name) || isScreenShaderFile(spec.name)
             ? fs::path(spec.name).stem().string()
             : spec.name;
}

namespace {

constexpr const char* kGlslViewerDefine = "GLSLVIEWER 340";

// glslViewer's buffers in one file (its DEFINES.md; counted as its text.cpp does): the distinct
// N of `#ifdef BUFFER_N`, `#if defined(BUFFER_N)` or `#elif defined(BUFFER_N)`, and of
// DOUBLE_BUFFER_N alike. Each is the same file run again with that define on top.
int countBranches(const std::string& text, const char* keyword) {
  std::regex re(fmt::format(
      R"((?:^\s*#(?:el)?if\s+defined\s*\(\s*{0}_(\d+)\s*\))|(?:^\s*#ifdef\s+{0}_(\d+)))", keyword));
  std::set<std::string> found;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_search(line, m, re)) found.insert(m[1].matched ? m[1].str() : m[2].str());
  }
  return int(found.size());
}

// A lone Shadertoy cube-map pass (mainCubemap, no mainImage) shown all round: its cube at the
// site's size, then the picture an equirectangular panorama of it (longitude across, -z in the
// middle; latitude up), drawn by an inline shader beside the file.
Json cubePanorama(const std::string& fragment) {
  std::string viewer = fragment + " [panorama]";
  setInlineShaderFile(
      viewer,
      "// The cube map all round: longitude across (-z in the middle), latitude up.\n"
      "void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n"
      "  vec2 uv = fragCoord / iResolution.xy;\n"
      "  float lon = (2.0 * uv.x - 1.0) * 3.14159265, lat = (uv.y - 0.5) * 3.14159265;\n"
      "  vec3 d = vec3(cos(lat) * sin(lon), sin(lat), -cos(lat) * cos(lon));\n"
      "  fragColor = vec4(texture(iChannel0, d).rgb, 1.0);\n}\n");
  return Json::array({{{"name", "cube"}, {"fragment", fragment}, {"cube", 1024}},
                      {{"name", "image"}, {"fragment", viewer}, {"channels", {"cube"}}}});
}

// The passes of one screen shader file: glslViewer's buffers (u_bufferN, each drawn with
// BUFFER_N defined), then its double buffers (u_doubleBufferN, DOUBLE_BUFFER_N: each reads its
// own previous frame), then the picture, each reading all of them as glslViewer feeds them.
Result<Json> screenPasses(const std::string& path) {
  auto text = readTextFile(path);
  if (!text) return text.error();
  std::string fragment = fs::absolute(path).lexically_normal().string();
  std::string code = withoutComments(*text);
  if (isShadertoy(ShaderSource{.text = code}) && hasWord(code, "mainCubemap") &&
      !hasWord(code, "mainImage"))
    return cubePanorama(fragment);
  int buffers = countBranches(*text, "BUFFER"), doubles = countBranches(*text, "DOUBLE_BUFFER");
  if (buffers + doubles > 4)
    return makeError("{}: {} buffers and {} double buffers: the lab gives a pass at most 4", path,
                     buffers, doubles);
  Json channels = Json::array(), bind = Json::object();
  std::vector<std::pair<std::string, std::string>> made;  // pass name, its define
  for (int i = 0; i < buffers + doubles; ++i) {
    bool single = i < buffers;
    int n = single ? i : i - buffers;
    std::string name = fmt::format("{}{}", single ? "buffer" : "doubleBuffer", n);
    made.emplace_back(name, fmt::format("{}_{}", single ? "BUFFER" : "DOUBLE_BUFFER", n));
    channels.push_back(name);
    if (text->find("u_" + name) != std::string::npos)
      bind["u_" + name] = fmt::format("channel{}", i);
  }
  // Its u_texN are the textures given to glslViewer, none here: the channels are the buffers.
  for (int i = 0; i < 4 && !made.empty(); ++i) {
    std::string tex = fmt::format("u_tex{}", i);
    if (text->find(tex) == std::string::npos) continue;
    bind[tex] = "white";
    if (text->find(tex + "Resolution") != std::string::npos) bind[tex + "Resolution"] = 0;
  }
  Json passes = Json::array();
  for (const auto& [name, define] : made)
    passes.push_back(
        {{"name", name}, {"fragment", fragment}, {"channels", channels}, {"defines", {define}}});
  for (Json& p : passes)
    if (!bind.empty()) p["bind"] = bind;
  Json image = {{"name", "image"}, {"fragment", fragment}};
  // A plain screen shader is glslViewer's: it may ask whether it runs there (DEFINES.md).
  if (!isShadertoy(ShaderSource{.text = *text})) {
    for (Json& p : passes) p["defines"].push_back(kGlslViewerDefine);
    image["defines"] = {kGlslViewerDefine};
  }
  if (!made.empty()) image["channels"] = channels;
  // GLSL Sandbox's backbuffer: the picture's own previous frame, as its channel 0.
  static const std::regex backbuffer(R"(uniform\s+(\w+\s+)?sampler2D\s+backbuffer\s*;)");
  if (made.empty() && std::regex_search(withoutComments(*text), backbuffer))
    image["channels"] = {"image"};
  if (!bind.empty()) image["bind"] = bind;
  passes.push_back(image);
  return passes;
}

}  // namespace

Result<SceneSpec> loadScreenShader(const std::string& path) {
  if (!fs::is_regular_file(path)) return makeError("{}: cannot open the shader", path);
  auto text = readTextFile(path);
  if (!text) return text.error();
  if (scene_file::usesShaderToyDirectives(*text)) {  // the shader-toy extension's file
    auto doc = std::make_shared<Doc>();
    doc->path = path;
    auto scene = scene_file::shaderToyDirectivesScene(path, doc->warnings);
    if (!scene) return scene.error();
    return parseDocument(doc, scene->dump());
  }
  auto passes = screenPasses(path);
  if (!passes) return passes.error();
  // As the scene file that says it: its passes, the last one the picture.
  Json doc = {{"shadelab", 1},
              {"description", fmt::format("screen shader {}", fs::path(path).filename().string())},
              {"passes", *passes}};
  return parseSceneFile(doc.dump(), path);
}

Result<OpenedScene> openAndBuild(const std::string& nameOrPath, float t,
                                 std::vector<std::string>& warnings) {
  auto spec = openScene(nameOrPath);
  if (!spec) return spec.error();
  OpenedScene opened{.spec = *spec, .params = defaultParams(**spec)};
  auto scene = buildScene(**spec, opened.params, t, warnings);
  if (!scene) return scene.error();
  opened.scene = std::move(*scene);
  return opened;
}

Result<std::shared_ptr<const SceneSpec>> openScene(const std::string& nameOrPath) {
  if (isScreenShaderFile(nameOrPath)) {
    auto spec = loadScreenShader(nameOrPath);
    if (!spec) return spec.error();
    return std::make_shared<const SceneSpec>(std::move(*spec));
  }
  if (isSceneFile(nameOrPath)) {
    auto spec = loadSceneFile(nameOrPath);
    if (!spec) return spec.error();
    return std::make_shared<const SceneSpec>(std::move(*spec));
  }
  const SceneSpec* d = findBuiltinScene(nameOrPath);
  if (!d)
    return makeError("unknown scene '{}' (see `shadelab list`, or give a scene file: *.json)",
                     nameOrPath);
  return std::shared_ptr<const SceneSpec>(std::shared_ptr<const SceneSpec>(), d);
}

}  // namespace shadelab
