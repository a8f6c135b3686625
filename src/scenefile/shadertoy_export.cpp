// A scene file of Shadertoy passes written as Shadertoy's JSON (scenefile/shadertoy_json.h).
#include <filesystem>
#include <regex>
#include <set>

#include "base/glsl_text.h"
#include "base/shader_dialect.h"
#include "base/shader_source.h"
#include "scenefile/shadertoy_json.h"

namespace shadelab::scene_file {

namespace {

namespace fs = std::filesystem;

constexpr int kBufferIds[] = {257, 258, 259, 260};
constexpr int kImageId = 37;
constexpr int kCubeId = 41;  // Cube A's
constexpr int kCube = -1;    // in `buffers`: the cube-map pass

std::string flag(bool b) {
  return b ? "true" : "false";
}

struct Writer {
  const Json& doc;
  fs::path dir;
  std::vector<std::string>& warnings;
  std::string common;  // the Common pass's code, where a pass includes it

  // A pass's code: the Common include taken off (kept as the Common pass), other includes
  // written in, each file once.
  Result<std::string> code(const std::string& file, std::set<std::string>& seen, bool top) {
    auto text = readShaderFile(file);
    if (!text) return text.error();
    static const std::regex commonInclude(R"re(^#include "([^"]* \[Common\])"\n#line 1\n)re");
    std::smatch m;
    std::string body = *text;
    if (top && std::regex_search(body, m, commonInclude)) {
      auto c = readShaderFile((fs::path(file).parent_path() / m[1].str()).string());
      if (!c) return c.error();
      common = *c;
      body = m.suffix();
    }
    std::string out;
    for (const std::string& line : splitLines(body)) {
      std::string t = trimmed(line);
      size_t q0 = t.find('"'), q1 = t.rfind('"');
      if (!t.starts_with("#include") || q0 == std::string::npos || q1 <= q0) {
        out += line + "\n";
        continue;
      }
      fs::path included = fs::path(file).parent_path() / t.substr(q0 + 1, q1 - q0 - 1);
      if (!seen.insert(included.lexically_normal().string()).second) continue;
      auto inner = code(included.string(), seen, false);
      if (!inner) return inner.error();
      out += "// " + t + "\n" + *inner;
    }
    return out;
  }

  // One channel as an input: a buffer or Cube A by its id, a texture or the sky by its file.
  Result<Json> input(const Json& channel, int index, const std::map<std::string, int>& buffers) {
    std::string source =
        channel.is_string() ? channel.get<std::string>() : channel.value("source", "");
    bool texture = !buffers.count(source) && source != "environment" && source != "keyboard";
    Json sampler = {{"filter", texture ? "mipmap" : "linear"},
                    {"wrap", texture ? "repeat" : "clamp"},
                    {"vflip", "true"},
                    {"srgb", "false"},
                    {"internal", "byte"}};
    if (channel.is_object()) {
      for (const char* key : {"filter", "wrap"})
        if (channel.contains(key)) sampler[key] = channel[key];
      for (const char* key : {"vflip", "srgb"})
        if (channel.contains(key)) sampler[key] = flag(channel[key].get<bool>());
    }
    Json in = {{"channel", index}, {"sampler", sampler}, {"published", 1}};
    if (buffers.count(source) && buffers.at(source) == kCube) {
      in.update({{"id", kCubeId}, {"src", "/media/previz/cubemap00.png"}, {"ctype", "cubemap"}});
      return in;
    }
    if (source == "environment") return sky(in, index);
    if (source == "keyboard") {
      in.update({{"id", 33}, {"src", "/presets/tex00.jpg"}, {"ctype", "keyboard"}});
      return in;
    }
    if (!texture) {
      int b = buffers.at(source);
      in.update({{"id", kBufferIds[b]},
                 {"src", fmt::format("/media/previz/buffer0{}.png", b)},
                 {"ctype", "buffer"}});
      return in;
    }
    if (doc.contains("volumes") && doc["volumes"].contains(source))
      return volume(in, index, source);
    if (source == "scene" || source == "scene.depth")
      return makeError("channel {} reads \"{}\": Shadertoy has no 3D scene", index, source);
    const Json& textures = doc.contains("textures") ? doc["textures"] : Json::object();
    if (!textures.contains(source))
      return makeError("channel {} reads \"{}\", which is no buffer of Shadertoy's", index, source);
    const Json& t = textures[source];
    if (!t.contains("file")) {  // a gap, or a texture Shadertoy cannot have
      if (source != "black")
        warnings.push_back(fmt::format(
            "channel {}: texture \"{}\" is procedural, and Shadertoy takes files: left empty",
            index, source));
      return Json();
    }
    std::string src = t["file"].get<std::string>();
    in.update({{"id", source}, {"src", src}, {"ctype", "texture"}});
    return in;
  }

  // A volume as Shadertoy's input: its .bin file; a grey one (no file) left empty.
  Json volume(Json in, int index, const std::string& key) {
    const Json& v = doc["volumes"][key];
    if (!v.contains("file")) {
      warnings.push_back(
          fmt::format("channel {}: volume \"{}\" is no file, and Shadertoy takes files: left empty",
                      index, key));
      return Json();
    }
    in.update({{"id", key}, {"src", v["file"].get<std::string>()}, {"ctype", "volume"}});
    in["sampler"].erase("srgb");
    return in;
  }

  // The sky as a cube-map input: its faces' file ('*' taken out: Shadertoy's first face, the
  // others _1 to _5); a sky of no files is left empty.
  Json sky(Json in, int index) {
    const Json& env = doc.contains("environment") ? doc["environment"] : Json::object();
    std::string file = env.value("file", "");
    if (file.find('*') == std::string::npos) {
      warnings.push_back(fmt::format(
          "channel {}: the sky is no six faces of files, and Shadertoy takes files: left empty",
          index));
      return Json();
    }
    file.erase(file.find('*'), 1);
    in.update({{"id", "sky"}, {"src", file}, {"ctype", "cubemap"}});
    in["sampler"]["filter"] = "linear";
    in["sampler"]["wrap"] = "clamp";
    return in;
  }
};

// Which buffer each pass but the last is (0 to 3 in order, kCube for a cube-map pass).
Result<std::map<std::string, int>> bufferLetters(const Json& passes) {
  std::map<std::string, int> buffers;
  int next = 0;
  bool cube = false;
  for (size_t i = 0; i + 1 < passes.size(); ++i) {
    std::string name = passes[i]["name"];
    if (passes[i].contains("cube") && cube)
      return makeError("pass '{}': a second cube-map pass, and Shadertoy has one (Cube A)", name);
    if (passes[i].contains("cube")) {
      buffers[name] = kCube;
      cube = true;
    } else if (next == 4) {
      return makeError("pass '{}': a fifth buffer, and Shadertoy has four (A to D)", name);
    } else {
      buffers[name] = next++;
    }
  }
  return buffers;
}

// One pass as Shadertoy's: its code, its inputs, its output's id, name and type.
Result<Json> renderPass(Writer& w, const Json& p, bool image,
                        const std::map<std::string, int>& buffers) {
  std::string name = p["name"];
  std::set<std::string> seen;
  auto code = w.code((w.dir / p["fragment"].get<std::string>()).string(), seen, true);
  if (!code) return makeError("pass '{}': {}", name, code.error().message);
  if (!isShadertoy(ShaderSource{.text = withoutComments(w.common + *code)}))
    return makeError(
        "pass '{}' is no Shadertoy pass: it defines no mainImage or mainCubemap (or a main)", name);
  Json inputs = Json::array();
  const Json& channels = p.contains("channels") ? p["channels"] : Json::array();
  for (size_t c = 0; c < channels.size(); ++c) {
    auto in = w.input(channels[c], int(c), buffers);
    if (!in) return makeError("pass '{}': {}", name, in.error().message);
    if (!in->is_null()) inputs.push_back(*in);
  }
  int b = image ? 0 : buffers.at(name);
  int id = image ? kImageId : b == kCube ? kCubeId : kBufferIds[b];
  std::string shown = image        ? std::string("Image")
                      : b == kCube ? std::string("Cube A")
                                   : fmt::format("Buffer {}", char('A' + b));
  return Json{{"inputs", inputs},  {"outputs", {{{"id", id}, {"channel", 0}}}},
              {"code", *code},     {"name", shown},
              {"description", ""}, {"type", image ? "image" : b == kCube ? "cubemap" : "buffer"}};
}

}  // namespace

Result<std::string> shadertoyJson(const Json& doc, const std::string& dir,
                                  std::vector<std::string>& warnings) {
  if (doc.contains("nodes"))
    return makeError("the scene has a 3D part (nodes): Shadertoy's JSON holds screen passes only");
  if (!doc.contains("passes")) return makeError("the scene has no passes: nothing for Shadertoy");
  const Json& passes = doc["passes"];
  auto buffers = bufferLetters(passes);
  if (!buffers) return buffers.error();
  Writer w{doc, fs::path(dir), warnings};
  Json renderpass = Json::array();
  for (size_t i = 0; i < passes.size(); ++i) {
    auto pass = renderPass(w, passes[i], i + 1 == passes.size(), *buffers);
    if (!pass) return pass.error();
    renderpass.push_back(*pass);
  }
  if (!w.common.empty())
    renderpass.push_back({{"inputs", Json::array()},
                          {"outputs", Json::array()},
                          {"code", w.common},
                          {"name", "Common"},
                          {"description", ""},
                          {"type", "common"}});
  // One read from Shadertoy's JSON gets its name and author back.
  std::string name = doc.value("description", ""), user;
  static const std::regex read(R"re(^"(.*)" by (.*) \(Shadertoy\)$)re");
  if (std::smatch m; std::regex_match(name, m, read))
    std::tie(name, user) = std::pair(m[1].str(), m[2].str());
  Json info = {{"id", ""},
               {"name", name},
               {"username", user},
               {"description", "written by shadelab export --shadertoy"},
               {"tags", Json::array()},
               {"published", 0}};
  Json out = {{"Shader", {{"ver", "0.1"}, {"info", info}, {"renderpass", renderpass}}}};
  return out.dump(2) + "\n";
}

}  // namespace shadelab::scene_file
