// The feeds' values per draw (raster/feeds.h applyFeeds): each system value from the draw's
// matrices, the scene's camera, lights and frame inputs, the material, or a constant.
#include <algorithm>
#include <cmath>
#include <optional>

#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

#include "raster/feeds.h"
#include "raster/pass_shadows.h"

namespace shadelab {

namespace {

struct Value {
  glm::mat4 m{1.0f};
  glm::vec4 v{0.0f};
  bool matrix = false;
  bool integer = false;
};

Value vec(glm::vec3 v, float w) {
  return {.v = glm::vec4(v, w)};
}

Value number(float x, bool integer = false) {
  return Value{.v = glm::vec4(x), .integer = integer};
}

Value matrix(const glm::mat4& m) {
  return {.m = m, .matrix = true};
}

std::optional<Value> matrixValue(SystemValue value, const FeedContext& c) {
  glm::mat4 modelView = c.view * c.world;
  switch (value) {
    case SystemValue::Transform:
      return matrix(c.projection * modelView);
    case SystemValue::ToWorld:
      return matrix(c.world);
    case SystemValue::NormalToWorld:
      return matrix(glm::mat4(glm::transpose(glm::inverse(glm::mat3(c.world)))));
    case SystemValue::View:
      return matrix(c.view);
    case SystemValue::Projection:
      return matrix(c.projection);
    case SystemValue::ViewProjection:
      return matrix(c.projection * c.view);
    case SystemValue::ModelView:
      return matrix(modelView);
    case SystemValue::NormalMatrix:
      return matrix(glm::mat4(glm::transpose(glm::inverse(glm::mat3(modelView)))));
    default:
      return std::nullopt;
  }
}

std::optional<Value> cameraValue(SystemValue value, const Camera& camera) {
  switch (value) {
    case SystemValue::CameraEye:
      return vec(camera.eye, 1.0f);
    case SystemValue::CameraTarget:
      return vec(camera.target, 1.0f);
    case SystemValue::CameraDirection:
      return vec(glm::normalize(camera.target - camera.eye), 0.0f);
    case SystemValue::CameraDistance:
      return number(glm::length(camera.target - camera.eye));
    case SystemValue::CameraNear:
      return number(camera.near);
    case SystemValue::CameraFar:
      return number(camera.far);
    default:
      return std::nullopt;
  }
}

// A light's value: the feed's light, or element `index` where the feed is for each light.
std::optional<Value> lightValue(const Feed& f, int index, const FeedContext& c) {
  int lightIndex = f.eachLight ? index : f.light;
  const Light* light = c.lights && lightIndex >= 0 && size_t(lightIndex) < c.lights->size()
                           ? &(*c.lights)[size_t(lightIndex)]
                           : nullptr;
  switch (f.value) {
    case SystemValue::LightsCount:
      return number(float(c.lights ? c.lights->size() : 0), true);
    case SystemValue::LightPosition:
      return light ? vec(light->position, 1.0f) : Value{};
    case SystemValue::LightColor:
      return light ? vec(light->color, 1.0f) : Value{};
    case SystemValue::LightSpecular:
      return light ? vec(light->specular, 1.0f) : Value{};
    case SystemValue::LightDirection:
      return light ? vec(lightDirection(*light), 0.0f) : Value{};
    case SystemValue::LightType:
      return number(light ? float(light->type) : 0.0f, true);
    case SystemValue::LightAngle:
      return number(light ? light->angle : 0.0f);
    case SystemValue::LightCosInner:
      return number(light ? std::cos(light->angle * (1.0f - light->softness)) : 0.0f);
    case SystemValue::LightCosOuter:
      return number(light ? std::cos(light->angle) : 0.0f);
    case SystemValue::LightShadowMap:  // lights 0 to 3 (parseFeed refuses others)
      return number(float(kPlainShadowUnit0 + std::clamp(lightIndex, 0, kPlainShadowMaps - 1)),
                    true);
    case SystemValue::LightSpace:
      return c.lightSpaces && lightIndex >= 0 && lightIndex < kPlainShadowMaps
                 ? matrix(c.lightSpaces[lightIndex])
                 : matrix(glm::mat4(1.0f));
    default:
      return std::nullopt;
  }
}

// The scene's frame inputs (time, frame, mouse, date), its ambient and exposure, the channels.
std::optional<Value> frameValue(const Feed& f, int index, const FeedContext& c) {
  const Scene& s = *c.scene;
  switch (f.value) {
    case SystemValue::Ambient:
      return vec(s.ambient, 1.0f);
    case SystemValue::Exposure:
      return number(s.exposure);
    case SystemValue::Time:
      return number(s.time);
    case SystemValue::TimeDelta:
      return number(s.inputs.timeDelta);
    case SystemValue::Frame:
      return number(float(s.inputs.frame), true);
    case SystemValue::Resolution:
      return Value{.v = glm::vec4(c.resolution, 1.0f, 0.0f)};
    case SystemValue::Mouse:
      return Value{.v = s.inputs.mouse};
    case SystemValue::Date:
      return Value{.v = s.inputs.date};
    case SystemValue::FrameRate:
      return number(s.inputs.timeDelta > 0.0f ? 1.0f / s.inputs.timeDelta : 60.0f);
    case SystemValue::SampleRate:
      return number(44100.0f);
    case SystemValue::MouseUv:  // iMouse's pointer, as a share of the picture
      return Value{.v = glm::vec4(s.inputs.mouse == glm::vec4(0.0f)
                                      ? glm::vec2(0.5f)
                                      : glm::vec2(s.inputs.mouse) / c.resolution,
                                  0.0f, 0.0f)};
    case SystemValue::SurfaceSize:
      return Value{.v = glm::vec4(c.resolution.x / c.resolution.y, 1.0f, 0.0f, 0.0f)};
    case SystemValue::Channel:
      return number(float(f.light >= 0 && f.light < 4 ? c.channelUnits[f.light] : 0), true);
    case SystemValue::Keyboard:
      return number(float(SHADELAB_UNIT_KEYBOARD), true);
    case SystemValue::ChannelResolution: {
      int which = f.eachLight ? index : f.light;
      return Value{
          .v = glm::vec4(which >= 0 && which < 4 ? c.channelSizes[which] : glm::vec3(0.0f), 0.0f)};
    }
    default:
      return std::nullopt;
  }
}

// The material's color, specular, shininess, textures' units and Params; a constant.
std::optional<Value> materialValue(const Feed& f, const FeedContext& c) {
  switch (f.value) {
    case SystemValue::MaterialColor:
      return vec(c.material->color, 1.0f);
    case SystemValue::MaterialSpecular:
      return vec(c.material->specular, 1.0f);
    case SystemValue::MaterialShininess:
      return number(c.material->shininess);
    case SystemValue::Texture:
      return number(float(c.units[0]), true);
    case SystemValue::NormalMap:
      return number(float(c.units[1]), true);
    case SystemValue::EmissiveMap:
      return number(float(c.units[2]), true);
    case SystemValue::WhiteTexture:
      return number(float(c.units[3]), true);
    case SystemValue::Environment:
      return number(float(SHADELAB_UNIT_ENVIRONMENT), true);
    case SystemValue::Param: {
      auto it = c.material->uniforms.find(f.param);
      if (it == c.material->uniforms.end()) return Value{};
      return std::visit(
          [](auto x) -> Value {
            if constexpr (std::is_same_v<decltype(x), glm::vec3>)
              return vec(x, 1.0f);
            else
              return Value{.v = glm::vec4(float(x))};
          },
          it->second);
    }
    case SystemValue::Constant:
      return number(f.constant);
    default:
      return std::nullopt;
  }
}

Value evaluate(const Feed& f, int index, const FeedContext& c) {
  if (auto v = matrixValue(f.value, c)) return *v;
  if (auto v = cameraValue(f.value, c.scene->camera)) return *v;
  if (auto v = lightValue(f, index, c)) return *v;
  if (auto v = frameValue(f, index, c)) return *v;
  if (auto v = materialValue(f, c)) return *v;
  return {};
}

}  // namespace

void applyFeeds(const ProgramFeeds& feeds, const FeedContext& context) {
  for (const UniformFeed& u : feeds.uniforms) {
    Value v = evaluate(u.feed, u.index, context);
    GLint at = u.uniform.location;
    switch (u.uniform.type) {
      case GL_FLOAT_MAT4:
        glUniformMatrix4fv(at, 1, GL_FALSE, glm::value_ptr(v.m));
        break;
      case GL_FLOAT_MAT3: {
        glm::mat3 m(v.m);
        glUniformMatrix3fv(at, 1, GL_FALSE, glm::value_ptr(m));
        break;
      }
      case GL_FLOAT_VEC4:
        glUniform4fv(at, 1, glm::value_ptr(v.v));
        break;
      case GL_FLOAT_VEC3:
        glUniform3fv(at, 1, glm::value_ptr(v.v));
        break;
      case GL_FLOAT_VEC2:
        glUniform2fv(at, 1, glm::value_ptr(v.v));
        break;
      case GL_FLOAT:
        glUniform1f(at, v.v.x);
        break;
      case GL_UNSIGNED_INT:
        glUniform1ui(at, GLuint(std::max(0.0f, std::round(v.v.x))));
        break;
      default:
        glUniform1i(at, GLint(std::lround(v.v.x)));
        break;  // int, bool, samplers
    }
  }
}

}  // namespace shadelab
