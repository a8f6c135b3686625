// The web build's context: WebGL2 through emscripten's html5.h.
#include <emscripten/html5.h>

#include <algorithm>
#include <set>
#include <string>

#include "gpu/context.h"
#include "gpu/gl.h"

namespace shadelab {

namespace {

// The WebGL extensions this page enabled, as their GL_ names.
std::set<std::string>& enabledExtensions() {
  static std::set<std::string> names;
  return names;
}

class WebContext final : public Context {
 public:
  WebContext(EMSCRIPTEN_WEBGL_CONTEXT_HANDLE handle, std::string selector)
      : handle_(handle), selector_(std::move(selector)) {}
  ~WebContext() override { emscripten_webgl_destroy_context(handle_); }
  void makeCurrent() override {
    emscripten_webgl_make_context_current(handle_);
    markCurrent();
  }
  glm::ivec2 framebufferSize() const override {
    int w = 0, h = 0;
    emscripten_webgl_get_drawing_buffer_size(handle_, &w, &h);
    return {w, h};
  }
  void swapBuffers() override {}  // the browser presents when the frame's callback returns

  Result<void> setUp() { return finishSetup(false); }

 private:
  EMSCRIPTEN_WEBGL_CONTEXT_HANDLE handle_;
  std::string selector_;
};

}  // namespace

bool hasGlExtension(const char* name) {
  return enabledExtensions().contains(name);
}

bool hasClipDistances() {
  return hasGlExtension("GL_WEBGL_clip_cull_distance");
}

Result<std::unique_ptr<Context>> createWebContext(const std::string& selector, bool antialias,
                                                  const std::vector<std::string>& without) {
  EmscriptenWebGLContextAttributes attributes;
  emscripten_webgl_init_context_attributes(&attributes);
  attributes.majorVersion = 2;
  attributes.minorVersion = 0;
  attributes.alpha = false;
  attributes.depth = false;  // the renderer draws into its own targets and blits the result
  attributes.stencil = false;
  attributes.antialias = antialias;
  attributes.preserveDrawingBuffer = true;  // the canvas can be read back (PNG download, tests)
  attributes.enableExtensionsByDefault = false;
  EMSCRIPTEN_WEBGL_CONTEXT_HANDLE handle =
      emscripten_webgl_create_context(selector.c_str(), &attributes);
  if (handle <= 0)
    return makeError("WebGL2 is not available on {} (emscripten error {})", selector, int(handle));
  emscripten_webgl_make_context_current(handle);
  for (const char* name :
       {"EXT_color_buffer_float", "EXT_color_buffer_half_float", "EXT_texture_filter_anisotropic",
        "WEBGL_clip_cull_distance", "OES_texture_float_linear"})
    if (std::find(without.begin(), without.end(), name) == without.end() &&
        emscripten_webgl_enable_extension(handle, name))
      enabledExtensions().insert(std::string("GL_") + name);
  auto context = std::make_unique<WebContext>(handle, selector);
  if (auto r = context->setUp(); !r) return r.error();
  return std::unique_ptr<Context>(std::move(context));
}

}  // namespace shadelab
