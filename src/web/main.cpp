// The page's program (web/index.html, web/app.js): the rasterizer drawing a scene into the
// page's <canvas id="canvas"> through WebGL2, driven from JavaScript by the functions below
// (Module.ccall). Strings returned stay valid until the next call that returns one.
#include <emscripten/emscripten.h>

#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "base/file.h"
#include "demos/demo.h"
#include "scenefile/scene_file.h"
#include "gpu/context.h"
#include "gpu/gl.h"
#include "raster/renderer.h"

namespace shadelab {
namespace {

using Json = nlohmann::json;

constexpr const char* kShaderDir = "/shadelab/shaders";

struct App {
  std::unique_ptr<Context> context;
  std::optional<Renderer> renderer;
  std::shared_ptr<const Demo> demo;
  Params params;
  Scene scene;
  int width = 640, height = 360, msaa = 0;
  std::string error;     // the last call's failure, "" when it succeeded
  std::string returned;  // what the last string-returning call returned
};

App& app() {
  static App a;
  return a;
}

const char* give(std::string text) {
  app().returned = std::move(text);
  return app().returned.c_str();
}

int fail(const std::string& message) {
  app().error = message;
  std::fprintf(stderr, "shadelab: %s\n", message.c_str());
  return 0;
}

Json valueJson(const ParamValue& v) {
  if (auto* b = std::get_if<bool>(&v)) return *b;
  if (auto* i = std::get_if<int>(&v)) return *i;
  if (auto* f = std::get_if<float>(&v)) return *f;
  if (auto* c = std::get_if<glm::vec3>(&v)) return Json::array({c->x, c->y, c->z});
  return std::get<std::string>(v);
}

// The scene again from the Params at time `t`; on failure the last good scene stays.
int rebuild(float t) {
  App& a = app();
  std::vector<std::string> warnings;
  auto built = buildDemo(*a.demo, a.params, t, warnings);
  if (!built) return fail(built.error().message);
  for (const std::string& w : warnings) std::fprintf(stderr, "shadelab: warning: %s\n", w.c_str());
  if (auto u = a.renderer->upload(*built); !u) {
    (void)a.renderer->upload(a.scene);
    return fail(u.error().message);
  }
  a.scene = std::move(*built);
  a.error.clear();
  return 1;
}

}  // namespace
}  // namespace shadelab

using namespace shadelab;

