// Reading a scene file's JSON: every object's keys checked (an unknown one names the nearest
// valid key), every value typed, and "$name" in place of any value reading the Param `name`.
#pragma once

#include <initializer_list>
#include <span>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "base/error.h"
#include "base/params.h"

namespace shadelab {

using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;  // what export writes: keys in the order given

// The valid key nearest to `key` (edit distance), for "did you mean".
std::string nearestKey(std::string_view key, std::span<const char* const> keys);

// A JSON value with where it is ("scene.json: materials.floor.color") and the Params its "$name"
// references read.
class JsonValue {
 public:
  // `where`: the file's name for the document's root, else "file: path.to[3].value".
  JsonValue(const Json& json, std::string where, const Params* params)
      : json_(&json), where_(std::move(where)), params_(params) {}

  // Fails unless this is an object whose every key is one of `keys`.
  Result<void> checkObject(std::span<const char* const> keys) const;
  Result<void> checkObject(std::initializer_list<const char*> keys) const {
    return checkObject(std::span(keys.begin(), keys.size()));
  }
  bool has(const char* key) const { return json_->is_object() && json_->contains(key); }
  JsonValue at(const char* key) const;
  JsonValue at(size_t index) const;
  size_t size() const { return json_->size(); }
  bool isArray() const { return json_->is_array(); }
  bool isObject() const { return json_->is_object(); }
  bool isString() const { return json_->is_string(); }
  const Json& json() const { return *json_; }
  const std::string& where() const { return where_; }

  Result<float> number(float min = -1e30f, float max = 1e30f) const;
  Result<int> integer(int min, int max) const;
  Result<bool> boolean() const;
  Result<glm::vec3> vec3(float min = -1e30f, float max = 1e30f) const;
  Result<std::string> string() const;
  // A string that is one of `choices`.
  Result<std::string> choice(std::initializer_list<const char*> choices) const;
  // A "$name" reference, or nothing when the value is not one.
  std::optional<std::string> paramReference() const;

  // "where: what", the message every failure carries.
  template <class... A>
  Error fail(fmt::format_string<A...> f, A&&... a) const {
    return {fmt::format("{}: {}", where_, fmt::format(f, std::forward<A>(a)...))};
  }

 private:
  // The Param a "$name" names, checked against the wanted type.
  Result<const Param*> param(std::initializer_list<ParamType> types) const;

  const Json* json_;
  std::string where_;
  const Params* params_;
};

// JSON text for people: containers on one line where they fit in `width` columns, else one
// item a line, indented by two.
std::string prettyJson(const OrderedJson& json, int width = 100);

// Parses JSON text; a syntax error names the line and column.
Result<Json> parseJson(std::string_view text, const std::string& name);

}  // namespace shadelab
