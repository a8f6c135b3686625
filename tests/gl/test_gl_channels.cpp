// A pass's channels with Shadertoy's sampler settings (scenefile/pass_channels.h): a Game of
// Life read through a nearest, repeated channel stays exact over 30 frames against its rule run
// here; filter, wrap, vflip and a buffer's mipmaps each do what they say; a bad setting is one
// line naming its place; export writes the settings back.
#include <cstdio>

#include "base/image_io.h"
#include "builtin_support.h"
#include "gl/gl_environment.h"
#include "gl/scene_draw.h"
#include "scenefile/export.h"
#include "scenefile/scene_file.h"
#include "test_support.h"

namespace shadelab {
namespace {

constexpr int kW = 40, kH = 24;

// The Game of Life's rule on a torus of kW x kH cells, and its first frame: what the shaders
// below compute, written again here.
using Grid = std::vector<int>;
Grid seed() {
  Grid g(size_t(kW * kH));
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) g[size_t(y * kW + x)] = (((x * 37 + y * 91) ^ (x * y)) % 7) < 2;
  return g;
}
Grid step(const Grid& g) {
  Grid next(g.size());
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      int n = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          if (dx || dy) n += g[size_t(((y + dy + kH) % kH) * kW + (x + dx + kW) % kW)];
      int alive = g[size_t(y * kW + x)];
      next[size_t(y * kW + x)] = n == 3 || (alive && n == 2);
    }
  return next;
}

// The buffer sums its eight neighbours as a Shadertoy Game of Life does, by filtered reads at
// the texel centres (`texture`, not texelFetch): exact only where the channel is nearest; the
// edges wrap only where the channel repeats.
constexpr const char* kLife = R"(
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  ivec2 c = ivec2(fragCoord);
  if (iFrame == 0) {
    fragColor = vec4((((c.x * 37 + c.y * 91) ^ (c.x * c.y)) % 7) < 2 ? 1.0 : 0.0);
    return;
  }
  float n = 0.0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      if (dx != 0 || dy != 0) n += texture(iChannel0, (fragCoord + vec2(dx, dy)) / iResolution.xy).r;
  float alive = texture(iChannel0, fragCoord / iResolution.xy).r;
  fragColor = vec4(n == 3.0 || (alive == 1.0 && n == 2.0) ? 1.0 : 0.0);
}
)";
constexpr const char* kShow = R"(
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  fragColor = vec4(texelFetch(iChannel0, ivec2(fragCoord), 0).rrr, 1.0);
}
)";

class ChannelTest : public test::GlTest {
 protected:
  // A scene file of passes (`passes`: its "passes" array) beside the shaders written so far.
  Result<SceneSpec> load(const std::string& passes, const std::string& extra = "") {
    std::string text = "{\"shadelab\": 1, " + extra + "\"passes\": " + passes + "}";
    return parseSceneFile(text, dir.write("scene.json", text));
  }
  // Cell (x, y) from the bottom left: alive where the picture is white.
  static int cell(const Image8& image, int x, int y) {
    return image.pixels[(size_t(image.height - 1 - y) * size_t(image.width) + size_t(x)) * 3] > 127;
  }
  test::TempDir dir;
};

