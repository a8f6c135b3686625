// A scene file's "animation" read (scenefile/animation.h): spin, orbit (nodes or lights), a
// node facing another, keyframes, swinging joints and waves, each value checked whole.
#include <map>
#include <span>

#include <glm/geometric.hpp>

#include "builtin/common.h"
#include "scenefile/animation.h"
#include "scenefile/document.h"

namespace shadelab::scene_file {

namespace {

// Values are read with the file's Params; a "$name" one must have all its declared range inside
// the field's, so that no value the Param may take can fail while posing.
struct Reader {
  const Params& params;

  Result<Number> number(const JsonValue& v, float lo, float hi) const {
    auto value = v.number(lo, hi);  // the type, the name, the current value
    if (!value) return value.error();
    auto ref = v.paramReference();
    if (!ref) return Number{.constant = *value};
    const Param* p = params.find(*ref);
    if (!(p->min >= lo && p->max <= hi))
      return v.fail("\"${}\" may be {} to {}, and this value takes {} to {}", *ref, p->min, p->max,
                    lo, hi);
    return Number{.param = *ref, .integer = p->type == ParamType::Int};
  }

  Result<Vector> vector(const JsonValue& v, float lo, float hi) const {
    if (auto ref = v.paramReference()) {
      auto value = v.vec3(lo, hi);
      if (!value) return value.error();
      const Param* p = params.find(*ref);
      if (!(p->min >= lo && p->max <= hi))
        return v.fail("\"${}\" may be {} to {}, and this value takes {} to {}", *ref, p->min,
                      p->max, lo, hi);
      return Vector{.param = *ref};
    }
    if (!v.isArray() || v.size() != 3)
      return v.fail("expected [x, y, z], found {}", v.json().dump());
    Vector out;
    for (size_t i = 0; i < 3; ++i) {
      auto n = number(v.at(i), lo, hi);
      if (!n) return n.error();
      out.xyz[i] = *n;
    }
    return out;
  }

  static Vector constant(glm::vec3 c) {
    return {.xyz = {Number{.constant = c.x}, Number{.constant = c.y}, Number{.constant = c.z}}};
  }

  // A direction: a zero one is an error where it is a constant; from a Param it turns nothing.
  Result<Vector> axis(const JsonValue& v) const {
    auto a = vector(v, -1e6f, 1e6f);
    if (!a) return a.error();
    if (a->param.empty() && !(glm::length(a->at(params)) > 0.0f)) return v.fail("the zero vector");
    return a;
  }

  // "scale": one number or three.
  Result<Vector> scale(const JsonValue& v) const {
    auto ref = v.paramReference();
    const Param* p = ref ? params.find(*ref) : nullptr;
    bool single =
        v.json().is_number() || (p && p->type != ParamType::Vec3 && p->type != ParamType::Color);
    if (!single) return vector(v, -1e6f, 1e6f);
    auto n = number(v, -1e6f, 1e6f);
    if (!n) return n.error();
    return Vector{.xyz = {*n, *n, *n}};
  }

  Result<Rest> rest(const JsonValue& node) const {
    Rest r{.translate = constant(glm::vec3(0.0f)),
           .degrees = constant(glm::vec3(0.0f)),
           .scale = constant(glm::vec3(1.0f))};
    if (node.has("matrix")) {
      JsonValue m = node.at("matrix");
      if (!m.isArray() || m.size() != 16) return m.fail("expected 16 numbers, column by column");
      r.isMatrix = true;
      for (size_t i = 0; i < 16; ++i) {
        auto x = number(m.at(i), -1e6f, 1e6f);
        if (!x) return x.error();
        r.matrix[i] = *x;
      }
      return r;
    }
    for (auto [key, out] : {std::pair{"translate", &r.translate}, std::pair{"rotate", &r.degrees}})
      if (node.has(key)) {
        auto v = vector(node.at(key), -1e6f, 1e6f);
        if (!v) return v.error();
        *out = *v;
      }
    if (node.has("scale")) {
      auto s = scale(node.at("scale"));
      if (!s) return s.error();
      r.scale = *s;
    }
    return r;
  }