extern "C" {

// A renderer of another size (the canvas is resized by the page).
EMSCRIPTEN_KEEPALIVE int shadelab_resize(int width, int height) {
  App& a = app();
  auto r =
      Renderer::create({.shaderDir = kShaderDir, .width = width, .height = height, .msaa = a.msaa});
  if (!r) return fail(r.error().message);
  if (a.demo)
    if (auto u = r->upload(a.scene); !u) return fail(u.error().message);
  a.renderer = std::move(*r);
  a.width = width;
  a.height = height;
  a.error.clear();
  return 1;
}

// The context on #canvas and a renderer of width x height (msaa 0: the default samples), with
// the WebGL extensions named in `without` (comma-separated) left off: the fallbacks' tests.
EMSCRIPTEN_KEEPALIVE int shadelab_init(int width, int height, int msaa, const char* without) {
  App& a = app();
  std::vector<std::string> off;
  for (std::string_view rest = without; !rest.empty();) {
    size_t comma = rest.find(',');
    off.emplace_back(rest.substr(0, comma));
    rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
  }
  auto context = createWebContext("#canvas", false, off);
  if (!context) return fail(context.error().message);
  a.context = std::move(*context);
  a.msaa = msaa;
  return shadelab_resize(width, height);
}

EMSCRIPTEN_KEEPALIVE const char* shadelab_error() {
  return app().error.c_str();
}

// The renderer, the driver and the extensions the page enabled, as JSON.
EMSCRIPTEN_KEEPALIVE const char* shadelab_info() {
  const GlInfo& info = app().context->info();
  Json j = {{"vendor", info.vendor},
            {"renderer", info.renderer},
            {"version", info.version},
            {"glsl", info.glsl},
            {"msaa", app().renderer->msaa()},
            {"float_targets", hasGlExtension("GL_EXT_color_buffer_float")},
            {"anisotropic", hasGlExtension("GL_EXT_texture_filter_anisotropic")},
            {"clip_distances", hasClipDistances()}};
  return give(j.dump());
}

// The built-in scenes: [{name, description}].
EMSCRIPTEN_KEEPALIVE const char* shadelab_scenes() {
  Json j = Json::array();
  for (const Demo& d : demos()) j.push_back({{"name", d.name}, {"description", d.description}});
  return give(j.dump());
}

// A built-in scene by name, or a scene file in the page's file system; its Params at their
// defaults, posed at time t.
EMSCRIPTEN_KEEPALIVE int shadelab_load(const char* nameOrPath, float t) {
  App& a = app();
  auto demo = openScene(nameOrPath);
  if (!demo) return fail(demo.error().message);
  auto kept = std::move(a.demo);
  Params keptParams = std::move(a.params);
  a.demo = *demo;
  a.params = demoParams(*a.demo);
  if (!rebuild(t)) {
    a.demo = std::move(kept);
    a.params = std::move(keptParams);
    return 0;
  }
  return 1;
}

// One Param, as `--set` takes it ("light0.pos=2,6,1"); the scene is rebuilt, unless `rebuild`
// is 0 for a Param that posing applies every frame (the camera's: the orbit camera).
EMSCRIPTEN_KEEPALIVE int shadelab_set(const char* assignment, float t, int rebuildScene) {
  App& a = app();
  if (!a.demo) return fail("no scene is loaded");
  Params before = a.params;
  if (auto r = a.params.assign(assignment); !r) return fail(r.error().message);
  if (!rebuildScene) {
    a.error.clear();
    return 1;
  }
  if (!rebuild(t)) {
    a.params = std::move(before);
    return 0;
  }
  return 1;
}

// The scene's Params: [{name, type, value, default, min, max, choices, description}].
EMSCRIPTEN_KEEPALIVE const char* shadelab_params() {
  Json j = Json::array();
  for (const Param& p : app().params.list()) {
    Json e = {{"name", p.name},
              {"type", paramTypeName(p.type)},
              {"value", valueJson(p.value)},
              {"default", valueJson(p.defaultValue)},
              {"description", p.description}};
    if (p.type == ParamType::Int || p.type == ParamType::Float || p.type == ParamType::Vec3 ||
        p.type == ParamType::Color) {
      e["min"] = p.min;
      e["max"] = p.max;
    }
    if (p.type == ParamType::Choice) e["choices"] = p.choices;
    j.push_back(std::move(e));
  }
  return give(j.dump());
}

// Draws the scene at time t into the canvas.
EMSCRIPTEN_KEEPALIVE void shadelab_frame(float t) {
  App& a = app();
  if (!a.demo) return;
  poseDemo(*a.demo, a.scene, a.params, t);
  a.renderer->render(a.scene);
  a.renderer->output().blitToWindow(a.context->framebufferSize());
}

// The files the scene's programs are built from (includes too): what the editor offers.
EMSCRIPTEN_KEEPALIVE const char* shadelab_shader_files() {
  return give(Json(app().renderer->shaderFiles()).dump());
}

// A shader file's new text: written, and every program rebuilt from its files. On a compile
// error the last good programs keep drawing and the error (file:line: message) is returned;
// "" when it built.
EMSCRIPTEN_KEEPALIVE const char* shadelab_edit_shader(const char* path, const char* text) {
  if (auto w = writeFileAtomic(path, text); !w) return give(w.error().message);
  auto r = app().renderer->reloadShaders();
  return give(r ? std::string() : r.error().message);
}

// GL errors since the last call (glGetError drained), as "name name ...", "" for none.
EMSCRIPTEN_KEEPALIVE const char* shadelab_gl_errors() {
  std::string names;
  for (GLenum e; (e = glGetError()) != GL_NO_ERROR;) {
    if (!names.empty()) names += " ";
    names += fmt::format("0x{:04x}", unsigned(e));
  }
  return give(names);
}

}  // extern "C"

int main() {
  return 0;  // the page calls shadelab_init when the module is ready
}
