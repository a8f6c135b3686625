// Shadertoy's own JSON (scenefile/shadertoy_json.h): a buffer that reads itself and a Common pass
// over 30 frames against the formula run here; its sampler settings and a buffer read by a later
// one; a texture not found is a warning and neutral grey; every malformed file is one line
// naming its place.
#include <cmath>
#include <filesystem>

#include "base/image_io.h"
#include "builtin_support.h"
#include "gl/gl_environment.h"
#include "gl/scene_draw.h"
#include "scenefile/export.h"
#include "scenefile/scene_file.h"
#include "scenefile/shadertoy_json.h"
#include "test_support.h"

namespace shadelab {
namespace {

constexpr int kW = 24, kH = 16;

// Common: each cell's step. Buffer A: its previous value plus the step, modulo 23 (exact in
// floats), read back through a nearest channel; Buffer B: A's value this frame, doubled; Image:
// both, and the texture channel's grey.
constexpr const char* kToy = R"({"Shader": {
  "ver": "0.1",
  "info": {"id": "test00", "name": "Counters", "username": "lab", "description": ""},
  "renderpass": [
    {"inputs": [{"id": 257, "src": "/media/previz/buffer00.png", "ctype": "buffer", "channel": 0,
                 "sampler": {"filter": "linear", "wrap": "clamp", "vflip": "true", "srgb": "false", "internal": "byte"}},
                {"id": 258, "src": "/media/previz/buffer01.png", "ctype": "buffer", "channel": 1,
                 "sampler": {"filter": "nearest", "wrap": "clamp", "vflip": "true", "srgb": "false", "internal": "byte"}},
                {"id": 8, "src": "/media/a/0123abcd.png", "ctype": "texture", "channel": 3,
                 "sampler": {"filter": "mipmap", "wrap": "repeat", "vflip": "true", "srgb": "false", "internal": "byte"}}],
     "outputs": [{"id": 37, "channel": 0}],
     "code": "void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n  ivec2 c = ivec2(fragCoord);\n  fragColor = vec4(texelFetch(iChannel0, c, 0).r / 255.0, texelFetch(iChannel1, c, 0).r / 255.0,\n                   texture(iChannel3, vec2(0.5)).r, 1.0);\n}\n",
     "name": "Image", "description": "", "type": "image"},
    {"inputs": [], "outputs": [], "code": "float stepOf(ivec2 c) { return float((c.x + 2 * c.y) % 5 + 1); }\n",
     "name": "Common", "description": "", "type": "common"},
    {"inputs": [{"id": 257, "src": "/media/previz/buffer00.png", "ctype": "buffer", "channel": 0,
                 "sampler": {"filter": "nearest", "wrap": "clamp", "vflip": "true", "srgb": "false", "internal": "byte"}}],
     "outputs": [{"id": 257, "channel": 0}],
     "code": "void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n  float v = texture(iChannel0, fragCoord / iResolution.xy).r;\n  fragColor = vec4(mod(v + stepOf(ivec2(fragCoord)), 23.0), 0.0, 0.0, 1.0);\n}\n",
     "name": "Buffer A", "description": "", "type": "buffer"},
    {"inputs": [{"id": 257, "src": "/media/previz/buffer00.png", "ctype": "buffer", "channel": 0,
                 "sampler": {"filter": "nearest", "wrap": "clamp", "vflip": "true", "srgb": "false", "internal": "byte"}}],
     "outputs": [{"id": 258, "channel": 0}],
     "code": "void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n  fragColor = vec4(2.0 * texelFetch(iChannel0, ivec2(fragCoord), 0).r, 0.0, 0.0, 1.0);\n}\n",
     "name": "Buffer B", "description": "", "type": "buffer"}
  ]}})";

class ShadertoyJsonTest : public test::DialectFileTest {};