// Catches the channel's filter or wrap not applied (llvmpipe's bilinear weights make a sum of
// eight texels 2.9999996, and a birth is missed; clamped edges are no torus), or the buffer not
// reading its own previous frame.
TEST_F(ChannelTest, AGameOfLifeWithANearestChannelStaysExact) {
  dir.write("life.glsl", kLife);
  dir.write("show.glsl", kShow);
  auto spec = load(R"([
    {"name": "A", "fragment": "life.glsl",
     "channels": [{"source": "A", "filter": "nearest", "wrap": "repeat"}]},
    {"name": "image", "fragment": "show.glsl", "channels": ["A"]}])");
  ASSERT_TRUE(spec) << spec.error().message;
  std::vector<std::string> warnings;
  auto up = test::uploadScene(*spec, kW, kH, warnings);
  ASSERT_TRUE(up) << up.error().message;
  Scene* scene = &up->scene;
  Renderer* r = up->renderer.get();
  Grid expected = seed();
  int alive = 0;
  for (int frame = 0; frame < 30; ++frame) {
    if (frame > 0) expected = step(expected);
    scene->inputs.frame = frame;
    r->render(*scene);
    Image8 image = r->readback();
    int wrong = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) wrong += cell(image, x, y) != expected[size_t(y * kW + x)];
    ASSERT_EQ(wrong, 0) << "frame " << frame << ": cells unlike the rule's";
    if (frame == 29)
      for (int v : expected) alive += v;
  }
  EXPECT_GT(alive, 10) << "the pattern died out: it tests nothing";
}

// Catches filter, wrap or vflip ignored on a texture channel: one texture read four ways.
TEST_F(ChannelTest, FilterWrapAndVflipAreTheChannelsOwn) {
  dir.write("four.glsl", R"(
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec2 uv = vec2(0.25, fragCoord.y / iResolution.y);
  fragColor = vec4(texture(iChannel0, uv).r, texture(iChannel1, vec2(1.5, uv.y)).r,
                   texture(iChannel2, vec2(1.25, uv.y)).r, 1.0);
}
)");
  // A texture 2 wide: red 0 in its left column, 1 in its right; rows 0 (top) to 23 shaded.
  Image8 image = Image8::create(2, kH, 3, 0);
  for (int y = 0; y < kH; ++y) {
    image.pixels[size_t(y * 2 + 1) * 3] = 255;
    image.pixels[size_t(y * 2) * 3 + 1] = uint8_t(y * 10);
  }
  std::string png = dir.path("stripes.png");
  ASSERT_TRUE(savePng(image, png));
  auto spec = load(R"([{"name": "image", "fragment": "four.glsl", "channels": [
      {"source": "t", "filter": "nearest"}, {"source": "t", "filter": "linear", "wrap": "repeat"},
      {"source": "t", "filter": "nearest", "wrap": "clamp"}]}])",
                   R"("textures": {"t": {"file": "stripes.png", "srgb": false}}, )");
  ASSERT_TRUE(spec) << spec.error().message;
  std::vector<std::string> warnings;
  auto up = test::uploadScene(*spec, kW, kH, warnings);
  ASSERT_TRUE(up) << up.error().message;
  Scene* scene = &up->scene;
  Renderer* r = up->renderer.get();
  r->render(*scene);
  Image8 out = r->readback();
  const uint8_t* p = &out.pixels[size_t(kH / 2 * kW) * 3];
  EXPECT_EQ(p[0], 0) << "nearest at u = 0.25: the left texel, unblended";
  EXPECT_NEAR(p[1], 128, 2) << "linear at u = 1.5, repeated: between the two texels";
  EXPECT_EQ(p[2], 255) << "nearest at u = 1.25, clamped: the right edge";
}

