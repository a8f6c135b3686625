// The shader-toy extension's directives as a scene file of passes (shadertoy_directives.h).
#include "scenefile/shadertoy_directives.h"

#include <filesystem>
#include <map>
#include <regex>
#include <set>

#include "base/file.h"
#include "base/glsl_text.h"
#include "base/shader_source.h"
#include "scene/environment.h"

namespace shadelab::scene_file {

namespace {

namespace fs = std::filesystem;

const std::regex kDirective(R"re(^\s*#(iChannel\d|iUniform|iKeyboard)\b)re");
const std::regex kChannel(R"re(^\s*#iChannel(\d)\s+"([^"]*)"\s*(//.*)?$)re");
const std::regex kSetting(R"re(^\s*#iChannel(\d)::(\w+)\s+"([^"]*)"\s*(//.*)?$)re");
const std::regex kUniform(
    R"re(^\s*#iUniform\s+(\w+)\s+(\w+)\s*=\s*([^{]*?)\s*(?:in\s*\{\s*([^,}]+?)\s*,\s*([^}]+?)\s*\})?\s*(?:step\s+\S+)?\s*(//.*)?$)re");
const std::regex kInclude(R"re(^\s*#include\s+"file://([^"]*)"\s*$)re");

// The shader-toy extension's keyboard: its functions over iKeyboard (256x4: held, pressed this
// frame, toggled, released this frame; scene/keyboard.h) and its key names.
constexpr const char* kKeyboard =
    R"(// #iKeyboard (the shader-toy extension's): the keys, by JavaScript key code.
uniform sampler2D iKeyboard;
bool isKeyDown(int key) { return texelFetch(iKeyboard, ivec2(key, 0), 0).r > 0.0; }
bool isKeyPressed(int key) { return texelFetch(iKeyboard, ivec2(key, 1), 0).r > 0.0; }
bool isKeyToggled(int key) { return texelFetch(iKeyboard, ivec2(key, 2), 0).r > 0.0; }
bool isKeyReleased(int key) { return texelFetch(iKeyboard, ivec2(key, 3), 0).r > 0.0; }
const int Key_Backspace = 8, Key_Tab = 9, Key_Enter = 13, Key_Shift = 16, Key_Ctrl = 17,
          Key_Alt = 18, Key_Pause = 19, Key_Caps = 20, Key_Escape = 27, Key_PageUp = 33,
          Key_PageDown = 34, Key_End = 35, Key_Home = 36, Key_LeftArrow = 37, Key_UpArrow = 38,
          Key_RightArrow = 39, Key_DownArrow = 40, Key_Insert = 45, Key_Delete = 46,
          Key_Space = 32;
const int Key_0 = 48, Key_1 = 49, Key_2 = 50, Key_3 = 51, Key_4 = 52, Key_5 = 53, Key_6 = 54,
          Key_7 = 55, Key_8 = 56, Key_9 = 57;
const int Key_A = 65, Key_B = 66, Key_C = 67, Key_D = 68, Key_E = 69, Key_F = 70, Key_G = 71,
          Key_H = 72, Key_I = 73, Key_J = 74, Key_K = 75, Key_L = 76, Key_M = 77, Key_N = 78,
          Key_O = 79, Key_P = 80, Key_Q = 81, Key_R = 82, Key_S = 83, Key_T = 84, Key_U = 85,
          Key_V = 86, Key_W = 87, Key_X = 88, Key_Y = 89, Key_Z = 90;
const int Key_LeftWindow = 91, Key_RightWindows = 92, Key_Select = 93, Key_Numpad0 = 96,
          Key_Numpad1 = 97, Key_Numpad2 = 98, Key_Numpad3 = 99, Key_Numpad4 = 100,
          Key_Numpad5 = 101, Key_Numpad6 = 102, Key_Numpad7 = 103, Key_Numpad8 = 104,
          Key_Numpad9 = 105, Key_NumpadMultiply = 106, Key_NumpadAdd = 107,
          Key_NumpadSubtract = 109, Key_NumpadPeriod = 110, Key_NumpadDivide = 111;
const int Key_F1 = 112, Key_F2 = 113, Key_F3 = 114, Key_F4 = 115, Key_F5 = 116, Key_F6 = 117,
          Key_F7 = 118, Key_F8 = 119, Key_F9 = 120, Key_F10 = 121, Key_F11 = 122, Key_F12 = 123,
          Key_NumLock = 144, Key_ScrollLock = 145, Key_SemiColon = 186, Key_Equal = 187,
          Key_Comma = 188, Key_Dash = 189, Key_Period = 190, Key_ForwardSlash = 191,
          Key_GraveAccent = 192, Key_OpenBracket = 219, Key_BackSlash = 220,
          Key_CloseBraket = 221, Key_SingleQuote = 222;
)";

struct Reader {
  fs::path folder;  // the main file's: no path may leave it
  std::vector<std::string>& warnings;
  std::map<std::string, std::string> passNames;  // file -> its pass's name
  std::vector<std::string> order;                // files, each after those it reads
  std::map<std::string, Json> channels;          // file -> its channels
  Json textures = Json::object();
  bool structure = true;    // false: a re-read (an edit) rewrites lines, channels left alone
  std::string keyboard;     // the keyboard's inline file, once made
  std::string environment;  // the sky's faces, a pattern with '*', where a channel is a cube map
  std::set<std::string> cubes;  // files that are Shadertoy's cube-map passes (mainCubemap)

  // A path written in `from` (line `line`), "file://" or not: found, inside the folder.
  Result<std::string> resolve(const std::string& from, size_t line, std::string written) {
    if (written.starts_with("file://")) written = written.substr(7);
    fs::path p = fs::path(from).parent_path() / written;
    std::string path = p.lexically_normal().string();
    if (!within(folder.string(), path))
      return makeError("{}:{}: \"{}\" lies outside the shader's folder {}", from, line, written,
                       folder.string());
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
      return makeError("{}:{}: \"{}\": no such file", from, line, written);
    return path;
  }

  Result<void> file(const std::string& path);
  Result<std::string> line(const std::string& path, size_t number, const std::string& text);
  Result<void> channel(const std::string& path, size_t number, int n, const std::string& what);
  Result<void> setting(const std::string& path, size_t number, const std::smatch& m);
  Result<std::string> uniform(const std::string& path, size_t number, const std::smatch& m);
};

// A file's text with its directives rewritten line for line (channels as blank lines).
Result<std::string> rewriteLines(Reader& reader, const std::string& path, const std::string& text) {
  std::string out;
  std::vector<std::string> lines = splitLines(text);
  for (size_t i = 0; i < lines.size(); ++i) {
    auto rewritten = reader.line(path, i + 1, lines[i]);
    if (!rewritten) return rewritten.error();
    out += *rewritten + "\n";
  }
  return out;
}

// One file: its channels read (the files they name first), its lines rewritten now and at every
// read after (an edit to its code takes at the next shader reload; one to its channels, at the
// next load).
Result<void> Reader::file(const std::string& path) {
  if (passNames.count(path)) return {};
  passNames[path] = "";  // being read: a channel back to it is a previous frame
  auto text = readTextFile(path, kMaxShaderFileBytes);
  if (!text) return text.error();
  channels[path] = Json::array();
  if (auto r = rewriteLines(*this, path, *text); !r) return r.error();
  setShaderFileRewrite(path, [folder = folder, path](const std::string& now) {
    std::vector<std::string> ignored;
    Reader again{folder, ignored};
    again.structure = false;
    return rewriteLines(again, path, now);
  });
  order.push_back(path);
  std::string code = withoutComments(*text);
  if (hasWord(code, "mainCubemap") && !hasWord(code, "mainImage")) cubes.insert(path);
  return {};
}

bool isShaderFile(const std::string& path) {
  for (const char* ext : {".glsl", ".frag", ".fs", ".shader", ".fsh"})
    if (path.ends_with(ext)) return true;
  return false;
}

// `#iChannelN "what"`: the file itself, another shader file (a pass, read first), an image.
Result<void> Reader::channel(const std::string& path, size_t number, int n,
                             const std::string& what) {
  if (n > 3) return makeError("{}:{}: iChannel{}: the lab has channels 0 to 3", path, number, n);
  Json& list = channels[path];
  while (list.size() <= size_t(n)) list.push_back(Json());
  Json& c = list[size_t(n)];
  Json settings = c.is_object() ? c : Json::object();
  if (what == "self") {
    settings["source"] = path;
  } else if (what.find("{}") != std::string::npos) {  // a cube map: '{}' is each face's name
    std::string written = what.starts_with("file://") ? what.substr(7) : what;
    fs::path pattern = (fs::path(path).parent_path() / written).lexically_normal();
    std::string star = pattern.string().replace(pattern.string().find("{}"), 2, "*");
    if (!within(folder.string(), star))
      return makeError("{}:{}: \"{}\" lies outside the shader's folder {}", path, number, written,
                       folder.string());
    if (!cubeFacesExist(star))
      return makeError(
          "{}:{}: \"{}\": no six faces (its '{{}}' as e w u d n s, east ... south, "
          "px ... nz or posx ... negz)",
          path, number, written);
    if (!environment.empty() && environment != star)
      return makeError("{}:{}: a second cube map: the scene has one sky, {}", path, number,
                       environment);
    environment = star;
    settings["source"] = "environment";
  } else if (what.starts_with("https://") || what.starts_with("http://")) {
    warnings.push_back(
        fmt::format("{}:{}: iChannel{} \"{}\": nothing is downloaded: drawn "
                    "neutral grey",
                    path, number, n, what));
    textures["neutral"] = {
        {"procedural", "checker"}, {"size", 8},    {"squares", 1}, {"a", {0.5, 0.5, 0.5}},
        {"b", {0.5, 0.5, 0.5}},    {"srgb", false}};
    settings["source"] = "neutral";
  } else {
    auto found = resolve(path, number, what);
    if (!found) return found.error();
    if (isShaderFile(*found)) {
      if (auto r = file(*found); !r) return r.error();
      settings["source"] = *found;
    } else {
      std::string key = fmt::format("texture{}", textures.size());
      textures[key] = {{"file", *found}};
      settings["source"] = key;
    }
  }
  c = settings;
  return {};
}

// `#iChannelN::MinFilter|MagFilter|WrapMode|Type "value"`.
Result<void> Reader::setting(const std::string& path, size_t number, const std::smatch& m) {
  int n = std::stoi(m[1].str());
  std::string key = m[2].str(), value = m[3].str();
  if (n > 3) return makeError("{}:{}: iChannel{}: the lab has channels 0 to 3", path, number, n);
  Json& list = channels[path];
  while (list.size() <= size_t(n)) list.push_back(Json());
  Json& c = list[size_t(n)];
  if (!c.is_object()) c = Json::object();
  if ((key == "MinFilter" || key == "MagFilter") &&
      (value == "Nearest" || value == "Linear" || value.find("MipMap") != std::string::npos)) {
    if (value.find("MipMap") != std::string::npos)
      c["filter"] = "mipmap";
    else if (!c.contains("filter") || c["filter"] != "mipmap" || key == "MinFilter")
      c["filter"] = value == "Nearest" ? "nearest" : "linear";
  } else if (key == "WrapMode" && (value == "Clamp" || value == "Repeat")) {
    c["wrap"] = value == "Clamp" ? "clamp" : "repeat";
  } else if (key == "Type" && value == "CubeMap") {
    // A cube map is a pattern with '{}', or a cube-map pass (a file of mainCubemap).
    std::string source = c.value("source", "");
    if (source != "environment" && !cubes.count(source))
      warnings.push_back(fmt::format(
          "{}:{}: iChannel{}: a cube map is a path with '{{}}' or a file defining mainCubemap; "
          "this one is not drawn as one",
          path, number, n));
  } else {
    return makeError(
        "{}:{}: #iChannel{}::{} \"{}\": expected MinFilter or MagFilter \"Nearest\", "
        "\"Linear\" or a MipMap one, WrapMode \"Clamp\" or \"Repeat\"",
        path, number, n, key, printable(value));
  }
  return {};
}

// `#iUniform TYPE NAME = VALUE in { LO, HI }`: an annotated uniform on the same line.
Result<std::string> Reader::uniform(const std::string& path, size_t number, const std::smatch& m) {
  std::string type = m[1].str(), name = m[2].str(), value = trimmed(m[3].str());
  bool ranged = m[4].matched;
  std::string range =
      ranged ? fmt::format(" [{}, {}]", trimmed(m[4].str()), trimmed(m[5].str())) : std::string();
  auto fail = [&](const std::string& what) {
    return makeError("{}:{}: #iUniform {} {}: {}", path, number, type, name, what);
  };
  if (type == "float" || type == "int") {
    if (!ranged) return fail("a Param needs its range: write '= " + value + " in { LO, HI }'");
    return fmt::format("uniform {} {}; // param {}{}", type, name, value, range);
  }
  if (type == "color3" || type == "vec3") {
    static const std::regex vector(R"(^(?:color3|vec3)\s*\(([^)]*)\)$)");
    std::smatch v;
    if (!std::regex_match(value, v, vector)) return fail("expected " + type + "(r, g, b)");
    std::vector<std::string> parts;
    std::string all = v[1].str();
    for (size_t at = 0; at <= all.size();) {
      size_t comma = all.find(',', at);
      parts.push_back(trimmed(all.substr(at, comma == std::string::npos ? comma : comma - at)));
      at = comma == std::string::npos ? all.size() + 1 : comma + 1;
    }
    if (parts.size() == 1) parts = {parts[0], parts[0], parts[0]};
    if (parts.size() != 3) return fail("expected one or three components");
    std::string xyz = parts[0] + "," + parts[1] + "," + parts[2];
    if (type == "color3") return fmt::format("uniform vec3 {}; // color {}", name, xyz);
    return fmt::format("uniform vec3 {}; // param {}{}", name, xyz, range);
  }
  return fail("the lab makes Params of float, int, vec3 and color3");
}

Result<std::string> Reader::line(const std::string& path, size_t number, const std::string& text) {
  std::smatch m;
  if (std::regex_match(text, m, kInclude)) {
    auto included = resolve(path, number, m[1].str());
    if (!included) return included.error();
    return fmt::format("#include \"{}\"",
                       fs::relative(*included, fs::path(path).parent_path()).string());
  }
  if (!std::regex_search(text, kDirective)) return text;
  if (std::regex_match(text, m, kChannel)) {
    if (!structure) return std::string();
    if (auto r = channel(path, number, std::stoi(m[1].str()), m[2].str()); !r) return r.error();
    return std::string();
  }
  if (std::regex_match(text, m, kSetting)) {
    if (!structure) return std::string();
    if (auto r = setting(path, number, m); !r) return r.error();
    return std::string();
  }
  if (std::regex_match(text, m, kUniform)) return uniform(path, number, m);
  if (trimmed(text).starts_with("#iKeyboard")) {
    if (keyboard.empty()) {
      keyboard = (folder / "[keyboard].glsl").string();
      setInlineShaderFile(keyboard, kKeyboard);
    }
    return fmt::format("#include \"{}\"",
                       fs::relative(keyboard, fs::path(path).parent_path()).string());
  }
  return makeError(
      "{}:{}: '{}': expected #iChannelN \"file://...\", #iChannelN::Setting \"...\", "
      "#iUniform TYPE NAME = VALUE in {{ LO, HI }} or #iKeyboard",
      path, number, printable(trimmed(text)));
}

}  // namespace

Result<Json> shaderToyDirectivesScene(const std::string& path, std::vector<std::string>& warnings) {
  std::string main = fs::absolute(path).lexically_normal().string();
  Reader reader{fs::path(main).parent_path(), warnings};
  if (auto r = reader.file(main); !r) return r.error();
  std::map<std::string, std::string> names;
  for (const std::string& f : reader.order) {
    std::string stem = f == main ? "image" : fs::path(f).stem().string();
    for (char& ch : stem)
      if (!identifierChar(ch)) ch = '_';
    if (stem.empty() || std::isdigit(static_cast<unsigned char>(stem[0]))) stem = "pass_" + stem;
    std::string name = stem;
    for (int k = 2;
         std::any_of(names.begin(), names.end(), [&](const auto& kv) { return kv.second == name; });
         ++k)
      name = fmt::format("{}{}", stem, k);
    names[f] = name;
  }
  Json passes = Json::array();
  for (const std::string& f : reader.order) {
    Json list = Json::array();
    for (Json c : reader.channels[f]) {
      if (c.is_null() || !c.contains("source")) c = Json{{"source", "black"}};
      std::string source = c["source"];
      if (names.count(source)) c["source"] = names[source];
      if (c["source"] == "black")
        reader.textures["black"] = {{"procedural", "checker"}, {"size", 8},      {"squares", 1},
                                    {"a", {0, 0, 0}},          {"b", {0, 0, 0}}, {"srgb", false}};
      list.push_back(c.size() == 1 ? c["source"] : c);
    }
    Json p = {{"name", names[f]}, {"fragment", f}};
    if (!list.empty()) p["channels"] = list;
    if (reader.cubes.count(f) && f != reader.order.back()) p["cube"] = 1024;  // Shadertoy's size
    passes.push_back(p);
  }
  Json doc = {{"shadelab", 1},
              {"description", fmt::format("screen shader {} (the shader-toy extension's)",
                                          fs::path(path).filename().string())},
              {"passes", passes}};
  if (!reader.textures.empty()) doc["textures"] = reader.textures;
  if (!reader.environment.empty()) doc["environment"] = {{"file", reader.environment}};
  return doc;
}

bool usesShaderToyDirectives(const std::string& text) {
  for (const std::string& l : splitLines(text)) {
    std::smatch m;
    if (std::regex_search(l, kDirective) || std::regex_match(l, m, kInclude)) return true;
  }
  return false;
}

}  // namespace shadelab::scene_file
