// The loop guard and the watch (explain/instrument.h): edits of a stage's text that keep its
// #line numbering, so that the driver's messages still name the student's lines.
#include "explain/instrument.h"

#include <algorithm>
#include <filesystem>
#include <regex>
#include <string_view>

#include <fmt/format.h>

#include "base/glsl_text.h"

namespace shadelab {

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

// The text with comments and preprocessor lines blanked, in a copy of the same length:
// positions found in it are positions in the text.
std::string codeOnly(const std::string& text) {
  std::string code = withoutComments(text);
  for (size_t i = 0; i < code.size();) {
    size_t end = code.find('\n', i);
    if (end == std::string::npos) end = code.size();
    size_t first = code.find_first_not_of(" \t", i);
    if (first < end && code[first] == '#')
      std::fill(code.begin() + long(i), code.begin() + long(end), ' ');
    i = end + 1;
  }
  return code;
}

struct Edit {
  size_t at, length;
  std::string with;
};

// A `for` header's condition: between its first and second top-level semicolons.
void guardFor(const std::string& code, size_t open, std::vector<Edit>& edits,
              const std::string& guard) {
  size_t close = closing(code, open);
  if (close == std::string::npos) return;
  size_t first = std::string::npos, second = std::string::npos;
  int depth = 0;
  for (size_t i = open + 1; i + 1 < close; ++i) {
    if (code[i] == '(') ++depth;
    if (code[i] == ')') --depth;
    if (code[i] == ';' && depth == 0) (first == std::string::npos ? first : second) = i;
    if (second != std::string::npos) break;
  }
  if (second == std::string::npos) return;
  bool empty = code.find_first_not_of(" \t\r\n", first + 1) == second;
  if (empty) {
    edits.push_back({first + 1, 0, " " + guard});
  } else {
    edits.push_back({first + 1, 0, " " + guard + " && ("});
    edits.push_back({second, 0, ")"});
  }
}

}  // namespace

std::string guardLoops(const std::string& text, int limit) {
  std::string code = codeOnly(text);
  std::vector<Edit> edits;
  const std::string guard = "shadelab_loopGuard()";
  for (auto [word, open] : calls(code, "while")) {
    size_t close = closing(code, open);
    if (close == std::string::npos) continue;
    edits.push_back({open + 1, 0, guard + " && ("});
    edits.push_back({close - 1, 0, ")"});
  }
  for (auto [word, open] : calls(code, "for")) guardFor(code, open, edits, guard);
  for (auto [word, open] : calls(code, "main")) {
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

ShaderInstrument loopGuardInstrument(int limit) {
  return {.fragment = [limit](const std::string& text,
                              const std::vector<std::string>&) -> Result<std::string> {
    return guardLoops(text, limit);
  }};
}

ShaderInstrument watchInstrument(const ShaderWatch& watch) {
  return {.files = [watch](const ShaderFiles& base) { return watchedShaderFiles(base, watch); },
          .fragment = [watch](const std::string& text,
                              const std::vector<std::string>& files) -> Result<std::string> {
            if (!watches(watch, files)) return text;
            return wrapWatchedMain(text, watch);
          }};
}

}  // namespace shadelab
