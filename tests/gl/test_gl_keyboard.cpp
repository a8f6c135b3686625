// The keys as shaders read them: Shadertoy's keyboard input (a 256x3 channel) and the shader-toy
// extension's #iKeyboard functions (over iKeyboard, 256x4), each frame's rows from key events.
#include "builtin_support.h"
#include "gl/gl_environment.h"
#include "gl/scene_draw.h"
#include "scenefile/scene_file.h"
#include "test_support.h"

namespace shadelab {
namespace {

constexpr int kW = 8, kH = 8, kA = 65, kLeft = 37;

// A held, pressed this frame; Left's toggle (through texture() at its row's centre: three rows).
constexpr const char* kToy = R"({"Shader": {"info": {"name": "keys"}, "renderpass": [{
  "type": "image", "outputs": [{"id": 37, "channel": 0}],
  "inputs": [{"id": 33, "src": "/presets/tex00.jpg", "ctype": "keyboard", "channel": 1,
              "sampler": {"filter": "linear", "wrap": "clamp", "vflip": "true", "srgb": "false", "internal": "byte"}}],
  "code": "void mainImage(out vec4 c, in vec2 p) {\n  c = vec4(texelFetch(iChannel1, ivec2(65, 0), 0).x, texelFetch(iChannel1, ivec2(65, 1), 0).x,\n           texture(iChannel1, vec2(37.5 / 256.0, 2.5 / 3.0)).x, 1.0);\n}\n"}]}})";

class KeyboardGlTest : public test::GlTest {
 protected:
  // The scene's picture at pixel (1, 1) over four frames: no key; A down and Left tapped; A
  // still held; A up.
  std::vector<glm::ivec3> frames(const SceneSpec& spec) {
    std::vector<std::string> warnings;
    auto up = test::uploadScene(spec, kW, kH, warnings);
    EXPECT_TRUE(up) << (up ? "" : up.error().message);
    if (!up) return {};
    EXPECT_TRUE(warnings.empty() && up->renderer->warnings().empty());
    Keys keys;
    std::vector<glm::ivec3> seen;
    for (int frame = 0; frame < 4; ++frame) {
      if (frame == 1) {
        keys.set(kA, true);
        keys.set(kLeft, true);
        keys.set(kLeft, false);
      }
      if (frame == 3) keys.set(kA, false);
      up->scene.inputs.keys = keys.frame();
      up->renderer->render(up->scene);
      seen.push_back(test::pixelAt(up->renderer->readback(), 1, 1));
    }
    return seen;
  }
  test::TempDir dir;
};

// Catches the keyboard channel left a black texture, its rows out of order or four of them
// (texture() at a third would read another row), or the keys not uploaded when they change.
TEST_F(KeyboardGlTest, ShadertoysKeyboardInputIsTheKeys) {
  auto spec = loadSceneFile(dir.write("keys.json", kToy));
  ASSERT_TRUE(spec) << spec.error().message;
  auto seen = frames(*spec);
  ASSERT_EQ(seen.size(), 4u);
  EXPECT_EQ(seen[0], glm::ivec3(0, 0, 0));
  EXPECT_EQ(seen[1], glm::ivec3(255, 255, 255)) << "A held and pressed, Left toggled";
  EXPECT_EQ(seen[2], glm::ivec3(255, 0, 255)) << "the press spent";
  EXPECT_EQ(seen[3], glm::ivec3(0, 0, 255)) << "A up";
}

// Catches #iKeyboard's functions reading no key, the wrong row (held, pressed, toggled,
// released), or iKeyboard not fed.
TEST_F(KeyboardGlTest, TheShaderToyExtensionsKeyboardFunctionsReadTheKeys) {
  std::string main = dir.write(
      "keys.glsl",
      "#iKeyboard\nvoid mainImage(out vec4 c, in vec2 p) {\n"
      "  c = vec4(isKeyDown(Key_A) ? 1.0 : 0.0, isKeyPressed(Key_A) ? 1.0 : 0.0,\n"
      "           isKeyReleased(Key_A) ? 1.0 : (isKeyToggled(Key_LeftArrow) ? 0.5 : 0.0), "
      "1.0);\n}\n");
  auto spec = openScene(main);
  ASSERT_TRUE(spec) << spec.error().message;
  auto seen = frames(**spec);
  ASSERT_EQ(seen.size(), 4u);
  EXPECT_EQ(seen[0], glm::ivec3(0, 0, 0));
  EXPECT_EQ(seen[1], glm::ivec3(255, 255, 128)) << "A down and pressed, Left toggled";
  EXPECT_EQ(seen[2], glm::ivec3(255, 0, 128)) << "A held";
  EXPECT_EQ(seen[3], glm::ivec3(0, 0, 255)) << "A released";
}

}  // namespace
}  // namespace shadelab
