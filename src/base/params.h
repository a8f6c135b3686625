// Params: named, typed, ranged tweakables with a description, set by `--set k=v` or a GUI widget.
#pragma once

#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <glm/vec3.hpp>

#include "base/error.h"

namespace shadelab {

enum class ParamType { Bool, Int, Float, Vec3, Color, Choice, Path };

using ParamValue = std::variant<bool, int, float, glm::vec3, std::string>;

struct Param {
  std::string name;  // dotted, lower case: "exposure", "light0.pos", "camera.fov"
  ParamType type = ParamType::Float;
  std::string description;
  ParamValue value;
  ParamValue defaultValue;
  float min = 0.0f;  // Int, Float, Vec3 and Color: every component within [min, max]
  float max = 0.0f;
  std::vector<std::string> choices;  // Choice only; value is one of them
};

// A Param's name with the type of its value, so that a scene declares and reads it through one
// constant and spells the name once: `const FloatKey kSpin{"spin"}`, then `p.addFloat(kSpin, ...)`
// and `p.get(kSpin)`. T: bool, int, float, glm::vec3 (Vec3 and Color), std::string (Choice, Path).
template <class T>
struct ParamKey {
  std::string name;
};
using BoolKey = ParamKey<bool>;
using IntKey = ParamKey<int>;
using FloatKey = ParamKey<float>;
using Vec3Key = ParamKey<glm::vec3>;
using StringKey = ParamKey<std::string>;

// An ordered set of Params. Declaring the same name twice, or reading a name with the wrong type,
// is a programmer error (assert); a bad value from the user is an Error.
class Params {
 public:
  void addBool(std::string name, bool value, std::string description);
  void addInt(std::string name, int value, int min, int max, std::string description);
  void addFloat(std::string name, float value, float min, float max, std::string description);
  void addVec3(std::string name, glm::vec3 value, float min, float max, std::string description);
  void addColor(std::string name, glm::vec3 value, float max, std::string description);
  void addChoice(std::string name, std::string value, std::vector<std::string> choices,
                 std::string description);
  // A file path; "" means "use the built-in asset".
  void addPath(std::string name, std::string description);

  // The same, by typed key.
  void addBool(const BoolKey& k, bool value, std::string description) {
    addBool(k.name, value, std::move(description));
  }
  void addInt(const IntKey& k, int value, int min, int max, std::string description) {
    addInt(k.name, value, min, max, std::move(description));
  }
  void addFloat(const FloatKey& k, float value, float min, float max, std::string description) {
    addFloat(k.name, value, min, max, std::move(description));
  }
  void addVec3(const Vec3Key& k, glm::vec3 value, float min, float max, std::string description) {
    addVec3(k.name, value, min, max, std::move(description));
  }
  void addColor(const Vec3Key& k, glm::vec3 value, float max, std::string description) {
    addColor(k.name, value, max, std::move(description));
  }
  void addChoice(const StringKey& k, std::string value, std::vector<std::string> choices,
                 std::string description) {
    addChoice(k.name, std::move(value), std::move(choices), std::move(description));
  }
  void addPath(const StringKey& k, std::string description) {
    addPath(k.name, std::move(description));
  }

  // Parses `text` for the named param and range-checks it; nothing changes on error.
  Result<void> set(std::string_view name, std::string_view text);
  // "name=value", as given to --set.
  Result<void> assign(std::string_view assignment);
  // Sets a typed value, range-checked (for GUIs and tests).
  Result<void> setValue(std::string_view name, ParamValue value);

  bool has(std::string_view name) const { return find(name) != nullptr; }
  bool getBool(std::string_view name) const;
  int getInt(std::string_view name) const;
  float getFloat(std::string_view name) const;
  glm::vec3 getVec3(std::string_view name) const;             // Vec3 or Color
  const std::string& getString(std::string_view name) const;  // Choice or Path
  bool get(const BoolKey& k) const { return getBool(k.name); }
  int get(const IntKey& k) const { return getInt(k.name); }
  float get(const FloatKey& k) const { return getFloat(k.name); }
  glm::vec3 get(const Vec3Key& k) const { return getVec3(k.name); }
  const std::string& get(const StringKey& k) const { return getString(k.name); }
  template <class T>
  bool has(const ParamKey<T>& k) const {
    return has(k.name);
  }

  const std::vector<Param>& list() const { return params_; }
  const Param* find(std::string_view name) const;

 private:
  Param& add(Param param);
  const Param& get(std::string_view name, ParamType type) const;
  std::vector<Param> params_;
};

const char* paramTypeName(ParamType type);
std::string formatParamValue(const Param& param, const ParamValue& value);

}  // namespace shadelab
