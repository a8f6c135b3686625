// The page's program (web/): the state its calls share and the helpers that answer JavaScript
// (strings returned stay valid until the next call that returns one). main.cpp holds the
// scene's calls, explain.cpp the explain tools'.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "base/error.h"
#include "base/image.h"
#include "base/params.h"
#include "explain/watch.h"
#include "gpu/context.h"
#include "live/live_scene.h"
#include "trace/stepped.h"

namespace shadelab::page {

using Json = nlohmann::json;

constexpr const char* kShaderDir = "/shadelab/shaders";

struct App {
  std::unique_ptr<Context> context;
  std::optional<LiveScene> live;  // the scene, its Params and the renderer (as the viewer's)
  std::string error;              // the last call's failure, "" when it succeeded
  std::string returned;           // what the last string-returning call returned
  // The frame's inputs (FrameInputs): the frames drawn, the last frame's t.
  int frames = 0;
  float lastTime = 0.0f;
  // The last watch (shadelab_watch) and the last picture made for the page to show (a watch's
  // false color or a NaN map), RGBA, top row first.
  std::optional<ShaderWatch> watch;
  std::optional<WatchMap> watched;
  std::vector<uint8_t> rgba;
  // The live reference (shadelab_reference_step) and the view it traces.
  SteppedTrace reference;
  std::optional<ReferenceView> referenceView;
};

App& app();
// The text returned to JavaScript, kept until the next call that returns one.
const char* give(std::string text);
// 0, the message kept for shadelab_error and printed.
int fail(const std::string& message);
Json valueJson(const ParamValue& v);
Json vec3Json(glm::vec3 v);
// JSON's numbers have no NaN or infinity: those values as the strings "NaN", "Inf", "-Inf".
Json numberJson(float v);
// The picture kept (as RGBA) for shadelab_image.
void keepImage(const Image8& image);
// {"error": message}: what the explain calls return when they fail (the page shows it).
const char* giveError(const std::string& message);
// 1 where `r` succeeded, else 0 with its message for shadelab_error.
int done(const Result<void>& r);

}  // namespace shadelab::page
