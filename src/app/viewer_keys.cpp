// The viewer's keys as Shadertoy's keyboard reads them (scene/keyboard.h): each frame, which
// JavaScript key codes are held, from GLFW's keys; none while the panel takes the keyboard.
#include <array>
#include <utility>

#include <imgui.h>

#include "app/viewer_state.h"

namespace shadelab {

namespace {

// GLFW's keys and the JavaScript key codes Shadertoy indexes its keyboard by (the letters,
// digits and space are ASCII in both).
constexpr std::pair<int, int> kNamedKeys[] = {
    {GLFW_KEY_BACKSPACE, 8},      {GLFW_KEY_TAB, 9},
    {GLFW_KEY_ENTER, 13},         {GLFW_KEY_KP_ENTER, 13},
    {GLFW_KEY_LEFT_SHIFT, 16},    {GLFW_KEY_RIGHT_SHIFT, 16},
    {GLFW_KEY_LEFT_CONTROL, 17},  {GLFW_KEY_RIGHT_CONTROL, 17},
    {GLFW_KEY_LEFT_ALT, 18},      {GLFW_KEY_RIGHT_ALT, 18},
    {GLFW_KEY_PAUSE, 19},         {GLFW_KEY_CAPS_LOCK, 20},
    {GLFW_KEY_ESCAPE, 27},        {GLFW_KEY_SPACE, 32},
    {GLFW_KEY_PAGE_UP, 33},       {GLFW_KEY_PAGE_DOWN, 34},
    {GLFW_KEY_END, 35},           {GLFW_KEY_HOME, 36},
    {GLFW_KEY_LEFT, 37},          {GLFW_KEY_UP, 38},
    {GLFW_KEY_RIGHT, 39},         {GLFW_KEY_DOWN, 40},
    {GLFW_KEY_INSERT, 45},        {GLFW_KEY_DELETE, 46},
    {GLFW_KEY_LEFT_SUPER, 91},    {GLFW_KEY_RIGHT_SUPER, 92},
    {GLFW_KEY_MENU, 93},          {GLFW_KEY_KP_MULTIPLY, 106},
    {GLFW_KEY_KP_ADD, 107},       {GLFW_KEY_KP_SUBTRACT, 109},
    {GLFW_KEY_KP_DECIMAL, 110},   {GLFW_KEY_KP_DIVIDE, 111},
    {GLFW_KEY_NUM_LOCK, 144},     {GLFW_KEY_SCROLL_LOCK, 145},
    {GLFW_KEY_SEMICOLON, 186},    {GLFW_KEY_EQUAL, 187},
    {GLFW_KEY_COMMA, 188},        {GLFW_KEY_MINUS, 189},
    {GLFW_KEY_PERIOD, 190},       {GLFW_KEY_SLASH, 191},
    {GLFW_KEY_GRAVE_ACCENT, 192}, {GLFW_KEY_LEFT_BRACKET, 219},
    {GLFW_KEY_BACKSLASH, 220},    {GLFW_KEY_RIGHT_BRACKET, 221},
    {GLFW_KEY_APOSTROPHE, 222}};

}  // namespace

void Viewer::State::feedKeys() {
  std::array<bool, kKeyCodes> held{};
  if (!ImGui::GetIO().WantCaptureKeyboard) {
    auto down = [&](int key) { return glfwGetKey(window.glfw, key) == GLFW_PRESS; };
    for (int k = GLFW_KEY_A; k <= GLFW_KEY_Z; ++k) held[size_t(k)] = down(k);
    for (int k = GLFW_KEY_0; k <= GLFW_KEY_9; ++k) held[size_t(k)] = down(k);
    for (int k = 0; k < 12; ++k) held[size_t(112 + k)] = down(GLFW_KEY_F1 + k);
    for (int k = 0; k < 10; ++k) held[size_t(96 + k)] = down(GLFW_KEY_KP_0 + k);
    for (auto [key, code] : kNamedKeys) held[size_t(code)] = held[size_t(code)] || down(key);
  }
  for (int code = 0; code < kKeyCodes; ++code) live->key(code, held[size_t(code)]);
}

}  // namespace shadelab
