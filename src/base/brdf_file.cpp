// BRDF Explorer's analytic .brdf files (base/brdf_file.h).
#include "base/brdf_file.h"

#include <algorithm>
#include <regex>
#include <sstream>

#include <fmt/format.h>

#include "base/file.h"
#include "base/glsl_text.h"
#include "base/number.h"

namespace shadelab {

namespace {

bool identifier(const std::string& s) {
  static const std::regex id(R"([A-Za-z_][A-Za-z0-9_]*)");
  return std::regex_match(s, id) && !s.starts_with("gl_");
}

// The parameters section's line, as BRDFBase::processParameterLine takes it (its words after
// the type: a float's MIN MAX DEFAULT, a bool's DEFAULT, a color's R G B; more are ignored).
struct ParameterLine {
  const std::string& path;
  int line;
  Result<float> number(std::istringstream& in, const char* what, const std::string& form) const {
    std::string word;
    if (!(in >> word)) return makeError("{}:{}: '{}' has no {}", path, line, form, what);
    float v = 0.0f;  // as istream's >> reads it: a '+' too
    if (!parseFloatExact(std::string_view(word).substr(word.starts_with('+') ? 1 : 0), v))
      return makeError("{}:{}: {} '{}' in '{}': expected a number", path, line, what, word, form);
    return v;
  }
  Result<BrdfParameter> parse(const std::string& text) const;
};

Result<BrdfParameter> ParameterLine::parse(const std::string& text) const {
  std::istringstream in(text);
  std::string type;
  BrdfParameter p{.line = line};
  in >> type >> p.name;
  if (type != "float" && type != "bool" && type != "color")
    return makeError("{}:{}: unknown parameter type '{}', expected float, bool or color", path,
                     line, type);
  if (!identifier(p.name))
    return makeError("{}:{}: '{}' is not a GLSL name, expected '{} NAME ...'", path, line, p.name,
                     type);
  if (type == "float") {
    const std::string form = "float " + p.name + " MIN MAX DEFAULT";
    auto lo = number(in, "MIN", form);
    auto hi = lo ? number(in, "MAX", form) : Result<float>(lo.error());
    auto v = hi ? number(in, "DEFAULT", form) : Result<float>(hi.error());
    if (!v) return v.error();
    p.min = *lo, p.max = *hi, p.value = glm::vec3(*v, 0.0f, 0.0f);
  } else if (type == "bool") {  // BRDF Explorer reads 0 or 1; true and false are taken too
    p.type = BrdfParameter::Type::Bool;
    std::istringstream::pos_type at = in.tellg();
    std::string word;
    in >> word;
    Result<float> v = word == "true" ? 1.0f : 0.0f;
    if (word != "true" && word != "false") {
      in.clear();
      in.seekg(at);
      v = number(in, "DEFAULT", "bool " + p.name + " DEFAULT");
    }
    if (!v) return v.error();
    p.min = 0.0f, p.max = 1.0f, p.value = glm::vec3(*v != 0.0f ? 1.0f : 0.0f, 0.0f, 0.0f);
  } else {
    p.type = BrdfParameter::Type::Color;
    const std::string form = "color " + p.name + " R G B";
    for (int c = 0; c < 3; ++c) {
      auto v = number(in, c == 0 ? "R" : c == 1 ? "G" : "B", form);
      if (!v) return v.error();
      p.value[c] = *v;
    }
  }
  return p;
}

// The sections as they are read: which is open, since which line.
struct Reader {
  const std::string& path;
  BrdfFile file;
  std::string section;
  int sectionLine = 0;
  bool sawShader = false;
  std::vector<std::string> shaderLines;

