// The #include preprocessor and the compile-log translator.
#include "base/shader_source.h"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string_view>

#include <fmt/format.h>

#include "base/file.h"

namespace shadelab {

namespace {

namespace fs = std::filesystem;

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
  }
  return lines;
}

std::string trimmed(const std::string& s) {
  size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

// "#version N [profile]" (spaces compacted): the versions the lab compiles as GLSL 3.30 core —
// 330, 300 es, and the older 100 to 150 (through legacyPrelude where they need it).
Result<int> parseVersion(const std::string& line) {
  std::istringstream in(line.substr(8));
  std::string number, profile, extra;
  in >> number >> profile >> extra;
  static const std::vector<std::string> older = {"100", "110", "120", "130", "140", "150"};
  bool ok =
      extra.empty() && ((number == "330" && (profile.empty() || profile == "core")) ||
                        (number == "300" && profile == "es") ||
                        (std::find(older.begin(), older.end(), number) != older.end() &&
                         (profile.empty() || profile == "core" || profile == "compatibility" ||
                          (number == "100" && profile == "es"))));
  if (!ok)
    return makeError(
        "'{}': expected '#version 330 core' (or 330, 300 es, 100 to 150, or no version line)",
        line);
  return number == "300" ? 300 : std::stoi(number);
}

class Assembler {
 public:
  Assembler(std::string root, const ShaderFiles& files)
      : root_(std::move(root)), files_in_(files) {}

  Result<ShaderSource> run(const std::string& file) {
    fs::path path = fs::path(root_) / file;
    mainDir_ = path.parent_path();
    if (auto r = emitFile(path, 0, /*top=*/true); !r) return r.error();
    return ShaderSource{.text = out_.str(), .files = files_, .version = version_};
  }

 private:
  Result<void> emitFile(const fs::path& path, int depth, bool top) {
    std::string name = path.lexically_normal().string();
    auto lines = readLines(name);
    if (!lines) return lines.error();
    size_t first = 0;
    while (first < lines->size() && trimmed((*lines)[first]).empty()) ++first;
    if (first == lines->size()) return makeError("{}: shader file is empty", name);

    int index = int(files_.size());
    files_.push_back(name);
    size_t start = 0;
    if (top) {
      std::string line = trimmed((*lines)[first]);
      if (line.starts_with("#version")) {
        auto version = parseVersion(line);
        if (!version) return makeError("{}:{}: {}", name, first + 1, version.error().message);
        version_ = *version;
        start = first + 1;
      }
      out_ << kGlslVersion << "\n";  // what the driver is given, whatever the file says
    }
    out_ << "#line " << start + 1 << " " << index << "\n";
    for (size_t i = start; i < lines->size(); ++i) {
      const std::string& line = (*lines)[i];
      std::string t = trimmed(line);
      if (t.starts_with("#version"))
        return makeError("{}:{}: #version is only allowed on the first line of the main file", name,
                         i + 1);
      if (!t.starts_with("#include")) {
        out_ << line << "\n";
        continue;
      }
      if (auto r = emitInclude(t, path, {name, i + 1}, depth); !r) return r;
      out_ << "#line " << i + 2 << " " << index << "\n";
    }
    return {};
  }

  // A file's lines, within the size limits.
  Result<std::vector<std::string>> readLines(const std::string& name) {
    auto text = files_in_.read(name);
    if (!text) return text.error();
    if (text->size() > kMaxShaderFileBytes)
      return makeError("{}: {} bytes, more than the {} a shader file may have", name, text->size(),
                       kMaxShaderFileBytes);
    total_ += text->size();
    if (total_ > kMaxShaderSourceBytes)
      return makeError("{}: the shader and its includes exceed {} bytes", name,
                       kMaxShaderSourceBytes);
    return splitLines(*text);
  }

  struct Where {
    std::string file;
    size_t line = 0;
  };

  // `#include "file"` (trimmed, at `at` in the file `from`): the file beside `from`, beside the
  // main file (a student's copy of the lab's folder includes its own common/ throughout), or
  // under the root; once per program.
  Result<void> emitInclude(const std::string& t, const fs::path& from, const Where& at, int depth) {
    size_t q0 = t.find('"'), q1 = t.rfind('"');
    if (q0 == std::string::npos || q1 <= q0)
      return makeError("{}:{}: expected #include \"file\"", at.file, at.line);
    std::string include = t.substr(q0 + 1, q1 - q0 - 1);
    if (depth + 1 > kMaxIncludeDepth)
      return makeError("{}:{}: includes nest deeper than {} (a cycle?)", at.file, at.line,
                       kMaxIncludeDepth);
    fs::path local = from.parent_path() / include, beside = mainDir_ / include,
             shared = fs::path(root_) / include;
    fs::path found = files_in_.exists(local.string())    ? local
                     : files_in_.exists(beside.string()) ? beside
                     : files_in_.exists(shared.string()) ? shared
                                                         : fs::path();
    if (found.empty())
      return makeError("{}:{}: cannot find include '{}' (looked in {} and {})", at.file, at.line,
                       include, from.parent_path().string(), root_);
    std::string key = files_in_.identity(found.string());
    if (std::find(included_.begin(), included_.end(), key) != included_.end()) return {};
    included_.push_back(key);
    return emitFile(found, depth + 1, false);
  }

  std::string root_;
  fs::path mainDir_;  // the main file's folder: a copy of the lab's shaders there is used whole
  int version_ = 0;   // the main file's #version; 0 without one
  const ShaderFiles& files_in_;
  size_t total_ = 0;
  std::ostringstream out_;
  std::vector<std::string> files_;
  std::vector<std::string> included_;
};

}  // namespace

