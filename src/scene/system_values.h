// The values a custom shader's uniforms may be bound to by name (a material's "bind"), as the
// scene file writes them: "transform", "camera.eye", "lights[].color", "light0.position",
// "$param", a number. The rasterizer feeds them (raster/feeds.h).
#pragma once

#include <ctime>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "base/error.h"

namespace shadelab {

// A value the lab computes for a draw. Per light: of the lights that are on, in order (zero
// past the last).
enum class SystemValue {
  Transform,
  ToWorld,
  NormalToWorld,
  View,
  Projection,
  ViewProjection,
  ModelView,
  NormalMatrix,
  CameraEye,
  CameraTarget,
  CameraDirection,
  CameraDistance,
  CameraNear,
  CameraFar,
  LightsCount,
  LightPosition,
  LightColor,
  LightSpecular,
  LightDirection,
  LightType,
  LightAngle,
  LightCosInner,
  LightCosOuter,
  // A light's shadow map as a plain depth sampler2D, and its world-to-light-clip matrix (lights 0
  // to 3; raster/pass_shadows.h).
  LightShadowMap,
  LightSpace,
  Ambient,
  Exposure,
  Time,
  TimeDelta,
  Frame,
  Resolution,
  Mouse,
  Date,
  MaterialColor,
  MaterialSpecular,
  MaterialShininess,
  Texture,
  NormalMap,
  EmissiveMap,
  WhiteTexture,
  Environment,  // the sky as a samplerCube (black without one)
  // A screen pass's (Shadertoy's iFrameRate, iChannel0-3, iChannelResolution, iSampleRate).
  FrameRate,
  Channel,
  ChannelResolution,
  SampleRate,
  // GLSL Sandbox's: the pointer over the picture from 0 to 1 (the middle before any press), and
  // the surface's size (the aspect ratio by 1).
  MouseUv,
  SurfaceSize,
  // The shader-toy extension's iKeyboard: the keys as a 256x4 texture (scene/keyboard.h).
  Keyboard,
  Param,
  Constant,
};

// One feed: a system value (for one light, or each), a Param, or a number.
struct Feed {
  SystemValue value = SystemValue::Constant;
  int light = -1;          // Light*: which light (Channel: which channel); -1 with eachLight:
                           // the uniform's own index
  bool eachLight = false;  // "lights[].x": the element's index in the uniform's name
  std::string param;       // Param: its name
  float constant = 0.0f;
  std::string text;  // as written ("lights[].position"), for messages and `list`
};

// "transform", "camera.eye", "lights[].color", "light0.position", "lights.count", "$name", "1";
// an unknown name is an error that says the nearest.
Result<Feed> parseFeed(std::string_view text);

// The shape a value has; a uniform of a related shape takes it too.
enum class FeedShape { Mat4, Mat3, Vec3, Vec4, Vec2, Float, Int, Sampler, SamplerCube };
FeedShape feedShape(const Feed& feed);
const char* feedShapeName(FeedShape shape);

// The nearest of `names` to `name` where it is near enough to be a slip ("" if none).
std::string nearestName(const std::string& name, const std::vector<std::string>& names);
// Every system value's name, for messages ("did you mean").
const std::vector<std::string>& systemValueNames();

// Shadertoy's iMouse for a frame in which the button is `down` at `position` (pixels from the
// bottom left), from the last frame's (`wasDown` then): xy follow the pointer while the button is
// held and stay where it was let go; zw are where it went down, z negative while it is up, w
// negative but on the frame it went down.
glm::vec4 nextShadertoyMouse(glm::vec4 last, bool wasDown, bool down, glm::vec2 position);
// A pointer at `cursor` in a window of `window` points (top left origin) over a picture of
// `picture` pixels: the pixel under it, counted from the bottom left and rounded down, as
// Shadertoy's iMouse counts.
glm::vec2 mousePixel(glm::vec2 cursor, glm::vec2 window, glm::vec2 picture);
// Shadertoy's iDate at `t` (local time): year, month from 0, day of the month, seconds into the
// day (with `fraction`, the part of a second past t).
glm::vec4 shadertoyDate(std::time_t t, float fraction = 0.0f);

}  // namespace shadelab
