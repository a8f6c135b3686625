// JSON values of a scene file, typed and checked, with Param references.
#include "scenefile/values.h"

#include "base/text.h"

#include "base/json_depth.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace shadelab {

namespace {

std::string kind(const Json& j) {
  if (j.is_string()) return fmt::format("the string \"{}\"", printable(j.get<std::string>()));
  if (j.is_array()) return "an array";
  if (j.is_object()) return "an object";
  if (j.is_boolean()) return "a boolean";
  if (j.is_number()) return "a number";
  return "null";
}

}  // namespace

std::string nearestKey(std::string_view key, std::span<const char* const> keys) {
  std::string best;
  size_t bestDistance = SIZE_MAX;
  for (const char* k : keys)
    if (size_t d = editDistance(key, k); d < bestDistance) bestDistance = d, best = k;
  return best;
}

Result<void> JsonValue::checkObject(std::span<const char* const> keys) const {
  if (!json_->is_object()) return fail("expected an object, found {}", kind(*json_));
  for (const auto& item : json_->items()) {
    const std::string& key = item.key();
    if (std::find_if(keys.begin(), keys.end(), [&](const char* k) { return key == k; }) ==
        keys.end())
      return fail("unknown key \"{}\" (did you mean \"{}\"?)", printable(key),
                  nearestKey(key, keys));
  }
  return {};
}

JsonValue JsonValue::at(const char* key) const {
  // The root's where is the file's name alone: "scene.json: nodes[0].mesh".
  bool root = where_.find(": ") == std::string::npos;
  return {json_->at(key), where_ + (root ? ": " : ".") + key, params_};
}

JsonValue JsonValue::at(size_t index) const {
  return {json_->at(index), fmt::format("{}[{}]", where_, index), params_};
}

std::optional<std::string> JsonValue::paramReference() const {
  if (!json_->is_string()) return std::nullopt;
  const std::string& s = json_->get_ref<const std::string&>();
  if (s.size() < 2 || s[0] != '$') return std::nullopt;
  return s.substr(1);
}

Result<const Param*> JsonValue::param(std::initializer_list<ParamType> types) const {
  std::string name = *paramReference();
  const Param* p = params_ ? params_->find(name) : nullptr;
  if (!p) return fail("\"${}\" names no Param (declare it under \"params\")", printable(name));
  if (std::find(types.begin(), types.end(), p->type) == types.end())
    return fail("\"${}\" is a {} Param, expected {}", name, paramTypeName(p->type),
                paramTypeName(*types.begin()));
  return p;
}

Result<float> JsonValue::number(float min, float max) const {
  float v = 0.0f;
  if (paramReference()) {
    auto p = param({ParamType::Float, ParamType::Int});
    if (!p) return p.error();
    v = (*p)->type == ParamType::Int ? float(params_->getInt((*p)->name))
                                     : params_->getFloat((*p)->name);
  } else if (json_->is_number()) {
    double d = json_->get<double>();
    if (!std::isfinite(d) || std::abs(d) > 1e30) return fail("{} is not a finite number", d);
    v = float(d);
  } else {
    return fail("expected a number, found {}", kind(*json_));
  }
  if (!(v >= min && v <= max)) return fail("{} is out of range, expected {} to {}", v, min, max);
  return v;
}

Result<int> JsonValue::integer(int min, int max) const {
  if (!paramReference() && !(json_->is_number_integer()))
    return fail("expected a whole number, found {}", kind(*json_));
  auto v = number(float(min), float(max));
  if (!v) return v.error();
  return int(std::lround(*v));
}

Result<bool> JsonValue::boolean() const {
  if (paramReference()) {
    auto p = param({ParamType::Bool});
    if (!p) return p.error();
    return params_->getBool((*p)->name);
  }
  if (!json_->is_boolean()) return fail("expected true or false, found {}", kind(*json_));
  return json_->get<bool>();
}

Result<glm::vec3> JsonValue::vec3(float min, float max) const {
  glm::vec3 v;
  if (paramReference()) {
    auto p = param({ParamType::Vec3, ParamType::Color});
    if (!p) return p.error();
    v = params_->getVec3((*p)->name);
  } else if (json_->is_array() && json_->size() == 3) {
    for (size_t i = 0; i < 3; ++i) {
      auto c = at(i).number(min, max);
      if (!c) return c.error();
      v[int(i)] = *c;
    }
  } else {
    return fail("expected [x, y, z], found {}", kind(*json_));
  }
  for (int i = 0; i < 3; ++i)
    if (!(v[i] >= min && v[i] <= max))
      return fail("component {} ({}) is out of range, expected {} to {}", i, v[i], min, max);
  return v;
}

