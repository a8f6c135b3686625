// Shadertoy's cube-map pass, Cube A (its pass.js): each face drawn with the ray from the centre
// through the pixel, read by later passes as a samplerCube, reading its own previous frame; in
// Shadertoy's JSON, in a scene file ("cube"), and written back by export --shadertoy.
#include <cmath>

#include <glm/geometric.hpp>

#include "builtin_support.h"
#include "gl/gl_environment.h"
#include "gl/scene_draw.h"
#include "scenefile/export.h"
#include "scenefile/scene_file.h"
#include "scenefile/shadertoy_json.h"
#include "test_support.h"

namespace shadelab {
namespace {

constexpr int kW = 32, kH = 16, kFrames = 6;

// Cube A: the ray's direction as a colour, and in alpha its previous frame's plus 1/32 (read
// through a nearest channel: the texel it writes). Image: the cube seen all round (longitude
// across, latitude up), its bottom row the count.
constexpr const char* kToy = R"({"Shader": {
  "info": {"id": "cube00", "name": "Cube", "username": "lab", "description": ""},
  "renderpass": [
    {"inputs": [{"id": 41, "src": "/media/previz/cubemap00.png", "ctype": "cubemap", "channel": 0,
                 "sampler": {"filter": "linear", "wrap": "clamp", "vflip": "true", "srgb": "false", "internal": "byte"}}],
     "outputs": [{"id": 37, "channel": 0}],
     "code": "void mainImage(out vec4 c, in vec2 p) {\n  float lon = p.x / iResolution.x * 6.2831853 - 3.1415927;\n  float lat = (p.y / iResolution.y - 0.5) * 3.1415927;\n  vec3 d = vec3(cos(lat) * sin(lon), sin(lat), cos(lat) * cos(lon));\n  vec4 t = texture(iChannel0, d);\n  c = vec4(p.y < 1.0 ? vec3(t.a) : t.rgb, 1.0);\n}\n",
     "name": "Image", "description": "", "type": "image"},
    {"inputs": [{"id": "4dX3Rr", "filepath": "/media/previz/cubemap00.png", "type": "cubemap", "channel": 1,
                 "sampler": {"filter": "nearest", "wrap": "clamp", "vflip": "true", "srgb": "false", "internal": "byte"}}],
     "outputs": [{"id": 41, "channel": 0}],
     "code": "void mainCubemap(out vec4 fragColor, in vec2 fragCoord, in vec3 rayOri, in vec3 rayDir) {\n  float n = texture(iChannel1, rayDir).a;\n  fragColor = vec4(0.5 + 0.5 * rayDir, n + 1.0 / 32.0);\n}\n",
     "name": "Cube A", "description": "", "type": "cubemap"}
  ]}})";

// The direction the Image pass looks along at pixel (x, y).
glm::vec3 lookAt(int x, int y) {
  float lon = (float(x) + 0.5f) / kW * 6.2831853f - 3.1415927f;
  float lat = ((float(y) + 0.5f) / kH - 0.5f) * 3.1415927f;
  return {std::cos(lat) * std::sin(lon), std::sin(lat), std::cos(lat) * std::cos(lon)};
}

class ShadertoyCubeTest : public test::DialectFileTest {};

// Catches a face drawn with another's rays (a corner of the table wrong, the faces out of GL's
// order, a face's rows upside down), fragCoord scaled by the picture's size instead of the
// face's, Cube A not a samplerCube, drawn after the Image, or not reading its own last frame.
TEST_F(ShadertoyCubeTest, CubeAIsDrawnFaceByFaceAndReadsItself) {
  auto up = upload(kToy, kW, kH);
  ASSERT_TRUE(up) << up.error().message;
  EXPECT_TRUE(warned.empty());
  ASSERT_EQ(up->scene.passes.size(), 2u);
  EXPECT_EQ(up->scene.passes[0].name, "CubeA");
  EXPECT_EQ(up->scene.passes[0].cube, 1024);
  for (int frame = 0; frame < kFrames; ++frame) {
    up->scene.inputs.frame = frame;
    up->renderer->render(up->scene);
    Image8 image = up->renderer->readback();
    int count = test::byteOf(float(frame + 1) / 32.0f), wrong = 0;
    for (int x = 0; x < kW; ++x) wrong += test::pixelAt(image, x, 0) != glm::ivec3(count);
    ASSERT_EQ(wrong, 0) << "frame " << frame << ": " << test::pixelAt(image, 0, 0).x << " where "
                        << count;
    if (frame > 0) continue;
    std::string first;
    for (int y = 1; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        glm::vec3 d = lookAt(x, y), seen = glm::vec3(test::pixelAt(image, x, y));
        if (glm::length(seen - (0.5f + 0.5f * d) * 255.0f) <= 3.0f) continue;
        if (wrong++ == 0)
          first = fmt::format("({}, {}) looking along ({:.2f}, {:.2f}, {:.2f}) sees {} {} {}", x, y,
                              d.x, d.y, d.z, seen.x, seen.y, seen.z);
      }
    EXPECT_EQ(wrong, 0) << "pixels wrong, the first " << first;
  }
}

