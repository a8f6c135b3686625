// Params: parsing ("1.5", "true", "0,10,0"), range checks and typed access.
#include "base/params.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include <fmt/ranges.h>

#include "base/number.h"

namespace shadelab {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool parseFloat(std::string_view s, float& out) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  return parseFloatExact(s, out);
}

bool parseInt(std::string_view s, int& out) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size();
}

bool parseBool(std::string_view s, bool& out) {
  s = trim(s);
  if (s == "true" || s == "1" || s == "on" || s == "yes") return out = true, true;
  if (s == "false" || s == "0" || s == "off" || s == "no") return out = false, true;
  return false;
}

bool parseVec3(std::string_view s, glm::vec3& out) {
  for (int i = 0; i < 3; ++i) {
    size_t comma = s.find(',');
    if ((i < 2) != (comma != std::string_view::npos)) return false;
    if (!parseFloat(s.substr(0, comma), out[i])) return false;
    if (i < 2) s.remove_prefix(comma + 1);
  }
  return true;
}

const char* expectedText(ParamType type) {
  switch (type) {
    case ParamType::Bool:
      return "true or false";
    case ParamType::Int:
      return "an integer";
    case ParamType::Float:
      return "a finite number";
    case ParamType::Vec3:
      return "three numbers x,y,z";
    case ParamType::Color:
      return "three numbers r,g,b";
    case ParamType::Choice:
      return "one of the listed choices";
    case ParamType::Path:
      return "a file path";
  }
  return "";
}

std::string rangeText(const Param& p) {
  if (p.type == ParamType::Int) return fmt::format("[{}, {}]", int(p.min), int(p.max));
  return fmt::format("[{}, {}]", p.min, p.max);
}

}  // namespace

const char* paramTypeName(ParamType type) {
  switch (type) {
    case ParamType::Bool:
      return "bool";
    case ParamType::Int:
      return "int";
    case ParamType::Float:
      return "float";
    case ParamType::Vec3:
      return "vec3";
    case ParamType::Color:
      return "color";
    case ParamType::Choice:
      return "choice";
    case ParamType::Path:
      return "path";
  }
  return "";
}

std::string formatParamValue(const Param& param, const ParamValue& value) {
  switch (param.type) {
    case ParamType::Bool:
      return std::get<bool>(value) ? "true" : "false";
    case ParamType::Int:
      return std::to_string(std::get<int>(value));
    case ParamType::Float:
      return fmt::format("{}", std::get<float>(value));
    case ParamType::Vec3:
    case ParamType::Color: {
      glm::vec3 v = std::get<glm::vec3>(value);
      return fmt::format("{},{},{}", v.x, v.y, v.z);
    }
    case ParamType::Choice:
    case ParamType::Path:
      return std::get<std::string>(value);
  }
  return "";
}

Param& Params::add(Param param) {
  assert(!has(param.name) && "param declared twice");
  param.defaultValue = param.value;
  params_.push_back(std::move(param));
  return params_.back();
}

void Params::addBool(std::string name, bool value, std::string description) {
  add({.name = std::move(name),
       .type = ParamType::Bool,
       .description = std::move(description),
       .value = value});
}

void Params::addInt(std::string name, int value, int min, int max, std::string description) {
  assert(min <= value && value <= max);
  add({.name = std::move(name),
       .type = ParamType::Int,
       .description = std::move(description),
       .value = value,
       .min = float(min),
       .max = float(max)});
}

void Params::addFloat(std::string name, float value, float min, float max,
                      std::string description) {
  assert(min <= value && value <= max);
  add({.name = std::move(name),
       .type = ParamType::Float,
       .description = std::move(description),
       .value = value,
       .min = min,
       .max = max});
}

void Params::addVec3(std::string name, glm::vec3 value, float min, float max,
                     std::string description) {
  add({.name = std::move(name),
       .type = ParamType::Vec3,
       .description = std::move(description),
       .value = value,
       .min = min,
       .max = max});
}

void Params::addColor(std::string name, glm::vec3 value, float max, std::string description) {
  add({.name = std::move(name),
       .type = ParamType::Color,
       .description = std::move(description),
       .value = value,
       .min = 0.0f,
       .max = max});
}