  void warn(int line, const std::string& what) {
    std::string w = fmt::format("{}:{}: {}", path, line, what);
    if (std::find(file.warnings.begin(), file.warnings.end(), w) == file.warnings.end())
      file.warnings.push_back(std::move(w));
  }
  Result<void> directive(int line, const std::string& text);
  Result<void> content(int line, const std::string& raw, const std::string& text);
};

Result<void> Reader::directive(int line, const std::string& text) {
  std::istringstream in(text);
  std::string word, name;
  in >> word >> name;
  if (name.empty()) return makeError("{}:{}: '{}' without a section's name", path, line, word);
  if (word == "::begin") {
    if (!section.empty())
      return makeError("{}:{}: ::begin {} inside '{}' (line {}), expected ::end {} first", path,
                       line, name, section, sectionLine, section);
    section = name, sectionLine = line;
    if (name == "shader") {
      if (sawShader) return makeError("{}:{}: a second shader section", path, line);
      sawShader = true, file.shaderLine = line + 1;
    } else if (name != "parameters" && name != "isFunc") {
      warn(line, fmt::format("section '{}' skipped (BRDF Explorer reads parameters, shader "
                             "and isFunc)",
                             name));
    }
    return {};
  }
  if (section.empty()) return makeError("{}:{}: ::end {} outside any section", path, line, name);
  if (name != section)
    return makeError("{}:{}: ::end {}, expected ::end {} (::begin {} at line {})", path, line, name,
                     section, section, sectionLine);
  section.clear();
  return {};
}

Result<void> Reader::content(int line, const std::string& raw, const std::string& text) {
  if (section == "parameters") {
    auto p = ParameterLine{path, line}.parse(text);
    if (!p) return p.error();
    for (const BrdfParameter& q : file.parameters)
      if (q.name == p->name)
        return makeError("{}:{}: parameter '{}' again (line {})", path, line, p->name, q.line);
    file.parameters.push_back(std::move(*p));
  } else if (section == "shader") {
    shaderLines.resize(size_t(line - file.shaderLine), std::string());
    shaderLines.push_back(raw);
  } else if (section == "isFunc") {
    file.importanceSampler += raw + "\n";
  } else if (section.empty()) {
    warn(line, "a line outside any section, skipped");
  }
  return {};
}

Result<void> checkShader(const Reader& r) {
  if (!r.sawShader)
    return makeError(
        "{}: no '::begin shader' section, expected one defining vec3 BRDF(vec3 L, "
        "vec3 V, vec3 N, vec3 X, vec3 Y)",
        r.path);
  static const std::regex comments(R"(//[^\n]*|/\*[\s\S]*?\*/)");
  static const std::regex brdf(R"(\bvec3\s+BRDF\s*\()");
  if (!std::regex_search(std::regex_replace(r.file.shader, comments, " "), brdf))
    return makeError(
        "{}:{}: the shader section defines no vec3 BRDF(vec3 L, vec3 V, vec3 N, "
        "vec3 X, vec3 Y)",
        r.path, r.file.shaderLine - 1);
  return {};
}

}  // namespace

Result<BrdfFile> parseBrdfFile(std::string_view text, const std::string& path) {
  Reader r{.path = path, .file = {.path = path}};
  std::vector<std::string> lines;
  for (size_t at = 0; at <= text.size();) {
    size_t end = std::min(text.find('\n', at), text.size());
    std::string line(text.substr(at, end - at));
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
    at = end + 1;
  }
  const std::string first = trimmed(lines[0]);
  std::string type(first.substr(0, first.find(' ')));
  if (type != "analytic")
    return makeError(
        "{}:1: '{}', expected 'analytic' (the lab reads BRDF Explorer's analytic "
        ".brdf files)",
        path, type);
  for (size_t i = 1; i < lines.size(); ++i) {
    const int line = int(i) + 1;
    const std::string t = trimmed(lines[i]);
    if (t.empty()) continue;
    if (t[0] == '#') {
      if (r.section == "shader")
        r.warn(line,
               "a '#' line in the shader section is a comment in a .brdf file (BRDF "
               "Explorer skips it), not a preprocessor line");
      continue;
    }
    const std::string token = t.substr(0, t.find_first_of(" \t"));
    auto done = token == "::begin" || token == "::end" ? r.directive(line, t)
                                                       : r.content(line, lines[i], t);
    if (!done) return done.error();
  }
  if (!r.section.empty())
    return makeError("{}:{}: ::begin {} has no ::end {}", path, r.sectionLine, r.section,
                     r.section);
  for (const std::string& l : r.shaderLines) r.file.shader += l + "\n";
  if (auto s = checkShader(r); !s) return s.error();
  return std::move(r.file);
}

Result<BrdfFile> loadBrdfFile(const std::string& path) {
  auto text = readTextFile(path);
  if (!text) return text.error();
  return parseBrdfFile(*text, path);
}

std::vector<std::string> definedFunctions(const std::string& source) {
  static const std::regex function(R"(^\s*[A-Za-z_]\w*\s+([A-Za-z_]\w*)\s*\([^;]*$)");
  std::vector<std::string> names;
  int depth = 0;
  for (const std::string& line : splitLines(withoutComments(source))) {
    std::smatch m;
    if (depth == 0 && !line.starts_with("#") && std::regex_search(line, m, function) &&
        std::find(names.begin(), names.end(), m[1].str()) == names.end())
      names.push_back(m[1]);
    for (char c : line) depth += c == '{' ? 1 : c == '}' ? -1 : 0;
  }
  return names;
}

namespace {

// A parameter's uniform with its Param annotation (base/shader_params.h); a range that leaves
// out the default is widened to it.
std::string annotatedUniform(const BrdfParameter& p) {
  switch (p.type) {
    case BrdfParameter::Type::Bool:
      return fmt::format("uniform bool {}{};  // param {}", kBrdfUniformPrefix, p.name,
                         p.value.x != 0.0f ? "true" : "false");
    case BrdfParameter::Type::Color: {
      float top = std::max({1.0f, p.value.x, p.value.y, p.value.z});
      return fmt::format("uniform vec3 {}{};  // color {},{},{} [0, {}]", kBrdfUniformPrefix,
                         p.name, p.value.x, p.value.y, p.value.z, top);
    }
    default:
      return fmt::format("uniform float {}{};  // param {} [{}, {}]", kBrdfUniformPrefix, p.name,
                         p.value.x, std::min(p.min, p.value.x), std::max(p.max, p.value.x));
  }
}

}  // namespace

std::string brdfEntryPoint(const BrdfFile& file, const std::vector<std::string>& labFunctions) {
  std::vector<std::string> renamed;
  for (const std::string& f : labFunctions) {
    bool used = hasWord(file.shader, f);
    for (const BrdfParameter& p : file.parameters) used |= p.name == f;
    if (used && f != "main") renamed.push_back(f);
  }
  std::string out = "#version 330 core\n";
  for (const std::string& f : renamed) out += fmt::format("#define {0} shadelab_lab_{0}\n", f);
  out +=
      "#include \"common/entry.glsl\"\n"
      "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y);\n"
      "vec3 brdf(Surface s, LightSample l) {  // f_r (per sr) in the lecture's units\n"
      "  return 3.14159265358979 * BRDF(l.L, s.view, s.normal, s.tangent, s.bitangent) *\n"
      "         max(dot(s.normal, l.L), 0.0) * l.color;\n"
      "}\n";
  for (const std::string& f : renamed) out += fmt::format("#undef {}\n", f);
  for (const BrdfParameter& p : file.parameters)  // the file's names for its uniforms
    out += fmt::format("#define {0} {1}{0}\n", p.name, kBrdfUniformPrefix);
  for (const BrdfParameter& p : file.parameters)
    out += fmt::format("#line {} 0\n{}\n", p.line, annotatedUniform(p));
  out += fmt::format("#line {} 0\n", file.shaderLine);
  return out + file.shader;
}

std::string brdfAnnotations(const BrdfFile& file) {
  std::string out;
  int line = 1;
  for (const BrdfParameter& p : file.parameters) {
    for (; line < p.line; ++line) out += '\n';
    out += annotatedUniform(p);
  }
  return out + '\n';
}

Result<std::string> annotationText(std::string_view text, const std::string& path) {
  if (!path.ends_with(".brdf")) return std::string(text);
  auto file = parseBrdfFile(text, path);
  if (!file) return file.error();
  return brdfAnnotations(*file);
}

}  // namespace shadelab
