// Uniform annotations: `uniform TYPE NAME; // param DEFAULT [MIN, MAX] DESCRIPTION`.
#include "base/shader_params.h"

#include "base/brdf_file.h"

#include <charconv>
#include <regex>

#include <fmt/format.h>

#include "base/number.h"

namespace shadelab {

namespace {

bool parseFloat(std::string_view s, float& out) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return parseFloatExact(s, out);
}

// Whether every component of a Param's value lies in [lo, hi] (a string always does).
bool withinRange(const ParamValue& value, float lo, float hi) {
  auto inRange = [&](float x) { return x >= lo && x <= hi; };
  return std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, glm::vec3>)
          return inRange(x.x) && inRange(x.y) && inRange(x.z);
        else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, float>)
          return inRange(float(x));
        else
          return true;
      },
      value);
}

// One annotated uniform: its GLSL type and name, the keyword ("param" or "color") and what
// follows it: DEFAULT [MIN, MAX] DESCRIPTION.
Result<ShaderParam> annotation(const std::string& glsl, const std::string& name,
                               const std::string& keyword, const std::string& rest,
                               const std::string& file, size_t number) {
  static const std::regex value(R"(^(\S+)\s*(?:\[\s*([^\],]+)\s*,\s*([^\]]+)\s*\])?\s*(.*)$)");
  auto fail = [&](const std::string& what) {
    return makeError("{}:{}: uniform {}: {}", file, number, name, what);
  };
  std::smatch v;
  std::regex_match(rest, v, value);
  std::string def = v[1];
  bool ranged = v[2].matched;
  float lo = 0.0f, hi = 0.0f;
  if (ranged && (!parseFloat(v[2].str(), lo) || !parseFloat(v[3].str(), hi) || !(lo <= hi)))
    return fail("expected a range [min, max] with min <= max");
  ShaderParam p{.param = {.name = name, .description = v[4]}, .glsl = glsl, .uniform = name};
  if (name.starts_with(kBrdfUniformPrefix))  // a .brdf's parameter (base/brdf_file.h)
    p.param.name = name.substr(std::string_view(kBrdfUniformPrefix).size());
  if (keyword == "color" && glsl != "vec3") return fail("'color' is for vec3 uniforms");
  if (glsl == "bool") {
    if (def != "true" && def != "false") return fail("expected 'param true' or 'param false'");
    p.param.type = ParamType::Bool;
    p.param.value = def == "true";
  } else if (glsl == "vec3") {
    glm::vec3 c;
    size_t a = def.find(','), b = a == std::string::npos ? a : def.find(',', a + 1);
    if (b == std::string::npos || !parseFloat(def.substr(0, a), c.x) ||
        !parseFloat(def.substr(a + 1, b - a - 1), c.y) || !parseFloat(def.substr(b + 1), c.z))
      return fail(fmt::format("expected a default x,y,z, found '{}'", printable(def)));
    p.param.type = keyword == "color" ? ParamType::Color : ParamType::Vec3;
    p.param.value = c;
    if (!ranged)
      lo = keyword == "color" ? 0.0f : -1000.0f, hi = keyword == "color" ? 1.0f : 1000.0f;
  } else {
    float f;
    if (!parseFloat(def, f))
      return fail(fmt::format("expected a number, found '{}'", printable(def)));
    if (!ranged) return fail("expected a range [min, max] after the default");
    if (glsl == "int") {
      if (f != std::floor(f)) return fail("an int's default must be whole");
      p.param.type = ParamType::Int;
      p.param.value = int(f);
    } else {
      p.param.type = ParamType::Float;
      p.param.value = f;
    }
  }
  p.param.min = lo;
  p.param.max = hi;
  bool ok = withinRange(p.param.value, lo, hi);
  if (!ok) return fail("the default is outside its range");
  p.param.defaultValue = p.param.value;
  return p;
}

}  // namespace

Result<std::vector<ShaderParam>> annotatedUniforms(std::string_view text, const std::string& file) {
  static const std::regex line(
      R"(^\s*uniform\s+(float|int|bool|vec3)\s+([A-Za-z_][A-Za-z0-9_]*)\s*;\s*//\s*(param|color)\b\s*(.*)$)");
  std::vector<ShaderParam> out;
  size_t number = 0, start = 0;
  while (start <= text.size()) {
    size_t end = text.find('\n', start);
    std::string l(
        text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
    start = end == std::string_view::npos ? text.size() + 1 : end + 1;
    ++number;
    std::smatch m;
    if (!std::regex_match(l, m, line)) continue;
    auto p = annotation(m[1], m[2], m[3], m[4], file, number);
    if (!p) return p.error();
    out.push_back(std::move(*p));
  }
  return out;
}

void declareParam(Params& params, const Param& p) {
  switch (p.type) {
    case ParamType::Bool:
      params.addBool(p.name, std::get<bool>(p.defaultValue), p.description);
      break;
    case ParamType::Int:
      params.addInt(p.name, std::get<int>(p.defaultValue), int(p.min), int(p.max), p.description);
      break;
    case ParamType::Float:
      params.addFloat(p.name, std::get<float>(p.defaultValue), p.min, p.max, p.description);
      break;
    case ParamType::Vec3:
      params.addVec3(p.name, std::get<glm::vec3>(p.defaultValue), p.min, p.max, p.description);
      break;
    case ParamType::Color:
      params.addColor(p.name, std::get<glm::vec3>(p.defaultValue), p.max, p.description);
      break;
    case ParamType::Choice:
      params.addChoice(p.name, std::get<std::string>(p.defaultValue), p.choices, p.description);
      break;
    case ParamType::Path:
      params.addPath(p.name, p.description);
      break;
  }
}

}  // namespace shadelab