// Catches vflip ignored (the texture upright either way) or a buffer's mipmaps not made.
TEST_F(ChannelTest, VflipAndABuffersMipmaps) {
  dir.write("rows.glsl", R"(
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  fragColor = vec4(texelFetch(iChannel0, ivec2(0, 0), 0).g, texelFetch(iChannel1, ivec2(0, 0), 0).g, 0.0, 1.0);
}
)");
  Image8 image = Image8::create(1, 2, 3, 0);
  image.pixels[1] = 200;  // the top row's green
  ASSERT_TRUE(savePng(image, dir.path("two.png")));
  dir.write("checker.glsl", R"(
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  ivec2 c = ivec2(fragCoord);
  fragColor = vec4(float((c.x + c.y) % 2));
}
)");
  dir.write("blur.glsl", R"(
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  fragColor = vec4(textureLod(iChannel0, vec2(0.5), 2.0).r, textureLod(iChannel1, vec2(0.5), 2.0).r,
                   0.0, 1.0);
  if (fragCoord.y < 1.0) fragColor = texture(iChannel2, vec2(0.5));
}
)");
  auto spec = load(R"([
    {"name": "rows", "fragment": "rows.glsl", "channels": [{"source": "t", "vflip": false}, "t"]},
    {"name": "C", "fragment": "checker.glsl"},
    {"name": "image", "fragment": "blur.glsl",
     "channels": [{"source": "C", "filter": "mipmap"}, {"source": "C", "filter": "nearest"}, "rows"]}])",
                   R"("textures": {"t": {"file": "two.png", "srgb": false}}, )");
  ASSERT_TRUE(spec) << spec.error().message;
  std::vector<std::string> warnings;
  auto up = test::uploadScene(*spec, kW, kH, warnings);
  ASSERT_TRUE(up) << up.error().message;
  Scene* scene = &up->scene;
  Renderer* r = up->renderer.get();
  r->render(*scene);
  Image8 out = r->readback();
  const uint8_t* bottom = &out.pixels[size_t((kH - 1) * kW) * 3];
  EXPECT_EQ(bottom[0], 200) << "vflip off: the image's row 0 (its top) at texel row 0";
  EXPECT_EQ(bottom[1], 0) << "a bare texture channel is upright: its bottom row at row 0";
  const uint8_t* middle = &out.pixels[size_t(kH / 2 * kW) * 3];
  EXPECT_NEAR(middle[0], 128, 3) << "a mipmapped buffer's level 2 averages the checker";
  EXPECT_TRUE(middle[1] == 0 || middle[1] == 255) << "without mipmaps, level 0: a cell";
}

// Catches a bad sampler setting taken (or crashing) instead of one line naming its place, and
// export dropping the settings.
TEST_F(ChannelTest, BadSettingsAreOneLineAndExportWritesThemBack) {
  dir.write("show.glsl", kShow);
  auto bad = [&](const std::string& channel) {
    auto r = load(R"([{"name": "image", "fragment": "show.glsl", "channels": [)" + channel + "]}]");
    return r ? std::string("(no error)") : r.error().message;
  };
  EXPECT_NE(bad(R"({"source": "image", "filter": "bilinear"})")
                .find("passes[0].channels[0].filter: \"bilinear\": expected \"nearest\" or "
                      "\"linear\" or \"mipmap\""),
            std::string::npos)
      << bad(R"({"source": "image", "filter": "bilinear"})");
  EXPECT_NE(bad(R"({"source": "image", "wrap": "mirror"})").find("\"mirror\": expected \"clamp\""),
            std::string::npos);
  EXPECT_NE(bad(R"({"filter": "nearest"})").find("names its \"source\""), std::string::npos);
  EXPECT_NE(bad(R"({"source": "image", "flip": true})").find("flip"), std::string::npos);
  EXPECT_NE(bad(R"({"source": "B"})").find("no pass, texture or volume named \"B\""),
            std::string::npos);
  EXPECT_NE(bad(R"({"source": "image", "vflip": "yes"})").find("vflip"), std::string::npos);

  auto spec = load(R"([{"name": "image", "fragment": "show.glsl",
      "channels": [{"source": "image", "filter": "nearest", "wrap": "repeat"}, "image"]}])");
  ASSERT_TRUE(spec) << spec.error().message;
  std::vector<std::string> warnings;
  auto text = exportScene(*spec, defaultParams(*spec), 0.0f, dir.path("out.json"), warnings);
  ASSERT_TRUE(text) << text.error().message;
  EXPECT_NE(
      text->find(
          R"("channels": [{"source": "image", "filter": "nearest", "wrap": "repeat"}, "image"])"),
      std::string::npos)
      << *text;
}

}  // namespace
}  // namespace shadelab