// Catches a scene file's "cube" not read or not written back, a channel naming a cube-map pass
// not declared a samplerCube, or export --shadertoy losing Cube A (its type, its id 41, an
// input reading it).
TEST_F(ShadertoyCubeTest, ASceneFilesCubePassAndItsWayBack) {
  dir.write("sky.frag",
            "void mainCubemap(out vec4 c, in vec2 p, in vec3 o, in vec3 d) {\n"
            "  c = vec4(step(0.0, d), 1.0);\n}\n");
  dir.write("look.frag",
            "void mainImage(out vec4 c, in vec2 p) {\n"
            "  c = vec4(texture(iChannel0, p.x < 16.0 ? vec3(1, 0.2, -0.3) : vec3(-0.2, -1, "
            "0.3)).rgb, 1.0);\n}\n");
  std::string scene = R"({"shadelab": 1, "passes": [
    {"name": "sky", "fragment": "sky.frag", "cube": 8},
    {"name": "look", "fragment": "look.frag", "channels": [{"source": "sky", "filter": "nearest"}]}]})";
  auto spec = loadSceneFile(dir.write("cube.json", scene));
  ASSERT_TRUE(spec) << spec.error().message;
  std::vector<std::string> warnings;
  auto up = test::uploadScene(*spec, kW, kH, warnings);
  ASSERT_TRUE(up) << up.error().message;
  EXPECT_EQ(up->scene.passes[0].cube, 8);
  up->renderer->render(up->scene);
  Image8 image = up->renderer->readback();
  EXPECT_EQ(test::pixelAt(image, 4, 8), glm::ivec3(255, 255, 0)) << "+x, a little up, toward -z";
  EXPECT_EQ(test::pixelAt(image, 20, 8), glm::ivec3(0, 0, 255)) << "-y, toward +z";
  // Back as a scene file, and as Shadertoy's.
  std::string out = dir.path("back.json");
  auto text = exportScene(*spec, defaultParams(*spec), 0.0f, out, warnings);
  ASSERT_TRUE(text) << text.error().message;
  EXPECT_NE(text->find("\"cube\": 8"), std::string::npos) << *text;
  auto toy = back(*spec);
  ASSERT_TRUE(toy) << toy.error().message;
  EXPECT_NE(toy->find("\"type\": \"cubemap\""), std::string::npos) << *toy;
  EXPECT_NE(toy->find("\"ctype\": \"cubemap\""), std::string::npos) << *toy;
  auto reread = load(*toy);
  ASSERT_TRUE(reread) << reread.error().message;
  auto b = buildScene(*reread, defaultParams(*reread), 0.0f, warnings);
  ASSERT_TRUE(b) << b.error().message;
  ASSERT_EQ(b->passes.size(), 2u);
  EXPECT_EQ(b->passes[0].cube, 1024) << "Shadertoy's size";
  EXPECT_EQ(b->passes[1].channels, up->scene.passes[1].channels);
}

// Catches a cube on the last pass, a size out of range, a second Cube A or an input reading a
// missing one taken (or crashing) instead of one line naming the place.
TEST_F(ShadertoyCubeTest, AWrongCubeMapPassIsOneLineNamingThePlace) {
  auto refused = [&](const std::string& text) {
    auto r = loadSceneFile(dir.write("bad.json", text));
    return r ? std::string("(no error)") : r.error().message;
  };
  std::string e = refused(R"({"passes": [{"name": "a", "fragment": "sky.frag", "cube": 8}]})");
  EXPECT_NE(e.find("passes[0].cube: the last pass is the picture"), std::string::npos) << e;
  e = refused(R"({"passes": [{"fragment": "sky.frag", "cube": 0}, {"fragment": "look.frag"}]})");
  EXPECT_NE(e.find("passes[0].cube"), std::string::npos) << e;
  std::string toyText = kToy;
  std::string noCube =
      toyText.substr(0, toyText.find(",\n    {\"inputs\": [{\"id\": \"4dX3Rr\"")) + "\n  ]}}";
  e = error(noCube);
  EXPECT_NE(e.find("renderpass[0].inputs[0]: reads Cube A, which this shader has no pass for"),
            std::string::npos)
      << e;
  std::string twice = toyText;
  size_t cubePass = twice.find(",\n    {\"inputs\": [{\"id\": \"4dX3Rr\"");
  std::string second = twice.substr(cubePass, twice.find("\n  ]}}") - cubePass);
  twice.insert(twice.find("\n  ]}}"), second);
  e = error(twice);
  EXPECT_NE(e.find("renderpass[2]: a second cube-map pass"), std::string::npos) << e;
}