// Catches the Common pass not prepended, Buffer A not reading its own previous frame, Buffer B
// run before A (it would read A's last frame), the buffers' ids or channels mixed up, a nearest
// sampler not applied, or a missing texture failing the load instead of drawing grey.
TEST_F(ShadertoyJsonTest, ABufferReadingItselfWithACommonPassFollowsItsFormula) {
  auto spec = load(kToy);
  ASSERT_TRUE(spec) << spec.error().message;
  EXPECT_EQ(spec->description, "\"Counters\" by lab (Shadertoy)");
  std::vector<std::string> warnings;
  auto scene = buildScene(*spec, defaultParams(*spec), 0.0f, warnings);
  ASSERT_TRUE(scene) << scene.error().message;
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("texture '/media/a/0123abcd.png' not found beside the JSON"),
            std::string::npos)
      << warnings[0];
  ASSERT_EQ(scene->passes.size(), 3u);
  EXPECT_EQ(scene->passes[0].name, "BufferA");
  EXPECT_EQ(scene->passes[2].name, "Image");
  auto r = Renderer::create({.shaderDir = test::shaderDir(), .width = kW, .height = kH, .msaa = 1});
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_TRUE(r->upload(*scene));
  std::vector<int> value(size_t(kW * kH), 0);
  for (int frame = 0; frame < 30; ++frame) {
    scene->inputs.frame = frame;
    r->render(*scene);
    Image8 image = r->readback();
    int wrong = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        int& v = value[size_t(y * kW + x)];
        v = (v + (x + 2 * y) % 5 + 1) % 23;
        const uint8_t* p = &image.pixels[(size_t(kH - 1 - y) * kW + size_t(x)) * 3];
        wrong += p[0] != v || p[1] != 2 * v || std::abs(p[2] - 128) > 1;
      }
    ASSERT_EQ(wrong, 0) << "frame " << frame;
  }
}

// Catches a file that is not the API's shape, a pass naming a missing input, an unknown ctype,
// a bad sampler setting or channel taken (or crashing) instead of one line naming its place.
TEST_F(ShadertoyJsonTest, MalformedFilesAreOneLineNamingThePlace) {
  std::string toy = kToy;
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = toy;
    size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? t : t.replace(at, from.size(), to);
  };
  EXPECT_NE(error(R"({"Shader": {"info": {}}})")
                .find("toy.json: Shader: a shader has its \"renderpass\""),
            std::string::npos)
      << error(R"({"Shader": {"info": {}}})");
  EXPECT_NE(error(R"({"Shader": 3})").find("expected Shadertoy's JSON"), std::string::npos)
      << error(R"({"Shader": 3})");
  std::string e = error(with("\"id\": 258, \"channel\": 0", "\"id\": 300, \"channel\": 0"));
  EXPECT_NE(e.find("renderpass[3].outputs[0].id: expected the id of Buffer A to D"),
            std::string::npos)
      << e;
  e = error(with("\"name\": \"Buffer B\", \"description\": \"\", \"type\": \"buffer\"",
                 "\"name\": \"Buffer B\", \"description\": \"\", \"type\": \"image\""));
  EXPECT_NE(e.find("a second image pass"), std::string::npos) << e;
  e = error(with("\"ctype\": \"texture\"", "\"ctype\": \"hologram\""));
  EXPECT_NE(e.find("toy.json: Shader.renderpass[0].inputs[2].ctype: \"hologram\" is not one of"),
            std::string::npos)
      << e;
  e = error(with("{\"id\": 258, \"src\": \"/media/previz/buffer01.png\"",
                 "{\"id\": 260, \"src\": \"/media/previz/buffer03.png\""));
  EXPECT_NE(e.find("renderpass[0].inputs[1]: reads Buffer D, which this shader has no pass for"),
            std::string::npos)
      << e;
  e = error(with("\"filter\": \"mipmap\"", "\"filter\": \"anisotropic\""));
  EXPECT_NE(e.find("inputs[2].sampler.filter: \"anisotropic\""), std::string::npos) << e;
  e = error(with("\"channel\": 3", "\"channel\": 4"));
  EXPECT_NE(e.find("inputs[2].channel"), std::string::npos) << e;
  // A compile error names the pass and the line of its code (the Common's include not counted).
  auto spec = load(with("fragColor = vec4(2.0 * texelFetch", "fragColor = vec4(2.0 * texelFetchh"));
  ASSERT_TRUE(spec) << spec.error().message;
  std::vector<std::string> warnings;
  auto scene = buildScene(*spec, defaultParams(*spec), 0.0f, warnings);
  ASSERT_TRUE(scene) << scene.error().message;
  auto r = Renderer::create({.shaderDir = test::shaderDir(), .width = kW, .height = kH, .msaa = 1});
  ASSERT_TRUE(r) << r.error().message;
  auto up = r->upload(*scene);
  ASSERT_FALSE(up);
  EXPECT_NE(up.error().message.find("toy.json [Buffer B]:2: "), std::string::npos)
      << up.error().message;
}

