// A scene file's animation posed (scenefile/animation.h): each entry sets its node from the
// node's own transform in the file, so a pose is a function of (params, t) only. The motions are
// scene/motion.h's, which the built-in scenes move by too.
#include "scenefile/animation.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "scene/transform.h"
#include "scenefile/document.h"

namespace shadelab::scene_file {

float Number::at(const Params& p) const {
  if (param.empty()) return constant;
  return integer ? float(p.getInt(param)) : p.getFloat(param);
}

glm::vec3 Vector::at(const Params& p) const {
  if (!param.empty()) return p.getVec3(param);
  return {xyz[0].at(p), xyz[1].at(p), xyz[2].at(p)};
}

glm::mat4 Rest::at(const Params& p) const {
  if (!isMatrix) return composeTransform(translate.at(p), degrees.at(p), scale.at(p));
  glm::mat4 m;
  for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = matrix[size_t(i)].at(p);
  return m;
}

Wave WaveEntry::at(const Params& p) const {
  return {.offset = offset.at(p),
          .amplitude = amplitude.at(p),
          .frequency = frequency.at(p),
          .phase = phase.at(p),
          .cosine = cosine};
}

namespace {

// A rotation about `axis`, or none where a Param made the axis zero.
glm::mat4 turnAbout(float radians, glm::vec3 axis) {
  if (!(glm::length(axis) > 0.0f)) return glm::mat4(1.0f);
  return rotate(radians, glm::normalize(axis));
}

glm::mat4 about(const Motion& m, const Params& p, float t) {
  glm::vec3 center = m.center.at(p);
  return translate(center) * turnAbout(m.speed.at(p) * t, m.axis.at(p)) * translate(-center);
}

glm::mat4 keyframed(const Motion& m, const Params& p, float t) {
  float first = m.keys.front().time, last = m.keys.back().time;
  if (m.loop && last > first)
    t = first + std::fmod(std::fmod(t - first, last - first) + (last - first), last - first);
  t = std::clamp(t, first, last);
  size_t i = 0;
  while (i + 1 < m.keys.size() && m.keys[i + 1].time < t) ++i;
  const Keyframe& a = m.keys[i];
  const Keyframe& b = m.keys[std::min(i + 1, m.keys.size() - 1)];
  float f = b.time > a.time ? (t - a.time) / (b.time - a.time) : 0.0f;
  return composeTransform(glm::mix(a.translate.at(p), b.translate.at(p), f),
                          glm::mix(a.degrees.at(p), b.degrees.at(p), f),
                          glm::mix(a.scale.at(p), b.scale.at(p), f));
}

// The node turned so that its +z points at the target's origin, in its parent's space.
glm::mat4 faced(const Motion& m, const Scene& scene, const Params& p, const glm::mat4& rest) {
  glm::mat4 targetWorld(1.0f), parentWorld(1.0f);
  worldTransform(scene.root, m.target, targetWorld);
  if (!m.parent.empty()) worldTransform(scene.root, m.parent, parentWorld);
  return faceTransform(rest, glm::vec3(glm::inverse(parentWorld) * targetWorld[3]), m.offset.at(p));
}

glm::mat4 swung(const Motion& m, const Params& p, const glm::mat4& rest, float t) {
  std::vector<Swing> swings;
  for (size_t i = 0; i < m.swingAxes.size(); ++i) {
    glm::vec3 axis = m.swingAxes[i].at(p);
    if (!(glm::length(axis) > 0.0f)) continue;  // a Param made it zero: no turn
    swings.push_back({.axis = glm::normalize(axis), .angle = m.swingAngles[i].at(p)});
  }
  return swingTransform(rest, swings, t);
}

}  // namespace

void animate(const Animation& animation, Scene& scene, const Params& p, float time) {
  for (const Motion& m : animation.motions) {
    float t = time * m.timeScale.at(p);
    if (m.kind == Motion::Kind::LightsOrbit) {
      glm::mat4 r = about(m, p, t);
      for (size_t i : m.lights) {  // an orbit about a point turns a light's direction too
        if (i >= scene.lights.size()) continue;
        scene.lights[i].position = glm::vec3(r * glm::vec4(scene.lights[i].position, 1.0f));
        scene.lights[i].direction = glm::mat3(r) * scene.lights[i].direction;
      }
      continue;
    }
    Node* node = findNode(scene.root, m.node);
    if (!node) continue;  // the file names it: the built scene has it
    glm::mat4 rest = m.rest.at(p);
    switch (m.kind) {
      case Motion::Kind::Spin:
        node->local = rest * turnAbout(m.speed.at(p) * t, m.axis.at(p));
        break;
      case Motion::Kind::Orbit:
        node->local = about(m, p, t) * rest;
        break;
      case Motion::Kind::Face:
        node->local = faced(m, scene, p, rest);
        break;
      case Motion::Kind::Keyframes:
        node->local = keyframed(m, p, t);
        break;
      case Motion::Kind::Swing:
        node->local = swung(m, p, rest, t);
        break;
      case Motion::Kind::Wave: {
        std::array<Wave, 3> w = {m.waves[0].at(p), m.waves[1].at(p), m.waves[2].at(p)};
        node->local = waveTransform(rest, w, t);
        break;
      }
      case Motion::Kind::LightsOrbit:
        break;
    }
  }
}

}  // namespace shadelab::scene_file
