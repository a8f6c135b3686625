// What the window tests share: whether there is a display, and a scripted viewer's options.
#pragma once

#include <cstdlib>
#include <string>

#include "app/viewer.h"
#include "test_support.h"

namespace shadelab::test {

inline bool haveDisplay() {
  const char* x = std::getenv("DISPLAY");
  return x && *x;
}

// `frames` frames of `scene` at 160x90, time 0.5, the window hidden, GL debug output on.
inline ViewOptions scripted(const std::string& scene, int frames) {
  return {.scene = scene,
          .size = "160x90",
          .shaderDir = sourcePath("shaders"),
          .glDebug = true,
          .frames = frames,
          .time = 0.5f,
          .visible = false};
}

}  // namespace shadelab::test