  // A wave: {"offset", "amplitude", "frequency", "phase", "cos"}, each optional; with `axis` a
  // swing's, which names its axis too.
  Result<WaveEntry> wave(const JsonValue& v, bool axis = false) const {
    static constexpr const char* kKeys[] = {"offset", "amplitude", "frequency",
                                            "phase",  "cos",       "axis"};
    if (auto r = v.checkObject(std::span(kKeys, axis ? 6 : 5)); !r) return r.error();
    WaveEntry w;
    for (auto [key, out] : {std::pair{"offset", &w.offset}, std::pair{"amplitude", &w.amplitude},
                            std::pair{"frequency", &w.frequency}, std::pair{"phase", &w.phase}})
      if (v.has(key)) {
        auto x = number(v.at(key), -1e6f, 1e6f);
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

  // spin and orbit: {"axis", "speed", "center"}.
  Result<void> turn(const JsonValue& v, Motion& m) const {
    if (auto r = v.checkObject({"axis", "speed", "center"}); !r) return r.error();
    m.axis = constant({0.0f, 1.0f, 0.0f});
    m.center = constant(glm::vec3(0.0f));
    if (v.has("axis")) {
      auto a = axis(v.at("axis"));
      if (!a) return a.error();
      m.axis = *a;
    }
    if (v.has("speed")) {
      auto s = number(v.at("speed"), -1e4f, 1e4f);
      if (!s) return s.error();
      m.speed = *s;
    }
    if (v.has("center")) {
      auto c = vector(v.at("center"), -1e6f, 1e6f);
      if (!c) return c.error();
      m.center = *c;
    }
    return {};
  }

  Result<void> swing(const JsonValue& v, Motion& m) const {
    if (!v.isArray() || v.size() == 0) return v.fail("expected an array of swings");
    for (size_t i = 0; i < v.size(); ++i) {
      JsonValue e = v.at(i);
      auto w = wave(e, true);
      if (!w) return w.error();
      Vector a = constant({0.0f, 1.0f, 0.0f});
      if (e.has("axis")) {
        auto given = axis(e.at("axis"));
        if (!given) return given.error();
        a = *given;
      }
      m.swingAxes.push_back(a);
      m.swingAngles.push_back(*w);
    }
    return {};
  }

  Result<void> waves(const JsonValue& v, Motion& m) const {
    if (auto r = v.checkObject({"x", "y", "z"}); !r) return r.error();
    for (size_t i = 0; i < 3; ++i) {
      const char* key = i == 0 ? "x" : i == 1 ? "y" : "z";
      if (!v.has(key)) continue;
      auto w = wave(v.at(key));
      if (!w) return w.error();
      m.waves[i] = *w;
    }
    return {};
  }

  // A keyframe's translate, rotate and scale, each its own or the node's (not from a "matrix").
  Result<void> keyframes(const JsonValue& v, const JsonValue& node, Motion& m) const {
    if (!v.isArray() || v.size() == 0) return v.fail("expected an array of keyframes");
    for (size_t i = 0; i < v.size(); ++i) {
      JsonValue k = v.at(i);
      if (auto r = k.checkObject({"time", "translate", "rotate", "scale"}); !r) return r.error();
      if (!k.has("time")) return k.fail("a keyframe has a \"time\"");
      if (k.at("time").paramReference()) return k.at("time").fail("a keyframe's time is a number");
      auto time = k.at("time").number(-1e6f, 1e6f);
      if (!time) return time.error();
      if (!m.keys.empty() && !(*time > m.keys.back().time))
        return k.at("time").fail("keyframe times must rise");
      Keyframe key{.time = *time,
                   .translate = constant(glm::vec3(0.0f)),
                   .degrees = constant(glm::vec3(0.0f)),
                   .scale = constant(glm::vec3(1.0f))};
      for (auto [name, out] : {std::pair{"translate", &key.translate},
                               std::pair{"rotate", &key.degrees}, std::pair{"scale", &key.scale}}) {
        bool own = k.has(name);
        if (!own && node.has("matrix"))
          return k.fail("the node has a \"matrix\": each of its keyframes gives \"{}\"", name);
        if (!own && !node.has(name)) continue;
        JsonValue value = own ? k.at(name) : node.at(name);
        auto x = std::string(name) == "scale" ? scale(value) : vector(value, -1e6f, 1e6f);
        if (!x) return x.error();
        *out = *x;
      }
      m.keys.push_back(key);
    }
    return {};
  }

  Result<void> lights(const JsonValue& e, Motion& m) const {
    m.kind = Motion::Kind::LightsOrbit;
    if (!e.has("orbit")) return e.fail("lights only \"orbit\"");
    if (auto r = turn(e.at("orbit"), m); !r) return r;
    size_t count = 0;  // the scene's lights: those the common Params declare
    while (count < size_t(kMaxLights) && params.has(lightKeys(int(count)).pos.name)) ++count;
    JsonValue which = e.at("lights");
    if (which.isString() && which.json().get<std::string>() == "all") {
      for (size_t i = 0; i < count; ++i) m.lights.push_back(i);
      return {};
    }
    auto i = which.integer(0, kMaxLights - 1);
    if (!i) return i.error();
    if (size_t(*i) >= count) return which.fail("the scene has {} lights", count);
    if (which.paramReference()) return which.fail("a light is named by its number");
    m.lights.push_back(size_t(*i));
    return {};
  }
};

// The file's nodes by name, each with its parent's name ("" at the top).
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

// The entry's kind of motion and what it takes, read into m (its node's rest pose read).
Result<void> motionKind(const JsonValue& e, const Reader& read,
                        const std::map<std::string, Located>& nodes, const JsonValue& node,
                        Motion& m) {
  if (e.has("spin") || e.has("orbit")) {
    m.kind = e.has("spin") ? Motion::Kind::Spin : Motion::Kind::Orbit;
    return read.turn(e.at(e.has("spin") ? "spin" : "orbit"), m);
  } else if (e.has("face")) {
    m.kind = Motion::Kind::Face;
    auto target = e.at("face").string();
    if (!target) return target.error();
    if (!nodes.count(*target))
      return e.at("face").fail("no node named \"{}\" to face", printable(*target));
    m.target = *target;
    m.offset = Reader::constant(glm::vec3(0.0f));
    if (e.has("offset")) {
      auto o = read.vector(e.at("offset"), -1e6f, 1e6f);
      if (!o) return o.error();
      m.offset = *o;
    }
  } else if (e.has("swing")) {
    m.kind = Motion::Kind::Swing;
    return read.swing(e.at("swing"), m);
  } else if (e.has("wave")) {
    m.kind = Motion::Kind::Wave;
    return read.waves(e.at("wave"), m);
  } else {
    m.kind = Motion::Kind::Keyframes;
    if (e.has("loop")) {
      auto l = e.at("loop").boolean();
      if (!l) return l.error();
      m.loop = *l;
    }
    return read.keyframes(e.at("keyframes"), node, m);
  }
  return {};
}

Result<Motion> motion(const JsonValue& e, const Reader& read,
                      const std::map<std::string, Located>& nodes) {
  if (auto r = e.checkObject({"node", "lights", "spin", "orbit", "face", "offset", "keyframes",
                              "loop", "swing", "wave", "time_scale"});
      !r)
    return r.error();
  int kinds = int(e.has("spin")) + int(e.has("orbit")) + int(e.has("face")) +
              int(e.has("keyframes")) + int(e.has("swing")) + int(e.has("wave"));
  if (kinds != 1)
    return e.fail(
        "an entry is one of \"spin\", \"orbit\", \"face\", \"keyframes\", \"swing\", \"wave\"");
  if (e.has("offset") && !e.has("face")) return e.fail("only \"face\" takes an \"offset\"");
  if (e.has("loop") && !e.has("keyframes")) return e.fail("only \"keyframes\" take a \"loop\"");
  Motion m;
  if (e.has("time_scale")) {
    auto k = read.number(e.at("time_scale"), -1e4f, 1e4f);
    if (!k) return k.error();
    m.timeScale = *k;
  }
  if (e.has("lights")) {
    if (auto r = read.lights(e, m); !r) return r.error();
    return m;
  }
  if (!e.has("node")) return e.fail("an entry names its \"node\" (or \"lights\")");
  auto name = e.at("node").string();
  if (!name) return name.error();
  auto it = nodes.find(*name);
  if (it == nodes.end()) return e.at("node").fail("no node named \"{}\"", printable(*name));
  m.node = *name;
  m.parent = it->second.parent;
  JsonValue node(*it->second.json, e.where(), &read.params);
  auto rest = read.rest(node);
  if (!rest) return rest.error();
  m.rest = *rest;
  if (auto r = motionKind(e, read, nodes, node, m); !r) return r.error();
  return m;
}

}  // namespace

Result<Animation> parseAnimation(const Doc& doc, const Params& params) {
  Animation out;
  JsonValue root(doc.json, doc.path, &params);
  if (!root.has("animation")) return out;
  JsonValue list = root.at("animation");
  if (!list.isArray()) return list.fail("expected an array of animation entries");
  std::map<std::string, Located> nodes;
  if (doc.json.contains("nodes")) locate(doc.json["nodes"], "", nodes);
  Reader read{params};
  for (size_t i = 0; i < list.size(); ++i) {
    auto m = motion(list.at(i), read, nodes);
    if (!m) return m.error();
    out.motions.push_back(std::move(*m));
  }
  return out;
}

}  // namespace shadelab::scene_file