const ShaderFiles& diskShaderFiles() {
  static const ShaderFiles files{
      .exists =
          [](const std::string& path) {
            std::error_code ec;
            return fs::is_regular_file(path, ec);
          },
      .read = [](const std::string& path) { return readTextFile(path, kMaxShaderFileBytes); },
      .identity =
          [](const std::string& path) {
            std::error_code ec;
            return fs::weakly_canonical(path, ec).string();
          }};
  return files;
}

ShaderFiles memoryShaderFiles(const std::map<std::string, std::string>& files) {
  return {.exists = [&files](const std::string& path) { return files.contains(path); },
          .read = [&files](const std::string& path) -> Result<std::string> {
            auto it = files.find(path);
            if (it == files.end()) return makeError("{}: no such file", path);
            return it->second;
          },
          .identity = [](const std::string& path) { return path; }};
}

Result<ShaderSource> loadShaderSource(const std::string& dir, const std::string& file,
                                      const ShaderFiles& files) {
  return Assembler(dir, files).run(file);
}

namespace {

// The text without its comments (each replaced by a space), for looking for words in code.
// The text with its comments blanked to spaces (their newlines kept): the same length, so that
// a position found in it is a position in the text, and lines stay lines.
std::string withoutComments(const std::string& text) {
  std::string code = text;
  for (size_t i = 0; i + 1 < code.size(); ++i) {
    if (code.compare(i, 2, "//") == 0) {
      while (i < code.size() && code[i] != '\n') code[i++] = ' ';
    } else if (code.compare(i, 2, "/*") == 0) {
      size_t end = code.find("*/", i + 2);
      end = end == std::string::npos ? code.size() : end + 2;
      for (; i < end; ++i)
        if (code[i] != '\n') code[i] = ' ';
      --i;
    }
  }
  return code;
}

bool hasWord(const std::string& code, const std::string& word) {
  auto isId = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (size_t at = code.find(word); at != std::string::npos; at = code.find(word, at + 1))
    if ((at == 0 || !isId(code[at - 1])) &&
        (at + word.size() >= code.size() || !isId(code[at + word.size()])))
      return true;
  return false;
}

}  // namespace

bool isShadertoy(const ShaderSource& source) {
  static const std::regex mainDefined(R"(\bvoid\s+main\s*\()");
  std::string code = withoutComments(source.text);
  return hasWord(code, "mainImage") && !std::regex_search(code, mainDefined);
}