void Params::addChoice(std::string name, std::string value, std::vector<std::string> choices,
                       std::string description) {
  assert(std::find(choices.begin(), choices.end(), value) != choices.end());
  add({.name = std::move(name),
       .type = ParamType::Choice,
       .description = std::move(description),
       .value = std::move(value),
       .choices = std::move(choices)});
}

void Params::addPath(std::string name, std::string description) {
  add({.name = std::move(name),
       .type = ParamType::Path,
       .description = std::move(description),
       .value = std::string()});
}

const Param* Params::find(std::string_view name) const {
  for (const Param& p : params_)
    if (p.name == name) return &p;
  return nullptr;
}

Result<void> Params::set(std::string_view name, std::string_view text) {
  const Param* p = find(name);
  if (!p) return makeError("unknown parameter '{}' (see `shadelab list`)", name);
  ParamValue value;
  bool ok = false;
  switch (p->type) {
    case ParamType::Bool:
      ok = parseBool(text, value.emplace<bool>());
      break;
    case ParamType::Int:
      ok = parseInt(text, value.emplace<int>());
      break;
    case ParamType::Float:
      ok = parseFloat(text, value.emplace<float>());
      break;
    case ParamType::Vec3:
    case ParamType::Color:
      ok = parseVec3(text, value.emplace<glm::vec3>());
      break;
    case ParamType::Choice:
    case ParamType::Path:
      value = std::string(trim(text));
      ok = true;
      break;
  }
  if (!ok)
    return makeError("parameter '{}': cannot parse '{}', expected {}", name, text,
                     expectedText(p->type));
  return setValue(name, std::move(value));
}

Result<void> Params::assign(std::string_view assignment) {
  size_t eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0)
    return makeError("--set '{}': expected name=value", assignment);
  return set(trim(assignment.substr(0, eq)), assignment.substr(eq + 1));
}

Result<void> Params::setValue(std::string_view name, ParamValue value) {
  auto it = std::find_if(params_.begin(), params_.end(), [&](auto& p) { return p.name == name; });
  if (it == params_.end()) return makeError("unknown parameter '{}' (see `shadelab list`)", name);
  Param& p = *it;
  if (value.index() != p.defaultValue.index())
    return makeError("parameter '{}': expected {}", name, expectedText(p.type));
  auto outside = [&](float v) { return !(v >= p.min && v <= p.max); };
  bool bad = false;
  if (p.type == ParamType::Int) bad = outside(float(std::get<int>(value)));
  if (p.type == ParamType::Float) bad = outside(std::get<float>(value));
  if (p.type == ParamType::Vec3 || p.type == ParamType::Color) {
    glm::vec3 v = std::get<glm::vec3>(value);
    bad = outside(v.x) || outside(v.y) || outside(v.z);
  }
  if (bad)
    return makeError("parameter '{}': {} is outside the range {}", name, formatParamValue(p, value),
                     rangeText(p));
  if (p.type == ParamType::Choice) {
    const auto& s = std::get<std::string>(value);
    if (std::find(p.choices.begin(), p.choices.end(), s) == p.choices.end())
      return makeError("parameter '{}': '{}' is not one of: {}", name, s,
                       fmt::join(p.choices, ", "));
  }
  p.value = std::move(value);
  return {};
}

const Param& Params::get(std::string_view name, ParamType type) const {
  const Param* p = find(name);
  assert(p && "unknown param");
  assert((p->type == type || (type == ParamType::Vec3 && p->type == ParamType::Color) ||
          (type == ParamType::Path && p->type == ParamType::Choice)) &&
         "param read with the wrong type");
  (void)type;
  return *p;
}

bool Params::getBool(std::string_view name) const {
  return std::get<bool>(get(name, ParamType::Bool).value);
}
int Params::getInt(std::string_view name) const {
  return std::get<int>(get(name, ParamType::Int).value);
}
float Params::getFloat(std::string_view name) const {
  return std::get<float>(get(name, ParamType::Float).value);
}
glm::vec3 Params::getVec3(std::string_view name) const {
  return std::get<glm::vec3>(get(name, ParamType::Vec3).value);
}
const std::string& Params::getString(std::string_view name) const {
  return std::get<std::string>(get(name, ParamType::Path).value);
}

}  // namespace shadelab
