// The keyboard as shaders read it (docs/foreign-shaders.md): Shadertoy's keyboard input, a
// 256x3 texture, and the shader-toy extension's iKeyboard, 256x4 — per JavaScript key code (0 to
// 255; the letters and digits their ASCII codes), row 0 whether the key is held, row 1 whether
// it went down since the last frame, row 2 toggled by each press, row 3 (the extension's)
// whether it came up since the last frame; each texel 255 or 0.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace shadelab {

inline constexpr int kKeyCodes = 256;
inline constexpr int kKeyRows = 4;

struct KeyRows {
  std::array<uint8_t, kKeyCodes * kKeyRows> texels{};  // row by row
  uint8_t at(int code, int row) const { return texels[std::size_t(row * kKeyCodes + code)]; }
  bool operator==(const KeyRows&) const = default;
};

// Key events between frames, made into each frame's rows.
class Keys {
 public:
  // A key went down or came up (a repeat while held, or a code outside 0-255, changes nothing).
  void set(int code, bool down);
  // This frame's rows; the presses and releases in them are then spent.
  KeyRows frame();
  // Every key up (the window lost the keyboard): a release for each that was held.
  void releaseAll();

 private:
  KeyRows rows_;
};

}  // namespace shadelab