std::string stageEpilogue(const ShaderSource& source, ShaderStage stage) {
  if (stage != ShaderStage::Fragment || !isShadertoy(source)) return {};
  // A golfer's `#define mainImage(o, u) ...` is not this call's.
  return "\n#undef mainImage\nvoid main() {\n  vec4 color = vec4(0.0, 0.0, 0.0, 1.0);\n"
         "  mainImage(color, gl_FragCoord.xy);\n  shadelab_fragColor = color;\n}\n";
}

bool usesLengthMethod(const ShaderSource& source) {
  return withoutComments(source.text).find(".length()") != std::string::npos;
}

bool usesPacking(const ShaderSource& source) {
  static const std::regex packing(R"(\b(un)?pack(Snorm|Unorm|Half)2x16\s*\()");
  return std::regex_search(withoutComments(source.text), packing);
}

std::string stagePrelude(const ShaderSource& source, ShaderStage stage) {
  bool vertex = stage == ShaderStage::Vertex;
  std::string out;
  // Shadertoy's inputs, as it declares them for a shader (its "Shader Inputs").
  if (!vertex && isShadertoy(source))
    out +=
        "uniform vec3 iResolution;\nuniform float iTime;\nuniform float iTimeDelta;\n"
        "uniform float iFrameRate;\nuniform int iFrame;\nuniform float iChannelTime[4];\n"
        "uniform vec3 iChannelResolution[4];\nuniform vec4 iMouse;\nuniform vec4 iDate;\n"
        "uniform float iSampleRate;\nuniform sampler2D iChannel0;\nuniform sampler2D iChannel1;\n"
        "uniform sampler2D iChannel2;\nuniform sampler2D iChannel3;\n"
        "out vec4 shadelab_fragColor;\n";
  if (source.version == 330 || source.version == 300) return out;
  std::string code = withoutComments(source.text);
  if (hasWord(code, "attribute") && vertex) out += "#define attribute in\n";
  if (hasWord(code, "varying")) out += vertex ? "#define varying out\n" : "#define varying in\n";
  const std::pair<const char*, const char*> renamed[] = {{"texture2D", "texture"},
                                                         {"texture2DProj", "textureProj"},
                                                         {"texture2DLod", "textureLod"},
                                                         {"texture2DProjLod", "textureProjLod"},
                                                         {"textureCube", "texture"},
                                                         {"textureCubeLod", "textureLod"},
                                                         {"texture2DLodEXT", "textureLod"},
                                                         {"textureCubeLodEXT", "textureLod"},
                                                         {"texture2DGradEXT", "textureGrad"},
                                                         {"gl_FragDepthEXT", "gl_FragDepth"}};
  for (auto [from, to] : renamed)
    if (hasWord(code, from)) out += fmt::format("#define {} {}\n", from, to);
  if (!vertex && hasWord(code, "gl_FragColor"))
    out += "out vec4 shadelab_FragColor;\n#define gl_FragColor shadelab_FragColor\n";
  else if (!vertex && hasWord(code, "gl_FragData"))
    out += "out vec4 shadelab_FragData[1];\n#define gl_FragData shadelab_FragData\n";
  return out;
}

namespace {

bool identifierChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

// Replaces every whole-word `from` (not part of a longer identifier) with `to`.
std::string replaceWord(const std::string& text, const std::string& from, const std::string& to) {
  std::string out;
  size_t pos = 0;
  for (size_t at; (at = text.find(from, pos)) != std::string::npos; pos = at + from.size()) {
    bool before = at > 0 && identifierChar(text[at - 1]);
    bool after = at + from.size() < text.size() && identifierChar(text[at + from.size()]);
    out.append(text, pos, at - pos);
    out += before || after ? from : to;
  }
  out.append(text, pos, std::string::npos);
  return out;
}

}  // namespace

