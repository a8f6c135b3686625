// System values by name (scene/system_values.h).
#include "scene/system_values.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <fmt/format.h>
#include <glm/common.hpp>

#include "base/number.h"
#include "base/text.h"

namespace shadelab {

namespace {

// The shape a system value has; a uniform of a related shape takes it too (see fits()).
using Shape = FeedShape;

struct SystemName {
  const char* name;
  SystemValue value;
  Shape shape;
};

const SystemName kSystem[] = {
    {"transform", SystemValue::Transform, Shape::Mat4},
    {"toWorld", SystemValue::ToWorld, Shape::Mat4},
    {"model", SystemValue::ToWorld, Shape::Mat4},
    {"normalToWorld", SystemValue::NormalToWorld, Shape::Mat3},
    {"view", SystemValue::View, Shape::Mat4},
    {"projection", SystemValue::Projection, Shape::Mat4},
    {"viewProjection", SystemValue::ViewProjection, Shape::Mat4},
    {"modelView", SystemValue::ModelView, Shape::Mat4},
    {"normalMatrix", SystemValue::NormalMatrix, Shape::Mat3},
    {"camera.eye", SystemValue::CameraEye, Shape::Vec3},
    {"camera.target", SystemValue::CameraTarget, Shape::Vec3},
    {"camera.direction", SystemValue::CameraDirection, Shape::Vec3},
    {"camera.distance", SystemValue::CameraDistance, Shape::Float},
    {"camera.near", SystemValue::CameraNear, Shape::Float},
    {"camera.far", SystemValue::CameraFar, Shape::Float},
    {"lights.count", SystemValue::LightsCount, Shape::Int},
    {"ambient", SystemValue::Ambient, Shape::Vec3},
    {"exposure", SystemValue::Exposure, Shape::Float},
    {"time", SystemValue::Time, Shape::Float},
    {"timeDelta", SystemValue::TimeDelta, Shape::Float},
    {"frame", SystemValue::Frame, Shape::Int},
    {"resolution", SystemValue::Resolution, Shape::Vec2},
    {"mouse", SystemValue::Mouse, Shape::Vec4},
    {"date", SystemValue::Date, Shape::Vec4},
    {"material.color", SystemValue::MaterialColor, Shape::Vec3},
    {"material.specular", SystemValue::MaterialSpecular, Shape::Vec3},
    {"material.shininess", SystemValue::MaterialShininess, Shape::Float},
    {"texture", SystemValue::Texture, Shape::Sampler},
    {"normal_map", SystemValue::NormalMap, Shape::Sampler},
    {"emissive_map", SystemValue::EmissiveMap, Shape::Sampler},
    {"white", SystemValue::WhiteTexture, Shape::Sampler},
    {"environment", SystemValue::Environment, Shape::SamplerCube},
    {"frameRate", SystemValue::FrameRate, Shape::Float},
    {"sampleRate", SystemValue::SampleRate, Shape::Float},
    {"mouse.uv", SystemValue::MouseUv, Shape::Vec2},
    {"surfaceSize", SystemValue::SurfaceSize, Shape::Vec2},
    {"keyboard", SystemValue::Keyboard, Shape::Sampler},
    {"channel0", SystemValue::Channel, Shape::Sampler},
    {"channel1", SystemValue::Channel, Shape::Sampler},
    {"channel2", SystemValue::Channel, Shape::Sampler},
    {"channel3", SystemValue::Channel, Shape::Sampler},
    {"channels[].resolution", SystemValue::ChannelResolution, Shape::Vec3},
    {"channel0.resolution", SystemValue::ChannelResolution, Shape::Vec3},
    {"channel1.resolution", SystemValue::ChannelResolution, Shape::Vec3},
    {"channel2.resolution", SystemValue::ChannelResolution, Shape::Vec3},
    {"channel3.resolution", SystemValue::ChannelResolution, Shape::Vec3},
};

// A light's members: "lights[].x", "lightN.x".
const SystemName kLightMembers[] = {
    {"position", SystemValue::LightPosition, Shape::Vec3},
    {"color", SystemValue::LightColor, Shape::Vec3},
    {"specular", SystemValue::LightSpecular, Shape::Vec3},
    {"direction", SystemValue::LightDirection, Shape::Vec3},
    {"type", SystemValue::LightType, Shape::Int},
    {"angle", SystemValue::LightAngle, Shape::Float},
    {"cos_inner", SystemValue::LightCosInner, Shape::Float},
    {"shadowMap", SystemValue::LightShadowMap, Shape::Sampler},
    {"lightSpace", SystemValue::LightSpace, Shape::Mat4},
    {"cos_outer", SystemValue::LightCosOuter, Shape::Float},
};

}  // namespace

FeedShape feedShape(const Feed& f) {
  if (f.value == SystemValue::Param || f.value == SystemValue::Constant) return Shape::Float;
  for (const SystemName& s : kLightMembers)
    if (s.value == f.value) return s.shape;
  for (const SystemName& s : kSystem)
    if (s.value == f.value) return s.shape;
  return Shape::Float;
}

const char* feedShapeName(FeedShape s) {
  const char* names[] = {"mat4",  "mat3", "vec3",      "vec4",       "vec2",
                         "float", "int",  "sampler2D", "samplerCube"};
  return names[int(s)];
}

namespace {

// The nearest of `names` to `name`, if near enough to be a slip.
}  // namespace

std::string nearestName(const std::string& name, const std::vector<std::string>& names) {
  std::string best;
  size_t bestDistance = std::max<size_t>(2, name.size() / 3) + 1;
  auto lower = [](std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
  };
  bool member = name.find_first_of(".[") != std::string::npos;
  for (const std::string& n : names) {
    // A plain uniform is not mended by a struct's member, nor a member by a plain name.
    if (n == name || (n.find_first_of(".[") != std::string::npos) != member) continue;
    size_t d = editDistance(name, n, /*ignoreCase=*/true);
    // One a longer form of the other ("lightPosition", "lightPos") is as near as a slip.
    std::string a = lower(name), b = lower(n);
    if (std::min(a.size(), b.size()) >= 4 && (a.starts_with(b) || b.starts_with(a)))
      d = std::min<size_t>(d, 1);
    if (d < bestDistance) bestDistance = d, best = n;
  }
  return best;
}

const std::vector<std::string>& systemValueNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const SystemName& s : kSystem) n.push_back(s.name);
    for (const SystemName& m : kLightMembers) {
      n.push_back(std::string("lights[].") + m.name);
      n.push_back(std::string("light0.") + m.name);
    }
    return n;
  }();
  return names;
}