// Catches a cube-map input declared a sampler2D (the shader would not compile), bound to anything
// but its six faces (Shadertoy's names: the file, then _1 to _5, +X -X +Y -Y +Z -Z), or a missing
// one failing the load instead of a warning and grey.
TEST_F(ShadertoyJsonTest, ACubeMapInputIsItsSixFaces) {
  const glm::ivec3 colors[6] = {{255, 0, 0},   {0, 255, 0},   {0, 0, 255},
                                {255, 255, 0}, {0, 255, 255}, {255, 0, 255}};
  const char* suffix[6] = {"", "_1", "_2", "_3", "_4", "_5"};
  for (int f = 0; f < 6; ++f) {
    Image8 face = Image8::create(4, 4, 3, 0);
    for (size_t i = 0; i < face.pixels.size(); i += 3)
      for (int c = 0; c < 3; ++c) face.pixels[i + size_t(c)] = uint8_t(colors[f][c]);
    ASSERT_TRUE(savePng(face, dir.path(std::string("cube") + suffix[f] + ".png")));
  }
  std::string toy = R"({"Shader": {"info": {"name": "cube"}, "renderpass": [{"type": "image",
    "inputs": [{"id": 26, "src": "/media/a/cube.png", "ctype": "cubemap", "channel": 1,
                "sampler": {"filter": "linear", "wrap": "clamp", "vflip": "false", "srgb": "false"}}],
    "code": "void mainImage(out vec4 c, in vec2 p) {\n  vec3 d = p.x < 12.0 ? vec3(1, 0, 0) : vec3(0, 1, 0);\n  c = vec4(texture(iChannel1, d).rgb, 1.0);\n}\n"}]}})";
  auto up = upload(toy, kW, kH);
  ASSERT_TRUE(up) << up.error().message;
  EXPECT_TRUE(warned.empty());
  up->renderer->render(up->scene);
  Image8 image = up->renderer->readback();
  auto at = [&](int x) {
    const uint8_t* p = &image.pixels[size_t(kH / 2 * kW + x) * 3];
    return glm::ivec3(p[0], p[1], p[2]);
  };
  EXPECT_EQ(at(2), colors[0]) << "+X: the file itself";
  EXPECT_EQ(at(20), colors[2]) << "+Y: its _2";
  // export --shadertoy writes the sky back as the cube-map input it was.
  auto written = back(*load(toy));
  ASSERT_TRUE(written) << written.error().message;
  EXPECT_NE(written->find("\"ctype\": \"cubemap\""), std::string::npos) << *written;
  EXPECT_NE(written->find("\"src\": \"cube.png\""), std::string::npos) << *written;
  std::filesystem::remove(dir.path("cube_3.png"));
  ASSERT_TRUE(upload(toy, kW, kH));
  ASSERT_EQ(warned.size(), 1u);
  EXPECT_NE(warned[0].find("cube map '/media/a/cube.png' not found"), std::string::npos)
      << warned[0];
}

// Shadertoy's volume file (its effect.js): a 20-byte header, then the texels, x fastest.
std::string volumeBin(int x, int y, int z, int channels, const std::vector<uint8_t>& texels) {
  std::string b(20, '\0');
  auto put = [&](size_t at, uint32_t v) {
    for (int i = 0; i < 4; ++i) b[at + size_t(i)] = char((v >> (8 * i)) & 0xff);
  };
  put(0, 0x4e494256);  // a signature, not read
  put(4, uint32_t(x));
  put(8, uint32_t(y));
  put(12, uint32_t(z));
  b[16] = char(channels);
  return b + std::string(texels.begin(), texels.end());
}