std::string toDialect(const std::string& source, ShaderStage stage, const GlslDialect& dialect) {
  if (!dialect.es) return source;
  size_t firstLine = source.find('\n');
  std::string body = firstLine == std::string::npos ? std::string() : source.substr(firstLine + 1);
  std::string prelude = "#version 300 es\n";
  if (dialect.clipDistanceExtension)
    prelude += "#extension GL_ANGLE_clip_cull_distance : require\n";
  // ES gives float and int no default in the fragment stage, nor these samplers in any.
  prelude +=
      "precision highp float;\nprecision highp int;\nprecision highp sampler2D;\n"
      "precision highp samplerCube;\nprecision highp sampler2DArray;\n"
      "precision highp sampler2DShadow;\nprecision highp sampler2DArrayShadow;\n"
      "precision highp sampler3D;\n#define SHADELAB_GLSL_ES 1\n";
  if (dialect.clipDistanceExtension) return prelude + body;
  // gl_ClipDistance[0] by hand: an output written before main's own code runs, and a discard.
  bool vertex = stage == ShaderStage::Vertex;
  prelude += vertex ? "out float shadelab_clipDistance;\n" : "in float shadelab_clipDistance;\n";
  body = replaceWord(body, "gl_ClipDistance[0]", "shadelab_clipDistance");
  body = replaceWord(body, "main", "shadelab_main");
  body +=
      vertex
          ? "void main() {\n  shadelab_clipDistance = 1.0;\n  shadelab_main();\n}\n"
          : "void main() {\n  if (shadelab_clipDistance < 0.0) discard;\n  shadelab_main();\n}\n";
  return prelude + body;
}

namespace {

// Reads digits at `pos`; false when there are none.
bool readNumber(const std::string& s, size_t& pos, std::string& out) {
  size_t start = pos;
  while (pos < s.size() && std::isdigit(static_cast<unsigned char>(s[pos]))) ++pos;
  out = s.substr(start, pos - start);
  return pos > start;
}

bool consume(const std::string& s, size_t& pos, std::string_view text) {
  if (s.compare(pos, text.size(), text) != 0) return false;
  pos += text.size();
  return true;
}

// "0:12(5): msg" (Mesa), "0(12) : msg" (NVIDIA), "ERROR: 0:12: msg" (AMD, Intel).
bool parseLogLine(const std::string& line, std::string& source, std::string& number,
                  std::string& message) {
  size_t pos = 0;
  std::string severity;
  for (const char* s : {"ERROR: ", "WARNING: "})
    if (consume(line, pos, s)) severity = std::string(s, std::strlen(s) - 2);
  std::string column;
  if (!readNumber(line, pos, source)) return false;
  if (severity.empty() && consume(line, pos, "(")) {  // NVIDIA
    if (!readNumber(line, pos, number) || !consume(line, pos, ") : ")) return false;
  } else {
    if (!consume(line, pos, ":") || !readNumber(line, pos, number)) return false;
    if (consume(line, pos, "(") && !(readNumber(line, pos, column) && consume(line, pos, ")")))
      return false;
    if (!consume(line, pos, ": ")) return false;
  }
  message = (severity.empty() ? "" : severity + ": ") + line.substr(pos);
  return true;
}

}  // namespace

std::string translateShaderLog(const std::string& log, const std::vector<std::string>& files) {
  std::string out;
  for (const std::string& line : splitLines(log)) {
    std::string source, number, message, text = line;
    if (parseLogLine(line, source, number, message)) {
      size_t i = 0;
      auto [end, ec] = std::from_chars(source.data(), source.data() + source.size(), i);
      std::string file =
          ec == std::errc() && i < files.size() ? files[i] : "<source " + source + ">";
      text = file + ":" + number + ": " + message;
    }
    if (trimmed(text).empty()) continue;
    if (!out.empty()) out += "\n";
    out += text;
  }
  return out;
}

