// Setup shared by every context kind: GL strings, version check, debug output.
#include "gpu/context.h"

#include "gpu/gl.h"

namespace shadelab {

namespace {
// The context's version as 10 * major + minor (WebGL2: 30).
int glVersion() {
#ifdef __EMSCRIPTEN__
  return 30;
#else
  return epoxy_gl_version();
#endif
}
}  // namespace

#ifndef __EMSCRIPTEN__  // the web's: context_web.cpp
bool hasGlExtension(const char* name) {
  return epoxy_has_gl_extension(name);
}

bool hasClipDistances() {
  return true;
}
#endif

Result<void> Context::finishSetup(bool debug) {
  auto str = [](GLenum name) {
    const GLubyte* s = glGetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string();
  };
  info_ = {str(GL_VENDOR), str(GL_RENDERER), str(GL_VERSION), str(GL_SHADING_LANGUAGE_VERSION)};
  if (!kGlEs && glVersion() < 33)
    return makeError("OpenGL 3.3 core is required, the driver gives '{}' ({})", info_.version,
                     info_.renderer);
  debugOutput_ = debug && debugLog_.install();
  return {};
}

}  // namespace shadelab
