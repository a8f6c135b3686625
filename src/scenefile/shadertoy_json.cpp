// Shadertoy's JSON read as a scene file of passes (scenefile/shadertoy_json.h).
#include "scenefile/shadertoy_json.h"

#include <array>
#include <filesystem>
#include <map>
#include <optional>

#include "base/shader_source.h"

namespace shadelab::scene_file {

namespace {

namespace fs = std::filesystem;

// Shadertoy's ids of its four buffers' outputs: numbers in the API's JSON, strings in older
// exports; and the preview image each has as an input's "src".
struct BufferId {
  const char* name;
  int number;
  const char* old;
};
constexpr BufferId kBuffers[] = {{"Buffer A", 257, "4dXGR8"},
                                 {"Buffer B", 258, "XsXGR8"},
                                 {"Buffer C", 259, "4sXGR8"},
                                 {"Buffer D", 260, "XdfGR8"}};
constexpr const char* kPassNames[] = {"BufferA", "BufferB", "BufferC", "BufferD"};
// Its one cube-map pass, Cube A: its output's id, and the preview an input reading it names.
constexpr int kCubeNumber = 41;
constexpr const char* kCubeOld = "4dX3Rr";
constexpr const char* kCubeName = "CubeA";
constexpr int kCubeSize = 1024;  // a face's size on the site

// The buffer (0 to 3) an output's or input's id names, or -1.
int bufferOfId(const Json& id) {
  for (int i = 0; i < 4; ++i)
    if ((id.is_number_integer() && id.get<int>() == kBuffers[i].number) ||
        (id.is_string() && (id == kBuffers[i].old || id == std::to_string(kBuffers[i].number))))
      return i;
  return -1;
}
int bufferOfSrc(const std::string& src) {
  for (int i = 0; i < 4; ++i)
    if (src.ends_with(fmt::format("/media/previz/buffer0{}.png", i))) return i;
  return -1;
}
// Whether an input names Cube A: by its id, else by its preview.
bool isCubeA(const JsonValue& input, const std::string& src) {
  if (input.has("id")) {
    const Json& id = input.at("id").json();
    return (id.is_number_integer() && id.get<int>() == kCubeNumber) ||
           (id.is_string() && (id == kCubeOld || id == std::to_string(kCubeNumber)));
  }
  return src.ends_with("/media/previz/cubemap00.png");
}

// The shader object in any of the three shapes.
Result<JsonValue> shaderObject(const JsonValue& root) {
  if (root.isArray() && root.size() == 1 && root.at(size_t(0)).has("renderpass"))
    return root.at(size_t(0));
  if (root.has("Shader") && root.at("Shader").isObject()) return root.at("Shader");
  if (root.has("renderpass")) return root;
  return root.fail(
      "expected Shadertoy's JSON: {{\"Shader\": {{\"info\": ..., \"renderpass\": [...]}}}}");
}

// A string member, or `otherwise` where it is missing.
Result<std::string> text(const JsonValue& v, const char* key, const std::string& otherwise = "") {
  if (!v.has(key)) return otherwise;
  return v.at(key).string();
}

// A sampler's setting: Shadertoy writes "true"/"false" as strings; booleans are taken too.
Result<bool> flag(const JsonValue& sampler, const char* key, bool otherwise) {
  if (!sampler.has(key)) return otherwise;
  JsonValue v = sampler.at(key);
  if (v.json().is_boolean()) return v.json().get<bool>();
  auto s = v.choice({"true", "false"});
  if (!s) return s.error();
  return *s == "true";
}

struct Reader {
  const std::string& path;
  std::vector<std::string>& warnings;
  Json textures = Json::object();
  Json volumes = Json::object();
  std::map<std::string, std::string> files;       // a texture file's name: its key
  Json environment;                               // the sky, where a cube-map input reads one
  std::string commonFile;                         // the Common pass's inline file, or empty
  std::array<int, 4> bufferPass{-1, -1, -1, -1};  // renderpass index of each buffer
  int cube = -1;                                  // of Cube A
  int image = -1;

  std::string dir() const { return fs::absolute(path).parent_path().string(); }
  std::string inlinePath(const std::string& pass) const {
    return (fs::absolute(path).parent_path() /
            (fs::path(path).filename().string() + " [" + pass + "]"))
        .lexically_normal()
        .string();
  }

