// A scene file's "animation", parsed once (at load) into plain structs that posing evaluates
// each frame without the JSON and without a way to fail: every value is a number or a Param
// read then ("$name"), and a Param's whole declared range was checked against the field's when
// the file was parsed. Internal to scenefile/.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "base/error.h"
#include "base/params.h"
#include "scene/motion.h"
#include "scene/scene.h"

namespace shadelab::scene_file {

struct Doc;

// A number: a constant, or the Param it names.
struct Number {
  float constant = 0.0f;
  std::string param;  // empty: the constant
  bool integer = false;
  float at(const Params& p) const;
};

// Three numbers, or a vec3 (or color) Param.
struct Vector {
  std::array<Number, 3> xyz;
  std::string param;
  glm::vec3 at(const Params& p) const;
};

// A node's own transform in the file: translate * rotate (degrees) * scale, or its "matrix".
struct Rest {
  bool isMatrix = false;
  std::array<Number, 16> matrix;  // column by column
  Vector translate, degrees, scale;
  glm::mat4 at(const Params& p) const;
};

struct WaveEntry {
  Number offset, amplitude, frequency{.constant = 1.0f}, phase;
  bool cosine = false;
  Wave at(const Params& p) const;
};

struct Keyframe {
  float time = 0.0f;
  Vector translate, degrees, scale;
};

// One entry of the array, each kind with what it reads.
struct Motion {
  enum class Kind { Spin, Orbit, Face, Keyframes, Swing, Wave, LightsOrbit };
  Kind kind = Kind::Spin;
  std::string node, parent;  // the node (its parent's name, "" at the top)
  Rest rest;
  Number timeScale{.constant = 1.0f};
  // spin, orbit: turns about `axis` (through `center`) at `speed` radians per second
  Vector axis, center;
  Number speed{.constant = 1.0f};
  std::vector<size_t> lights;  // LightsOrbit: which lights
  std::string target;          // face
  Vector offset;               // face
  std::vector<Keyframe> keys;  // keyframes: times rising
  bool loop = true;
  std::vector<Vector> swingAxes;  // swing: the axes, turned by the waves in turn
  std::vector<WaveEntry> swingAngles;
  std::array<WaveEntry, 3> waves;  // wave: x, y, z
};

struct Animation {
  std::vector<Motion> motions;
};

// The document's "animation" (none: an empty one), checked whole: names, kinds, values, and the
// ranges of the Params it reads.
Result<Animation> parseAnimation(const Doc& doc, const Params& params);
// Poses the scene at time t: each entry in order (an entry reads what the ones before moved).
void animate(const Animation& animation, Scene& scene, const Params& params, float t);

}  // namespace shadelab::scene_file