namespace {

// Where a stage's own declarations may go: after its #version line and any #extension lines,
// which must come first.
size_t afterDirectives(const std::string& out) {
  size_t at = out.starts_with("#version") ? out.find('\n') + 1 : 0;
  for (size_t e = out.find("\n#extension"); e != std::string::npos;
       e = out.find("\n#extension", e + 1))
    at = std::max(at, out.find('\n', e + 1) + 1);
  return at;
}

// The index just past the parenthesis that closes the one at `open`, or npos.
size_t closing(const std::string& code, size_t open) {
  int depth = 0;
  for (size_t i = open; i < code.size(); ++i) {
    if (code[i] == '(') ++depth;
    if (code[i] == ')' && --depth == 0) return i + 1;
  }
  return std::string::npos;
}

// The positions of `word` in `code` as a whole identifier followed (after blanks) by '('.
std::vector<std::pair<size_t, size_t>> calls(const std::string& code, std::string_view word) {
  std::vector<std::pair<size_t, size_t>> out;  // (word, its opening parenthesis)
  for (size_t i = code.find(word); i != std::string::npos; i = code.find(word, i + 1)) {
    if ((i > 0 && identifierChar(code[i - 1])) ||
        (i + word.size() < code.size() && identifierChar(code[i + word.size()])))
      continue;
    size_t open = code.find_first_not_of(" \t\r\n", i + word.size());
    if (open != std::string::npos && code[open] == '(') out.emplace_back(i, open);
  }
  return out;
}

}  // namespace

std::string guardLoops(const std::string& text, int limit) {
  // Comments and preprocessor lines blanked in a copy of the same length: positions found in
  // it are positions in the text.
  std::string code = withoutComments(text);
  for (size_t i = 0; i < code.size();) {
    size_t end = code.find('\n', i);
    if (end == std::string::npos) end = code.size();
    size_t first = code.find_first_not_of(" \t", i);
    if (first < end && code[first] == '#')
      std::fill(code.begin() + long(i), code.begin() + long(end), ' ');
    i = end + 1;
  }
  struct Edit {
    size_t at, length;
    std::string with;
  };
  std::vector<Edit> edits;
  const std::string guard = "shadelab_loopGuard()";
  for (auto [word, open] : calls(code, "while")) {
    size_t close = closing(code, open);
    if (close == std::string::npos) continue;
    edits.push_back({open + 1, 0, guard + " && ("});
    edits.push_back({close - 1, 0, ")"});
  }
  for (auto [word, open] : calls(code, "for")) {
    size_t close = closing(code, open);
    if (close == std::string::npos) continue;
    // The condition: between the header's first and second top-level semicolons.
    size_t first = std::string::npos, second = std::string::npos;
    int depth = 0;
    for (size_t i = open + 1; i + 1 < close; ++i) {
      if (code[i] == '(') ++depth;
      if (code[i] == ')') --depth;
      if (code[i] == ';' && depth == 0) (first == std::string::npos ? first : second) = i;
      if (second != std::string::npos) break;
    }
    if (second == std::string::npos) continue;
    bool empty = code.find_first_not_of(" \t\r\n", first + 1) == second;
    if (empty) {
      edits.push_back({first + 1, 0, " " + guard});
    } else {
      edits.push_back({first + 1, 0, " " + guard + " && ("});
      edits.push_back({second, 0, ")"});
    }
  }
  auto mains = calls(code, "main");
  for (auto [word, open] : mains) {
    size_t before = code.find_last_not_of(" \t\r\n", word == 0 ? 0 : word - 1);
    if (before != std::string::npos && before >= 3 && code.compare(before - 3, 4, "void") == 0) {
      edits.push_back({word, 4, "shadelab_guardedMain"});
      break;
    }
  }
  std::sort(edits.begin(), edits.end(), [](const Edit& a, const Edit& b) { return a.at > b.at; });
  std::string out = text;
  for (const Edit& e : edits) out.replace(e.at, e.length, e.with);
  size_t at = afterDirectives(out);
  out.insert(at, fmt::format("int shadelab_loopIterations = 0;\nbool shadelab_looped = false;\n"
                             "bool shadelab_loopGuard() {{\n"
                             "  if (++shadelab_loopIterations <= {}) return true;\n"
                             "  shadelab_looped = true;\n  return false;\n}}\n",
                             limit));
  out += "\nvoid main() {\n  shadelab_guardedMain();\n  if (!shadelab_looped) discard;\n}\n";
  return out;
}

Result<ShaderWatch> parseShaderWatch(const std::string& text) {
  static const std::regex form(R"(^(.+?):([0-9]{1,7}):(.+)$)");
  std::smatch m;
  if (!std::regex_match(text, m, form))
    return makeError(
        "--watch '{}': expected FILE:LINE:EXPR (a GLSL expression valid after "
        "that line)",
        text);
  ShaderWatch w{.file = m[1], .line = std::stoi(m[2]), .expression = m[3]};
  if (w.line < 1) return makeError("--watch '{}': lines count from 1", text);
  if (!std::filesystem::is_regular_file(w.file))
    return makeError("--watch '{}': no such shader file {}", text, w.file);
  return w;
}