  // Which pass each renderpass is: the Common's code kept, each buffer found by its output.
  Result<void> classify(const JsonValue& passes) {
    for (size_t i = 0; i < passes.size(); ++i) {
      JsonValue p = passes.at(i);
      if (!p.isObject()) return p.fail("expected a render pass object");
      if (!p.has("type")) return p.fail("a render pass has a \"type\"");
      auto type = p.at("type").choice({"image", "buffer", "common", "cubemap", "sound"});
      if (!type) return type.error();
      if (!p.has("code")) return p.fail("a render pass has its \"code\"");
      auto code = p.at("code").string();
      if (!code) return code.error();
      if (*type == "common") {
        commonFile = inlinePath("Common");
        setInlineShaderFile(commonFile, *code);
      } else if (*type == "image") {
        if (image >= 0) return p.fail("a second image pass");
        image = int(i);
      } else if (*type == "buffer") {
        auto which = bufferOf(p);
        if (!which) return which.error();
        if (bufferPass[size_t(*which)] >= 0) return p.fail("a second {}", kBuffers[*which].name);
        bufferPass[size_t(*which)] = int(i);
      } else if (*type == "cubemap") {
        if (cube >= 0) return p.fail("a second cube-map pass (Shadertoy has one, Cube A)");
        cube = int(i);
      } else {
        warnings.push_back(
            fmt::format("{}: sound pass not run (the lab has no sound passes)", p.where()));
      }
    }
    if (image < 0) return passes.fail("no pass of type \"image\"");
    return {};
  }

  // A buffer pass's letter: its output's id, else its name ("Buffer A").
  static Result<int> bufferOf(const JsonValue& p) {
    if (p.has("outputs") && p.at("outputs").isArray() && p.at("outputs").size() > 0) {
      JsonValue out = p.at("outputs").at(size_t(0));
      if (out.has("id")) {
        int b = bufferOfId(out.at("id").json());
        if (b < 0) return out.at("id").fail("expected the id of Buffer A to D (257 to 260)");
        return b;
      }
    }
    auto name = text(p, "name");
    if (!name) return name.error();
    for (int i = 0; i < 4; ++i)
      if (*name == kBuffers[i].name) return i;
    return p.fail("a buffer pass's output names none of Buffer A to D");
  }

  // A texture key for a file the site names (looked for beside the JSON), or the neutral grey.
  std::string textureFor(const JsonValue& input, const std::string& src) {
    std::string name = fs::path(src).filename().string();
    for (fs::path candidate : {fs::path(name), fs::path("media") / "a" / name}) {
      std::error_code ec;
      if (name.empty() || !fs::is_regular_file(fs::path(dir()) / candidate, ec)) continue;
      if (!files.count(name)) {
        files[name] = fmt::format("texture{}", files.size());
        textures[files[name]] = {{"file", candidate.string()}, {"srgb", false}};
      }
      return files[name];
    }
    warnings.push_back(fmt::format(
        "{}: texture '{}' not found beside the JSON (as {} or media/a/{}): drawn neutral grey",
        input.where(), src, name, name));
    return solid("neutral", 0.5f);
  }
  std::string solid(const std::string& key, float value) {
    textures[key] = {
        {"procedural", "checker"},    {"size", 8},    {"squares", 1}, {"a", {value, value, value}},
        {"b", {value, value, value}}, {"srgb", false}};
    return key;
  }

  // A cube-map input's six faces beside the JSON (Shadertoy's names: the file, then _1 to _5)
  // as the scene's sky, which the channel reads; one not found a warning and a grey sky.
  void cubeFor(const JsonValue& input, const std::string& src) {
    fs::path name = fs::path(src).filename();
    std::string pattern = name.stem().string() + "*" + name.extension().string();
    for (fs::path folder : {fs::path(), fs::path("media") / "a"}) {
      bool all = !name.empty();
      for (const char* suffix : {"", "_1", "_2", "_3", "_4", "_5"}) {
        std::error_code ec;
        fs::path face =
            fs::path(dir()) / folder / (name.stem().string() + suffix + name.extension().string());
        all = all && fs::is_regular_file(face, ec);
      }
      if (!all) continue;
      std::string file = (folder / pattern).string();
      if (!environment.is_null() && environment.value("file", "") != file)
        warnings.push_back(fmt::format("{}: a second cube map: the scene has one sky, '{}'",
                                       input.where(), environment.value("file", "")));
      else
        environment = {{"file", file}};
      return;
    }
    warnings.push_back(fmt::format(
        "{}: cube map '{}' not found beside the JSON (its six faces {} and {}_1 to _5): drawn "
        "neutral grey",
        input.where(), src, name.string(), name.stem().string()));
    if (environment.is_null())
      environment = {{"zenith", {0.5, 0.5, 0.5}},
                     {"horizon", {0.5, 0.5, 0.5}},
                     {"ground", {0.5, 0.5, 0.5}},
                     {"sun_color", {0, 0, 0}}};
  }

