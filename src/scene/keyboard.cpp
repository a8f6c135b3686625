// Key events into Shadertoy's rows (scene/keyboard.h), as its site and the shader-toy extension
// keep them: a press marks the key held, pressed and toggled; a release clears held and marks
// released; pressed and released last one frame.
#include "scene/keyboard.h"

namespace shadelab {

namespace {

constexpr int kHeld = 0, kPressed = 1, kToggled = 2, kReleased = 3;

uint8_t& texel(KeyRows& rows, int code, int row) {
  return rows.texels[std::size_t(row * kKeyCodes + code)];
}

}  // namespace

void Keys::set(int code, bool down) {
  if (code < 0 || code >= kKeyCodes || (texel(rows_, code, kHeld) != 0) == down) return;
  texel(rows_, code, kHeld) = down ? 255 : 0;
  if (down) {
    texel(rows_, code, kPressed) = 255;
    texel(rows_, code, kToggled) ^= 255;
  } else {
    texel(rows_, code, kReleased) = 255;
  }
}

KeyRows Keys::frame() {
  KeyRows now = rows_;
  for (int code = 0; code < kKeyCodes; ++code) {
    texel(rows_, code, kPressed) = 0;
    texel(rows_, code, kReleased) = 0;
  }
  return now;
}

void Keys::releaseAll() {
  for (int code = 0; code < kKeyCodes; ++code) set(code, false);
}

}  // namespace shadelab
