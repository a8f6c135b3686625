// KHR_debug callback: messages are kept, errors counted (and printed unless quiet).
#include "gpu/debug.h"

#include <cstdio>

#include <fmt/format.h>

#include "gpu/gl.h"

namespace shadelab {

#ifdef __EMSCRIPTEN__
// WebGL has no debug output: the page drains glGetError instead (src/web/main.cpp).
bool DebugLog::install() {
  return false;
}
void DebugLog::receive(unsigned, unsigned, unsigned, const char* message) {
  messages_.push_back({false, message});
}
#else
namespace {

const char* sourceName(GLenum s) {
  switch (s) {
    case GL_DEBUG_SOURCE_API:
      return "api";
    case GL_DEBUG_SOURCE_WINDOW_SYSTEM:
      return "window";
    case GL_DEBUG_SOURCE_SHADER_COMPILER:
      return "compiler";
    case GL_DEBUG_SOURCE_THIRD_PARTY:
      return "third-party";
    case GL_DEBUG_SOURCE_APPLICATION:
      return "application";
    default:
      return "other";
  }
}

const char* typeName(GLenum t) {
  switch (t) {
    case GL_DEBUG_TYPE_ERROR:
      return "error";
    case GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR:
      return "deprecated";
    case GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR:
      return "undefined";
    case GL_DEBUG_TYPE_PORTABILITY:
      return "portability";
    case GL_DEBUG_TYPE_PERFORMANCE:
      return "performance";
    default:
      return "other";
  }
}

const char* severityName(GLenum s) {
  switch (s) {
    case GL_DEBUG_SEVERITY_HIGH:
      return "high";
    case GL_DEBUG_SEVERITY_MEDIUM:
      return "medium";
    case GL_DEBUG_SEVERITY_LOW:
      return "low";
    default:
      return "note";
  }
}

void GLAPIENTRY callback(GLenum source, GLenum type, GLuint, GLenum severity, GLsizei,
                         const GLchar* message, const void* user) {
  static_cast<DebugLog*>(const_cast<void*>(user))->receive(source, type, severity, message);
}

}  // namespace

bool DebugLog::install() {
  if (epoxy_gl_version() < 43 && !epoxy_has_gl_extension("GL_KHR_debug")) return false;
  glEnable(GL_DEBUG_OUTPUT);
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  glDebugMessageCallback(callback, this);
  glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
  return true;
}

void DebugLog::receive(unsigned source, unsigned type, unsigned severity, const char* message) {
  // Compile and link failures come back as Errors from Program; the compiler's own echo of them
  // is kept as a message but is not a GL error.
  bool compiler = source == GL_DEBUG_SOURCE_SHADER_COMPILER;
  bool error =
      !compiler && (type == GL_DEBUG_TYPE_ERROR || type == GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR ||
                    severity == GL_DEBUG_SEVERITY_HIGH);
  std::string text = fmt::format("GL {}/{}/{}: {}", sourceName(source), typeName(type),
                                 severityName(severity), message);
  if (error) {
    ++errors_;
    if (!quiet_) std::fprintf(stderr, "%s\n", text.c_str());
  }
  messages_.push_back({error, std::move(text)});
  if (messages_.size() > 1000) messages_.erase(messages_.begin());
}

#endif

}  // namespace shadelab