  // A volume input's .bin file (Shadertoy's format) beside the JSON, or under media/a/; one not
  // there a warning and a grey volume.
  std::string volumeFor(const JsonValue& input, const std::string& src) {
    std::string name = fs::path(src).filename().string();
    std::string key = fmt::format("volume{}", volumes.size());
    for (fs::path candidate : {fs::path(name), fs::path("media") / "a" / name}) {
      std::error_code ec;
      if (name.empty() || !fs::is_regular_file(fs::path(dir()) / candidate, ec)) continue;
      volumes[key] = {{"file", candidate.string()}};
      return key;
    }
    warnings.push_back(fmt::format(
        "{}: volume '{}' not found beside the JSON (as {} or media/a/{}): drawn neutral grey",
        input.where(), src, name, name));
    volumes[key] = {{"grey", 0.5}};
    return key;
  }

  Result<Json> channel(const JsonValue& input);
  Result<Json> pass(const JsonValue& p, const std::string& name);
};

// One input as a channel object: its source and its sampler settings (Shadertoy's defaults for
// its kind where it has none).
Result<Json> Reader::channel(const JsonValue& input) {
  const char* typeKey = input.has("ctype") ? "ctype" : "type";  // older exports: "type"
  if (!input.has(typeKey)) return input.fail("an input has a \"ctype\"");
  auto ctype = input.at(typeKey).choice({"buffer", "texture", "keyboard", "cubemap", "volume",
                                         "video", "music", "musicstream", "mic", "webcam"});
  if (!ctype) return ctype.error();
  auto src = text(input, input.has("src") ? "src" : "filepath");
  if (!src) return src.error();
  Json out;
  bool texture = *ctype != "buffer";
  if (*ctype == "buffer") {
    int b = input.has("id") ? bufferOfId(input.at("id").json()) : -1;
    if (b < 0) b = bufferOfSrc(*src);
    if (b < 0) return input.fail("a buffer input names none of Buffer A to D (id 257 to 260)");
    if (bufferPass[size_t(b)] < 0)
      return input.fail("reads {}, which this shader has no pass for", kBuffers[b].name);
    out["source"] = kPassNames[b];
  } else if (*ctype == "texture") {
    out["source"] = textureFor(input, *src);
  } else if (*ctype == "cubemap" && isCubeA(input, *src)) {
    if (cube < 0) return input.fail("reads Cube A, which this shader has no pass for");
    out["source"] = kCubeName;
    texture = false;
  } else if (*ctype == "cubemap") {
    out["source"] = "environment";
    cubeFor(input, *src);
  } else if (*ctype == "volume") {
    out["source"] = volumeFor(input, *src);
  } else if (*ctype == "keyboard") {
    out["source"] = "keyboard";  // the keys (scene/keyboard.h)
    texture = false;
  } else {
    warnings.push_back(
        fmt::format("{}: a {} input is not fed: drawn neutral grey", input.where(), *ctype));
    out["source"] = solid("neutral", 0.5f);
  }
  JsonValue none(Json::object(), input.where(), nullptr);
  JsonValue sampler = input.has("sampler") ? input.at("sampler") : none;
  auto filter = sampler.has("filter") ? sampler.at("filter").choice({"nearest", "linear", "mipmap"})
                                      : Result<std::string>(texture ? "mipmap" : "linear");
  if (!filter) return filter.error();
  auto wrap = sampler.has("wrap") ? sampler.at("wrap").choice({"clamp", "repeat"})
                                  : Result<std::string>(texture ? "repeat" : "clamp");
  if (!wrap) return wrap.error();
  auto vflip = flag(sampler, "vflip", true);
  if (!vflip) return vflip.error();
  auto srgb = flag(sampler, "srgb", false);
  if (!srgb) return srgb.error();
  out["filter"] = *filter;
  out["wrap"] = *wrap;
  out["vflip"] = *vflip;
  if (texture && *ctype != "volume") out["srgb"] = *srgb;
  return out;
}

// A pass of the scene file: its code an inline file (the Common included at its top, the code's
// lines keeping their numbers), its inputs in their channels (a gap: black).
Result<Json> Reader::pass(const JsonValue& p, const std::string& name) {
  auto code = p.at("code").string();
  if (!code) return code.error();
  std::string file = inlinePath(
      p.has("name") && p.at("name").isString() ? p.at("name").json().get<std::string>() : name);
  std::string prefix;
  if (!commonFile.empty())
    prefix = fmt::format("#include \"{}\"\n#line 1\n", fs::path(commonFile).filename().string());
  setInlineShaderFile(file, prefix + *code);
  Json channels = Json::array();
  if (p.has("inputs")) {
    JsonValue inputs = p.at("inputs");
    if (!inputs.isArray()) return inputs.fail("expected an array of inputs");
    std::array<Json, 4> slots;
    for (size_t i = 0; i < inputs.size(); ++i) {
      JsonValue input = inputs.at(i);
      if (!input.isObject()) return input.fail("expected an input object");
      if (!input.has("channel")) return input.fail("an input names its \"channel\" (0 to 3)");
      auto n = input.at("channel").integer(0, 3);
      if (!n) return n.error();
      if (!slots[size_t(*n)].is_null()) return input.fail("a second input on channel {}", *n);
      auto c = channel(input);
      if (!c) return c.error();
      slots[size_t(*n)] = *c;
    }
    size_t used = 4;
    while (used > 0 && slots[used - 1].is_null()) --used;
    for (size_t i = 0; i < used; ++i)
      channels.push_back(slots[i].is_null() ? Json(solid("black", 0.0f)) : slots[i]);
  }
  Json out = {{"name", name}, {"fragment", file}};
  if (!channels.empty()) out["channels"] = channels;
  if (name == kCubeName) out["cube"] = kCubeSize;
  return out;
}

}  // namespace

bool isShadertoyJson(const Json& json) {
  if (json.is_array())
    return json.size() == 1 && json[0].is_object() && json[0].contains("renderpass");
  return json.is_object() && !json.contains("shadelab") &&
         (json.contains("Shader") || json.contains("renderpass"));
}

Result<Json> shadertoyScene(const Json& json, const std::string& path,
                            std::vector<std::string>& warnings) {
  JsonValue root(json, path, nullptr);
  auto shader = shaderObject(root);
  if (!shader) return shader.error();
  if (!shader->has("renderpass")) return shader->fail("a shader has its \"renderpass\" list");
  JsonValue passes = shader->at("renderpass");
  if (!passes.isArray() || passes.size() == 0 || passes.size() > 16)
    return passes.fail("expected an array of 1 to 16 render passes");
  Reader reader{path, warnings};
  if (auto r = reader.classify(passes); !r) return r.error();
  Json list = Json::array();
  for (int b = 0; b < 4; ++b) {
    if (reader.bufferPass[size_t(b)] < 0) continue;
    auto p = reader.pass(passes.at(size_t(reader.bufferPass[size_t(b)])), kPassNames[b]);
    if (!p) return p.error();
    list.push_back(*p);
  }
  if (reader.cube >= 0) {  // after the buffers, before the image, as the site draws them
    auto p = reader.pass(passes.at(size_t(reader.cube)), kCubeName);
    if (!p) return p.error();
    list.push_back(*p);
  }
  auto image = reader.pass(passes.at(size_t(reader.image)), "Image");
  if (!image) return image.error();
  list.push_back(*image);
  std::string description = "Shadertoy's " + fs::path(path).filename().string();
  if (shader->has("info") && shader->at("info").isObject()) {
    const Json& info = shader->at("info").json();
    if (info.contains("name") && info["name"].is_string())
      description = fmt::format("\"{}\"", info["name"].get<std::string>());
    if (info.contains("username") && info["username"].is_string())
      description += " by " + info["username"].get<std::string>();
    description += " (Shadertoy)";
  }
  Json doc = {{"shadelab", 1}, {"description", description}, {"passes", list}};
  if (!reader.textures.empty()) doc["textures"] = reader.textures;
  if (!reader.volumes.empty()) doc["volumes"] = reader.volumes;
  if (!reader.environment.is_null()) doc["environment"] = reader.environment;
  return doc;
}

}  // namespace shadelab::scene_file