namespace {

bool sameFile(const std::string& a, const std::string& b) {
  std::error_code ec;
  return std::filesystem::equivalent(a, b, ec);
}

}  // namespace

bool watches(const ShaderWatch& watch, const std::vector<std::string>& files) {
  return std::any_of(files.begin(), files.end(),
                     [&](const std::string& f) { return sameFile(f, watch.file); });
}

ShaderFiles watchedShaderFiles(const ShaderFiles& base, const ShaderWatch& watch) {
  ShaderFiles files = base;
  files.read = [&base, watch](const std::string& path) -> Result<std::string> {
    auto text = base.read(path);
    if (!text || !sameFile(path, watch.file)) return text;
    std::vector<std::string> lines = splitLines(*text);
    if (size_t(watch.line) > lines.size())
      return makeError("--watch {}:{}: the file has {} lines", watch.file, watch.line,
                       lines.size());
    std::string& line = lines[size_t(watch.line) - 1];
    size_t comment = line.find("//");
    line.insert(comment == std::string::npos ? line.size() : comment,
                " shadelab_watch((" + watch.expression + "));");
    std::string out;
    for (const std::string& l : lines) out += l + "\n";
    return out;
  };
  return files;
}

Result<std::string> wrapWatchedMain(const std::string& text, const ShaderWatch& watch) {
  std::string code = text;
  static const std::regex output(R"(\bout\s+(?:(?:highp|mediump|lowp)\s+)?vec4\s+(\w+)\s*;)");
  std::smatch m;
  std::string target;
  if (std::regex_search(code, m, output))
    target = m[1];
  else if (code.find("gl_FragColor") != std::string::npos)
    target = "gl_FragColor";
  else
    return makeError("--watch {}: the fragment stage declares no vec4 output", watch.file);
  static const std::regex mainDefinition(R"(\bvoid\s+main\s*\(\s*(void)?\s*\))");
  if (!std::regex_search(code, m, mainDefinition))
    return makeError("--watch {}: the fragment stage has no main()", watch.file);
  std::string out = code.substr(0, size_t(m.position(0))) + "void shadelab_watchedMain()" +
                    code.substr(size_t(m.position(0) + m.length(0)));
  std::string record =
      "vec4 shadelab_watched = vec4(0.0);\nint shadelab_watchedComponents = 0;\n"
      "void shadelab_watch(float v) { shadelab_watched = vec4(v, 0.0, 0.0, 0.0); "
      "shadelab_watchedComponents = 1; }\n"
      "void shadelab_watch(vec2 v) { shadelab_watched = vec4(v, 0.0, 0.0); "
      "shadelab_watchedComponents = 2; }\n"
      "void shadelab_watch(vec3 v) { shadelab_watched = vec4(v, 0.0); "
      "shadelab_watchedComponents = 3; }\n"
      "void shadelab_watch(vec4 v) { shadelab_watched = v; shadelab_watchedComponents = 4; }\n"
      "void shadelab_watch(int v) { shadelab_watch(float(v)); }\n"
      "void shadelab_watch(bool v) { shadelab_watch(v ? 1.0 : 0.0); }\n"
      "void shadelab_watch(ivec2 v) { shadelab_watch(vec2(v)); }\n"
      "void shadelab_watch(ivec3 v) { shadelab_watch(vec3(v)); }\n"
      "void shadelab_watch(ivec4 v) { shadelab_watch(vec4(v)); }\n";
  size_t at = afterDirectives(out);
  out.insert(at, record);
  out += fmt::format("\nvoid main() {{\n  shadelab_watchedMain();\n  {} = {};\n}}\n", target,
                     watch.pass == 0 ? "shadelab_watched"
                                     : "vec4(float(shadelab_watchedComponents), 0.0, 0.0, 1.0)");
  return out;
}

}  // namespace shadelab
