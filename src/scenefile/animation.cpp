// A scene file's "animation": spin, orbit (nodes or lights), a node facing another, keyframes,
// swinging joints and waves (scene/motion.h, which the built-in scenes move by too).
// Each entry sets its node from the node's own transform in the file, so a pose is a function of
// (params, t) only.
#include <algorithm>
#include <cmath>
#include <functional>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/motion.h"
#include "scene/transform.h"
#include "scenefile/document.h"

namespace shadelab::scene_file {

namespace {

// The file's node named `name` and its parent's name ("" at the top).
struct Located {
  const Json* json = nullptr;
  std::string parent;
};

void locate(const Json& nodes, const std::string& parent, std::map<std::string, Located>& out) {
  if (!nodes.is_array()) return;
  for (const Json& n : nodes) {
    if (!n.is_object() || !n.contains("name") || !n["name"].is_string()) continue;
    std::string name = n["name"].get<std::string>();
    out[name] = {&n, parent};
    if (n.contains("children")) locate(n["children"], name, out);
  }
}

struct Spin {
  glm::vec3 axis{0, 1, 0}, center{0.0f};
  float speed = 1.0f;
};

Result<Spin> spin(const JsonValue& v) {
  if (auto r = v.checkObject({"axis", "speed", "center"}); !r) return r.error();
  Spin s;
  if (v.has("axis")) {
    auto a = v.at("axis").vec3(-1e6f, 1e6f);
    if (!a) return a.error();
    if (!(glm::length(*a) > 0.0f)) return v.at("axis").fail("the zero vector");
    s.axis = glm::normalize(*a);
  }
  if (v.has("speed")) {
    auto sp = v.at("speed").number(-1e4f, 1e4f);
    if (!sp) return sp.error();
    s.speed = *sp;
  }
  if (v.has("center")) {
    auto c = v.at("center").vec3(-1e6f, 1e6f);
    if (!c) return c.error();
    s.center = *c;
  }
  return s;
}

struct Pose {
  glm::vec3 t{0.0f}, r{0.0f}, s{1.0f};
};

Result<Pose> keyPose(const JsonValue& k, const Json& node) {
  Pose p;
  for (auto [key, out, fallback] :
       {std::tuple{"translate", &p.t, glm::vec3(0.0f)}, std::tuple{"rotate", &p.r, glm::vec3(0.0f)},
        std::tuple{"scale", &p.s, glm::vec3(1.0f)}}) {
    bool own = k.has(key);
    if (!own && node.contains("matrix"))
      return k.fail("the node has a \"matrix\": each of its keyframes gives \"{}\"", key);
    if (!own && !node.contains(key)) {
      *out = fallback;
      continue;
    }
    JsonValue v = own ? k.at(key) : JsonValue(node[key], k.where() + "." + key, nullptr);
    if (std::string(key) == "scale" && v.json().is_number()) {
      auto f = v.number(-1e6f, 1e6f);
      if (!f) return f.error();
      *out = glm::vec3(*f);
      continue;
    }
    auto x = v.vec3(-1e6f, 1e6f);
    if (!x) return x.error();
    *out = *x;
  }
  return p;
}

Result<glm::mat4> keyframes(const JsonValue& v, const Json& node, bool loop, float t) {
  if (!v.isArray() || v.size() == 0) return v.fail("expected an array of keyframes");
  std::vector<std::pair<float, Pose>> keys;
  for (size_t i = 0; i < v.size(); ++i) {
    JsonValue k = v.at(i);
    if (auto r = k.checkObject({"time", "translate", "rotate", "scale"}); !r) return r.error();
    if (!k.has("time")) return k.fail("a keyframe has a \"time\"");
    auto time = k.at("time").number(-1e6f, 1e6f);
    if (!time) return time.error();
    if (!keys.empty() && !(*time > keys.back().first))
      return k.at("time").fail("keyframe times must rise");
    auto pose = keyPose(k, node);
    if (!pose) return pose.error();
    keys.push_back({*time, *pose});
  }
  float first = keys.front().first, last = keys.back().first;
  if (loop && last > first)
    t = first + std::fmod(std::fmod(t - first, last - first) + (last - first), last - first);
  t = std::clamp(t, first, last);
  size_t i = 0;
  while (i + 1 < keys.size() && keys[i + 1].first < t) ++i;
  const auto& [t0, a] = keys[i];
  const auto& [t1, b] = keys[std::min(i + 1, keys.size() - 1)];
  float f = t1 > t0 ? (t - t0) / (t1 - t0) : 0.0f;
  Pose p{glm::mix(a.t, b.t, f), glm::mix(a.r, b.r, f), glm::mix(a.s, b.s, f)};
  return composeTransform(p.t, p.r, p.s);
}

// A wave: {"offset", "amplitude", "frequency", "phase", "cos"}, each optional;
// `axis`: a swing's, which also names its axis.
Result<Wave> wave(const JsonValue& v, bool axis = false) {
  static constexpr const char* kKeys[] = {"offset", "amplitude", "frequency",
                                          "phase",  "cos",       "axis"};
  if (auto r = v.checkObject(std::span(kKeys, axis ? 6 : 5)); !r) return r.error();
  Wave w;
  for (auto [key, out] : {std::pair{"offset", &w.offset}, std::pair{"amplitude", &w.amplitude},
                          std::pair{"frequency", &w.frequency}, std::pair{"phase", &w.phase}})
    if (v.has(key)) {
      auto x = v.at(key).number(-1e6f, 1e6f);
      if (!x) return x.error();
      *out = *x;
    }
  if (v.has("cos")) {
    auto c = v.at("cos").boolean();
    if (!c) return c.error();
    w.cosine = *c;
  }
  return w;
}

// "swing": an array of {"axis", and a wave's keys}: the joint turned about each axis in turn.
Result<std::vector<Swing>> swings(const JsonValue& v) {
  if (!v.isArray() || v.size() == 0) return v.fail("expected an array of swings");
  std::vector<Swing> out;
  for (size_t i = 0; i < v.size(); ++i) {
    JsonValue e = v.at(i);
    auto w = wave(e, true);
    if (!w) return w.error();
    Swing s{.angle = *w};
    if (e.has("axis")) {
      auto a = e.at("axis").vec3(-1e6f, 1e6f);
      if (!a) return a.error();
      if (!(glm::length(*a) > 0.0f)) return e.at("axis").fail("the zero vector");
      s.axis = glm::normalize(*a);
    }
    out.push_back(s);
  }
  return out;
}

// "wave": {"x", "y", "z"}, each a wave (missing: 0), the translation at t.
Result<std::array<Wave, 3>> waves(const JsonValue& v) {
  if (auto r = v.checkObject({"x", "y", "z"}); !r) return r.error();
  std::array<Wave, 3> out;
  for (int i = 0; i < 3; ++i) {
    const char* key = i == 0 ? "x" : i == 1 ? "y" : "z";
    if (!v.has(key)) continue;
    auto w = wave(v.at(key));
    if (!w) return w.error();
    out[size_t(i)] = *w;
  }
  return out;
}

glm::mat4 about(const Spin& s, float t) {
  return translate(s.center) * rotate(s.speed * t, s.axis) * translate(-s.center);
}

// The node turned so that its +z points at `target`'s origin, in its parent's space, then
// moved by the entry's "offset" along its turned axes.
Result<void> face(const JsonValue& e, Scene& scene, Node& node, const Located& where,
                  const glm::mat4& rest) {
  JsonValue v = e.at("face");
  auto target = v.string();
  if (!target) return target.error();
  glm::vec3 offset(0.0f);
  if (e.has("offset")) {
    auto o = e.at("offset").vec3(-1e6f, 1e6f);
    if (!o) return o.error();
    offset = *o;
  }
  glm::mat4 targetWorld, parentWorld(1.0f);
  if (!worldTransform(scene.root, *target, targetWorld))
    return v.fail("no node named \"{}\" to face", printable(*target));
  if (!where.parent.empty()) worldTransform(scene.root, where.parent, parentWorld);
  node.local = faceTransform(rest, glm::vec3(glm::inverse(parentWorld) * targetWorld[3]), offset);
  return {};
}

Result<void> lightsOrbit(const JsonValue& e, Scene& scene, float t) {
  auto s = spin(e.at("orbit"));
  if (!s) return s.error();
  JsonValue which = e.at("lights");
  std::vector<size_t> chosen;
  if (which.isString() && which.json().get<std::string>() == "all") {
    for (size_t i = 0; i < scene.lights.size(); ++i) chosen.push_back(i);
  } else {
    auto i = which.integer(0, kMaxLights - 1);
    if (!i) return i.error();
    if (size_t(*i) >= scene.lights.size())
      return which.fail("the scene has {} lights", scene.lights.size());
    chosen.push_back(size_t(*i));
  }
  glm::mat4 m = about(*s, t);
  for (size_t i : chosen) {  // an orbit about a point turns a light's direction too
    scene.lights[i].position = glm::vec3(m * glm::vec4(scene.lights[i].position, 1.0f));
    scene.lights[i].direction = glm::mat3(m) * scene.lights[i].direction;
  }
  return {};
}

}  // namespace

Result<void> animate(const Doc& doc, Scene& scene, const Params& params, float time) {
  JsonValue root(doc.json, doc.path, &params);
  if (!root.has("animation")) return {};
  JsonValue list = root.at("animation");
  if (!list.isArray()) return list.fail("expected an array of animation entries");
  std::map<std::string, Located> nodes;
  if (doc.json.contains("nodes")) locate(doc.json["nodes"], "", nodes);
  for (size_t i = 0; i < list.size(); ++i) {
    JsonValue e = list.at(i);
    if (auto r = e.checkObject({"node", "lights", "spin", "orbit", "face", "offset", "keyframes",
                                "loop", "swing", "wave", "time_scale"});
        !r)
      return r;
    int kinds = int(e.has("spin")) + int(e.has("orbit")) + int(e.has("face")) +
                int(e.has("keyframes")) + int(e.has("swing")) + int(e.has("wave"));
    if (kinds != 1)
      return e.fail(
          "an entry is one of \"spin\", \"orbit\", \"face\", \"keyframes\", \"swing\", "
          "\"wave\"");
    if (e.has("offset") && !e.has("face")) return e.fail("only \"face\" takes an \"offset\"");
    float t = time;  // the entry's own clock: time times its "time_scale"
    if (e.has("time_scale")) {
      auto k = e.at("time_scale").number(-1e4f, 1e4f);
      if (!k) return k.error();
      t = time * *k;
    }
    if (e.has("lights")) {
      if (!e.has("orbit")) return e.fail("lights only \"orbit\"");
      if (auto r = lightsOrbit(e, scene, t); !r) return r;
      continue;
    }
    if (!e.has("node")) return e.fail("an entry names its \"node\" (or \"lights\")");
    auto name = e.at("node").string();
    if (!name) return name.error();
    Node* node = findNode(scene.root, *name);
    auto it = nodes.find(*name);
    if (!node || it == nodes.end())
      return e.at("node").fail("no node named \"{}\"", printable(*name));
    auto rest = nodeTransform(JsonValue(*it->second.json, e.where(), &params));
    if (!rest) return rest.error();
    if (e.has("spin")) {
      auto s = spin(e.at("spin"));
      if (!s) return s.error();
      node->local = *rest * rotate(s->speed * t, s->axis);
    } else if (e.has("orbit")) {
      auto s = spin(e.at("orbit"));
      if (!s) return s.error();
      node->local = about(*s, t) * *rest;
    } else if (e.has("face")) {
      if (auto r = face(e, scene, *node, it->second, *rest); !r) return r;
    } else if (e.has("swing")) {
      auto s = swings(e.at("swing"));
      if (!s) return s.error();
      node->local = swingTransform(*rest, *s, t);
    } else if (e.has("wave")) {
      auto w = waves(e.at("wave"));
      if (!w) return w.error();
      node->local = waveTransform(*rest, *w, t);
    } else {
      bool loop = true;
      if (e.has("loop")) {
        auto l = e.at("loop").boolean();
        if (!l) return l.error();
        loop = *l;
      }
      auto m = keyframes(e.at("keyframes"), *it->second.json, loop, t);
      if (!m) return m.error();
      node->local = *m;
    }
  }
  return {};
}

}  // namespace shadelab::scene_file