// Catches a lone mainCubemap file drawn as one face stretched over the picture (or refused)
// instead of its cube seen all round: -z in the middle, +y at the top, +x a quarter right.
TEST_F(ShadertoyCubeTest, ALoneCubeMapShaderIsShownAllRound) {
  std::string file = dir.write("lone.glsl",
                               "void mainCubemap(out vec4 c, in vec2 p, in vec3 o, in vec3 d) {\n"
                               "  c = vec4(0.5 + 0.5 * d, 1.0);\n}\n");
  auto spec = openScene(file);
  ASSERT_TRUE(spec) << spec.error().message;
  std::vector<std::string> warnings;
  auto up = test::uploadScene(**spec, kW, kH, warnings);
  ASSERT_TRUE(up) << up.error().message;
  ASSERT_EQ(up->scene.passes.size(), 2u);
  up->renderer->render(up->scene);
  Image8 image = up->renderer->readback();
  auto panorama = [](int x, int y) {  // the direction at pixel (x, y)
    float lon = (2.0f * (float(x) + 0.5f) / kW - 1.0f) * 3.14159265f;
    float lat = ((float(y) + 0.5f) / kH - 0.5f) * 3.14159265f;
    return glm::vec3(std::cos(lat) * std::sin(lon), std::sin(lat), -std::cos(lat) * std::cos(lon));
  };
  for (glm::ivec2 p : {glm::ivec2(kW / 2, kH / 2), glm::ivec2(3 * kW / 4, kH / 2),
                       glm::ivec2(kW / 2, kH - 1), glm::ivec2(1, 2)}) {
    glm::vec3 d = panorama(p.x, p.y), seen = glm::vec3(test::pixelAt(image, p.x, p.y));
    EXPECT_LE(glm::length(seen - (0.5f + 0.5f * d) * 255.0f), 3.0f)
        << "(" << p.x << ", " << p.y << ") sees " << seen.x << " " << seen.y << " " << seen.z;
  }
  EXPECT_EQ(test::pixelAt(image, 3 * kW / 4, kH / 2).x > 240, true) << "+x a quarter right";
}

// Catches the shader-toy extension's cube-map buffer (a file of mainCubemap on a channel of
// ::Type "CubeMap") drawn as a picture-sized pass read as a sampler2D, or warned about.
TEST_F(ShadertoyCubeTest, TheShaderToyExtensionsCubeMapBufferIsACubePass) {
  dir.write("cube.glsl",
            "void mainCubemap(out vec4 c, in vec2 p, in vec3 o, in vec3 d) {\n"
            "  c = vec4(0.5 + 0.5 * d, 1.0);\n}\n");
  std::string main = dir.write("main.glsl",
                               "#iChannel2 \"file://cube.glsl\"\n#iChannel2::Type \"CubeMap\"\n"
                               "void mainImage(out vec4 c, in vec2 p) {\n"
                               "  c = vec4(texture(iChannel2, vec3(0, 0, 1)).rgb, 1.0);\n}\n");
  auto spec = openScene(main);
  ASSERT_TRUE(spec) << spec.error().message;
  std::vector<std::string> warnings;
  auto up = test::uploadScene(**spec, kW, kH, warnings);
  ASSERT_TRUE(up) << up.error().message;
  EXPECT_TRUE(warnings.empty()) << warnings[0];
  ASSERT_EQ(up->scene.passes.size(), 2u);
  EXPECT_EQ(up->scene.passes[0].cube, 1024);
  up->renderer->render(up->scene);
  EXPECT_EQ(test::pixelAt(up->renderer->readback(), 5, 5), glm::ivec3(128, 128, 255));
}

}  // namespace
}  // namespace shadelab