Result<Feed> parseFeed(std::string_view text) {
  Feed f{.text = std::string(text)};
  std::string t(text);
  if (t.starts_with("$")) {
    f.value = SystemValue::Param;
    f.param = t.substr(1);
    return f;
  }
  if (float number = 0.0f; parseFloatExact(t, number)) {
    f.constant = number;
    return f;
  }
  for (const SystemName& s : kSystem)
    if (t == s.name) {
      f.value = s.value;
      if (f.value == SystemValue::Channel) f.light = t.back() - '0';  // which channel
      if (f.value == SystemValue::ChannelResolution) {
        f.eachLight = t.starts_with("channels[]");  // per element, or one channel's
        if (!f.eachLight) f.light = t[7] - '0';
      }
      return f;
    }
  std::string member;
  if (t.starts_with("lights[].")) {
    f.eachLight = true;
    member = t.substr(9);
  } else if (t.starts_with("light") && t.size() > 6 && std::isdigit(t[5])) {
    size_t dot = t.find('.');
    if (dot != std::string::npos) {
      f.light = std::atoi(t.c_str() + 5);
      member = t.substr(dot + 1);
    }
  }
  for (const SystemName& m : kLightMembers)
    if (!member.empty() && member == m.name && (f.eachLight || f.light >= 0)) {
      f.value = m.value;
      // Plain shadow maps are light 0's to 3's (raster/pass_shadows.h: kPlainShadowMaps).
      bool plain = f.value == SystemValue::LightShadowMap || f.value == SystemValue::LightSpace;
      if (plain && f.light >= 4)
        return makeError("'{}': the lab gives plain shadow maps to lights 0 to 3", t);
      return f;
    }
  std::string near = nearestName(t, systemValueNames());
  return makeError("'{}' is not a system value{}", t,
                   near.empty() ? "" : fmt::format(": did you mean {}?", near));
}

glm::vec4 nextShadertoyMouse(glm::vec4 last, bool wasDown, bool down, glm::vec2 position) {
  glm::vec2 at(std::abs(last.z), std::abs(last.w));  // where it last went down
  if (!down) return {last.x, last.y, -at.x, -at.y};
  if (!wasDown) return {position, position};  // the click frame: w positive
  return {position, at.x, -at.y};
}

glm::vec2 mousePixel(glm::vec2 cursor, glm::vec2 window, glm::vec2 picture) {
  glm::vec2 at = cursor * picture / glm::max(window, glm::vec2(1.0f));
  return glm::floor(glm::vec2(at.x, picture.y - at.y));
}

glm::vec4 shadertoyDate(std::time_t t, float fraction) {
  std::tm local{};
#if defined(_WIN32)
  localtime_s(&local, &t);
#else
  localtime_r(&t, &local);
#endif
  float seconds = float(local.tm_hour * 3600 + local.tm_min * 60 + local.tm_sec) + fraction;
  return {float(local.tm_year + 1900), float(local.tm_mon), float(local.tm_mday), seconds};
}

}  // namespace shadelab