Result<std::string> JsonValue::string() const {
  if (paramReference()) {
    auto p = param({ParamType::Path, ParamType::Choice});
    if (!p) return p.error();
    return params_->getString((*p)->name);
  }
  if (!json_->is_string()) return fail("expected a string, found {}", kind(*json_));
  return json_->get<std::string>();
}

Result<std::string> JsonValue::choice(std::initializer_list<const char*> choices) const {
  auto s = string();
  if (!s) return s.error();
  for (const char* c : choices)
    if (*s == c) return s;
  return fail("\"{}\" is not one of the choices (did you mean \"{}\"?)", printable(*s),
              nearestKey(*s, std::span(choices.begin(), choices.size())));
}

Result<Json> parseJson(std::string_view text, const std::string& name) {
  if (auto r = checkJsonDepth(text, 600); !r) return makeError("{}: {}", name, r.error().message);
  try {
    return Json::parse(text.begin(), text.end());
  } catch (const Json::parse_error& e) {
    size_t at = std::min(e.byte > 0 ? e.byte - 1 : 0, text.size());
    size_t line = 1 + size_t(std::count(text.begin(), text.begin() + long(at), '\n'));
    size_t lineStart = text.rfind('\n', at == 0 ? 0 : at - 1);
    size_t column = at - (lineStart == std::string_view::npos ? 0 : lineStart + 1) + 1;
    std::string what = e.what();
    size_t colon = what.rfind(": ");
    return makeError("{}:{}:{}: malformed JSON: {}", name, line, column,
                     printable(colon == std::string::npos ? what : what.substr(colon + 2)));
  } catch (const Json::out_of_range& e) {
    // A number beyond a double ("1e999"): the library names the number, not where it is.
    std::string what = e.what();
    size_t open = what.find('\''), close = what.rfind('\'');
    std::string number = open < close ? what.substr(open + 1, close - open - 1) : "";
    size_t at = number.empty() ? std::string_view::npos : text.find(number);
    if (at == std::string_view::npos)
      return makeError("{}: malformed JSON: a number too large for a double", name);
    size_t line = 1 + size_t(std::count(text.begin(), text.begin() + long(at), '\n'));
    size_t lineStart = at == 0 ? std::string_view::npos : text.rfind('\n', at - 1);
    size_t column = at - (lineStart == std::string_view::npos ? 0 : lineStart + 1) + 1;
    return makeError("{}:{}:{}: malformed JSON: {} is too large for a double", name, line, column,
                     printable(number));
  }
}

namespace {

// One line: {"a": 1, "b": [1, 2]}.
std::string compactJson(const OrderedJson& j) {
  if (j.is_object()) {
    std::string s = "{";
    for (auto it = j.begin(); it != j.end(); ++it)
      s += (it == j.begin() ? "" : ", ") + OrderedJson(it.key()).dump() + ": " +
           compactJson(it.value());
    return s + "}";
  }
  if (j.is_array()) {
    std::string s = "[";
    for (size_t i = 0; i < j.size(); ++i) s += (i ? ", " : "") + compactJson(j[i]);
    return s + "]";
  }
  return j.dump();
}

// `indent`: the line's indentation; `column`: where the value starts on it.
void prettyJson(const OrderedJson& j, int indent, int column, int width, std::string& out) {
  std::string line = compactJson(j);
  if (!j.is_structured() || j.empty() || column + int(line.size()) <= width) {
    out += line;
    return;
  }
  std::string pad(size_t(indent + 2), ' ');
  bool object = j.is_object();
  out += object ? "{\n" : "[\n";
  size_t i = 0;
  for (auto it = j.begin(); it != j.end(); ++it, ++i) {
    out += pad;
    int column = indent + 2;
    if (object) {
      std::string key = OrderedJson(it.key()).dump() + ": ";
      out += key;
      column += int(key.size());
    }
    prettyJson(it.value(), indent + 2, column, width, out);
    out += i + 1 < j.size() ? ",\n" : "\n";
  }
  out += std::string(size_t(indent), ' ') + (object ? "}" : "]");
}

}  // namespace

std::string prettyJson(const OrderedJson& json, int width) {
  std::string out;
  prettyJson(json, 0, 0, width, out);
  return out;
}

}  // namespace shadelab
