// Setup shared by every context kind: GL strings, version check, debug output.
#include "gpu/context.h"

#include "gpu/gl.h"

namespace shadelab {

Result<void> Context::finishSetup(bool debug) {
  auto str = [](GLenum name) {
    const GLubyte* s = glGetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string();
  };
  info_ = {str(GL_VENDOR), str(GL_RENDERER), str(GL_VERSION), str(GL_SHADING_LANGUAGE_VERSION)};
  if (epoxy_gl_version() < 33)
    return makeError("OpenGL 3.3 core is required, the driver gives '{}' ({})", info_.version,
                     info_.renderer);
  debugOutput_ = debug && debugLog_.install();
  return {};
}

}  // namespace shadelab