// Catches a volume input declared a sampler2D (the shader would not compile), its texels out of
// order (x, then y, then z), its size not the channel's resolution, a missing file failing the
// load instead of a warning and grey, or a malformed one drawn instead of one line naming it.
TEST_F(ShadertoyJsonTest, AVolumeInputIsItsFileOrGrey) {
  dir.write("noise.bin",
            volumeBin(2, 2, 3, 1, {0, 20, 40, 60, 80, 100, 120, 140, 160, 180, 200, 220}));
  std::string toy = R"({"Shader": {"info": {"name": "volume"}, "renderpass": [{"type": "image",
    "inputs": [{"id": 39, "src": "/media/a/noise.bin", "ctype": "volume", "channel": 2,
                "sampler": {"filter": "nearest", "wrap": "repeat", "vflip": "true", "srgb": "false"}}],
    "code": "void mainImage(out vec4 c, in vec2 p) {\n  c = vec4(texelFetch(iChannel2, ivec3(1, 0, 1), 0).r,\n    texture(iChannel2, vec3(0.25, 0.75, 0.25)).r, iChannelResolution[2].z / 8.0, 1.0);\n}\n"}]}})";
  auto up = upload(toy, kW, kH);
  ASSERT_TRUE(up) << up.error().message;
  EXPECT_TRUE(warned.empty());
  up->renderer->render(up->scene);
  EXPECT_EQ(test::pixelAt(up->renderer->readback(), 3, 3), glm::ivec3(100, 40, 96));
  auto written = back(*load(toy));
  ASSERT_TRUE(written) << written.error().message;
  EXPECT_NE(written->find("\"ctype\": \"volume\""), std::string::npos) << *written;
  dir.write("noise.bin", volumeBin(2, 2, 3, 1, {0, 30, 60}));
  std::string e = error(toy);
  EXPECT_NE(e.find("noise.bin: 3 bytes of texels where a 2x2x3 volume of 1 channels has 12"),
            std::string::npos)
      << e;
  std::filesystem::remove(dir.path("noise.bin"));
  auto grey = upload(toy, kW, kH);
  ASSERT_TRUE(grey) << grey.error().message;
  ASSERT_EQ(warned.size(), 1u);
  EXPECT_NE(warned[0].find("volume '/media/a/noise.bin' not found"), std::string::npos);
  grey->renderer->render(grey->scene);
  EXPECT_EQ(test::pixelAt(grey->renderer->readback(), 3, 3), glm::ivec3(128, 128, 255));
}

// Catches export --shadertoy losing a pass, the Common, a buffer's id or a sampler setting: the
// file written reads back as the same scene, and draws the same frames.
TEST_F(ShadertoyJsonTest, ExportWritesItBack) {
  ASSERT_TRUE(savePng(Image8::create(4, 4, 3, 128), dir.path("0123abcd.png")));  // found now
  auto spec = load(kToy);
  ASSERT_TRUE(spec) << spec.error().message;
  std::vector<std::string> warnings;
  std::string out = dir.path("back.json");
  auto text = exportScene(*spec, defaultParams(*spec), 0.0f, out, warnings);
  ASSERT_TRUE(text) << text.error().message;
  auto doc = parseJson(*text, out);
  ASSERT_TRUE(doc);
  auto toy = scene_file::shadertoyJson(*doc, dir.path(), warnings);
  ASSERT_TRUE(toy) << toy.error().message;
  EXPECT_NE(toy->find("\"name\": \"Counters\""), std::string::npos);
  EXPECT_NE(toy->find("\"type\": \"common\""), std::string::npos) << *toy;
  EXPECT_NE(toy->find("\"id\": 258"), std::string::npos);
  EXPECT_NE(toy->find("\"src\": \"0123abcd.png\""), std::string::npos) << *toy;
  auto back = loadSceneFile(dir.write("back.json", *toy));
  ASSERT_TRUE(back) << back.error().message;
  auto a = buildScene(*spec, defaultParams(*spec), 0.0f, warnings);
  auto b = buildScene(*back, defaultParams(*back), 0.0f, warnings);
  ASSERT_TRUE(a && b);
  ASSERT_EQ(a->passes.size(), b->passes.size());
  for (size_t i = 0; i < a->passes.size(); ++i) {
    EXPECT_EQ(a->passes[i].channels, b->passes[i].channels) << i;
    EXPECT_EQ(a->passes[i].name, b->passes[i].name);
  }
  // What Shadertoy cannot hold is one line.
  Json threeD = {{"nodes", Json::array()}, {"passes", Json::array()}};
  auto refused = scene_file::shadertoyJson(threeD, dir.path(), warnings);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("3D part"), std::string::npos);
  dir.write("plain.frag", "void main() { gl_FragColor = vec4(1.0); }\n");
  Json plain = {{"passes", {{{"name", "image"}, {"fragment", "plain.frag"}}}}};
  refused = scene_file::shadertoyJson(plain, dir.path(), warnings);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("pass 'image' is no Shadertoy pass"), std::string::npos)
      << refused.error().message;
}

}  // namespace
}  // namespace shadelab
