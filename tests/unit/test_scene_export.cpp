// `shadelab export` without GL: every built-in scene (and variants through its Params) written
// as a file loads as the same scene — node for node, bit for bit, posed at a time where its
// motion moves it — and writing the loaded file again gives the same text.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "base/file.h"
#include "scenefile/export.h"
#include "scenefile/recipe_json.h"
#include "scenefile/scene_file.h"
#include "test_support.h"

namespace shadelab {
namespace {

bool sameBits(const glm::mat4& a, const glm::mat4& b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// What a renderer sees of a texture (its name and recipe's paths aside).
void expectSameTexture(const Texture& a, const Texture& b, const std::string& where) {
  EXPECT_EQ(a.image, b.image) << where;
  EXPECT_EQ(a.srgb, b.srgb) << where;
  EXPECT_EQ(a.anisotropy, b.anisotropy) << where;
}

void expectSameMaterial(const Scene& sa, int ia, const Scene& sb, int ib, const std::string& at) {
  ASSERT_EQ(ia < 0, ib < 0) << at;
  if (ia < 0) return;
  Material a = sa.materials[size_t(ia)], b = sb.materials[size_t(ib)];
  for (auto [ta, tb] : {std::pair{&a.texture, &b.texture}, std::pair{&a.normalMap, &b.normalMap},
                        std::pair{&a.fur.strands, &b.fur.strands}}) {
    ASSERT_EQ(*ta < 0, *tb < 0) << at;
    if (*ta >= 0) expectSameTexture(sa.textures[size_t(*ta)], sb.textures[size_t(*tb)], at);
    *ta = *tb = -1;
  }
  EXPECT_EQ(a, b) << at << ": material fields differ";
}

void expectSameNode(const Scene& sa, const Node& a, const Scene& sb, const Node& b) {
  const std::string at = "node " + a.name;
  EXPECT_EQ(a.name, b.name);
  EXPECT_TRUE(sameBits(a.local, b.local)) << at << ": local transform differs";
  ASSERT_EQ(a.mesh < 0, b.mesh < 0) << at;
  if (a.mesh >= 0) {
    const Mesh &ma = sa.meshes[size_t(a.mesh)], &mb = sb.meshes[size_t(b.mesh)];
    EXPECT_TRUE(ma.positions == mb.positions && ma.normals == mb.normals && ma.uvs == mb.uvs &&
                ma.tangents == mb.tangents && ma.indices == mb.indices)
        << at << ": mesh data differs";
  }
  expectSameMaterial(sa, a.material, sb, b.material, at);
  ASSERT_EQ(a.children.size(), b.children.size()) << at;
  for (size_t i = 0; i < a.children.size(); ++i)
    expectSameNode(sa, a.children[i], sb, b.children[i]);
}

void expectSameScene(const Scene& a, const Scene& b) {
  expectSameNode(a, a.root, b, b.root);
  EXPECT_EQ(exposedLights(a.lights, a.exposure), exposedLights(b.lights, b.exposure));
  EXPECT_EQ(a.camera.eye, b.camera.eye);
  EXPECT_EQ(a.camera.target, b.camera.target);
  EXPECT_EQ(a.camera.up, b.camera.up);
  EXPECT_EQ(a.camera.fovY, b.camera.fovY);
  EXPECT_EQ(a.environment.faces, b.environment.faces);
  EXPECT_EQ(a.environment.intensity, b.environment.intensity);
  EXPECT_EQ(a.ambient, b.ambient);
  EXPECT_EQ(a.background, b.background);
  EXPECT_EQ(a.mirrorMethod, b.mirrorMethod);
  EXPECT_EQ(a.shadows, b.shadows);
  EXPECT_EQ(a.debugView, b.debugView);
  EXPECT_EQ(a.lagStep, b.lagStep);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.pastWorlds, b.pastWorlds) << "fur lag poses differ";
}

struct Case {
  std::string scene;
  std::vector<std::string> sets;
};

Params paramsOf(const SceneSpec& spec, const std::vector<std::string>& sets) {
  Params p = defaultParams(spec);
  for (const std::string& s : sets) EXPECT_TRUE(p.assign(s)) << s;
  return p;
}

std::vector<Case> cases() {
  std::vector<Case> all;
  for (const SceneSpec& d : builtinScenes()) all.push_back({d.name, {}});
  const std::string photo = test::dataPath("obj/checker.png");
  std::vector<Case> variants = {
      {"diffuse", {"floor.size=3", "teapot.color=0.2,0.5,0.7", "spin=2.5", "exposure=7"}},
      {"diffuse", {"floor.texture=" + photo, "teapot.texture=" + photo, "teapot.show=true"}},
      {"phong", {"shape=sphere", "count=2", "specular.model=blinn-phong", "orbit=0.5"}},
      {"phong", {"count=7", "light4.on=true", "shadows=true", "camera.fov=0.5"}},
      {"phong",
       {"light0.type=spot", "light0.direction=0.2,-1,0", "light0.angle=0.3", "light0.softness=0.5",
        "light1.type=directional", "light1.radius=0.05", "light2.radius=0.5", "shadow.samples=9"}},
      {"normalmap",
       {"normalmap.channels=2", "teapot.pattern=noise", "debug=tangents",
        "normalmap.decode=slide47", "normalmap.green=directx", "normalmap.strength=2.5"}},
      {"normalmap", {"normalmap.file=" + photo}},
      {"mirror", {"mirror.placement=wall", "mirror.method=texture", "mirror.fresnel=true"}},
      {"envmap",
       {"teapot.finish=glass", "sphere.finish=fresnel", "sky.sun=0.1,0.9,0.2", "sky.intensity=2",
        "teapot.gloss=40"}},
      {"fur", {"shape=sphere", "fur.shells=8", "fur.gravity=0.3", "fur.lag=0.1", "spin=-3"}},
      {"fur", {"floor.show=false", "fur.seed=7", "fur.density=0.3"}},
      {"scenegraph", {"speed=2", "target.radius=5"}},
  };
  all.insert(all.end(), variants.begin(), variants.end());
  return all;
}

TEST(SceneExport, EveryBuiltInSceneLoadsBackAsTheSameScene) {
  test::TempDir dir;
  const float t = 0.7f;  // the motion has moved everything it moves
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.scene + (c.sets.empty() ? "" : " --set " + c.sets.front() + " ..."));
    const SceneSpec* spec = findBuiltinScene(c.scene);
    ASSERT_TRUE(spec);
    Params params = paramsOf(*spec, c.sets);
    std::vector<std::string> warnings;
    auto text = exportScene(*spec, params, t, dir.path(c.scene + ".json"), warnings);
    ASSERT_TRUE(text) << text.error().message;
    auto file = parseSceneFile(*text, dir.path(c.scene + ".json"));
    ASSERT_TRUE(file) << file.error().message;
    auto original = buildScene(*spec, params, t, warnings);
    auto loaded = buildScene(*file, defaultParams(*file), t, warnings);
    ASSERT_TRUE(original && loaded);
    expectSameScene(*original, *loaded);
    EXPECT_TRUE(warnings.empty()) << warnings.front();
  }
}

TEST(SceneExport, WritingTheWrittenFileAgainIsAFixedPoint) {
  test::TempDir dir;
  for (const SceneSpec& spec : builtinScenes()) {
    SCOPED_TRACE(spec.name);
    std::vector<std::string> warnings;
    const std::string path = dir.path(spec.name + ".json");
    auto first = exportScene(spec, defaultParams(spec), 0.4f, path, warnings);
    ASSERT_TRUE(first) << first.error().message;
    auto file = parseSceneFile(*first, path);
    ASSERT_TRUE(file) << file.error().message;
    auto second = exportScene(*file, defaultParams(*file), 0.4f, path, warnings);
    ASSERT_TRUE(second) << second.error().message;
    EXPECT_EQ(*first, *second);
  }
}

TEST(SceneExport, TheMotionsParamsAreTheFilesToSet) {
  test::TempDir dir;
  std::vector<std::string> warnings;
  const SceneSpec& diffuse = *findBuiltinScene("diffuse");
  auto text =
      exportScene(diffuse, paramsOf(diffuse, {"spin=3"}), 0.0f, dir.path("d.json"), warnings);
  ASSERT_TRUE(text);
  auto file = parseSceneFile(*text, dir.path("d.json"));
  ASSERT_TRUE(file);
  Params p = defaultParams(*file);
  ASSERT_TRUE(p.has("spin"));
  EXPECT_EQ(p.get(FloatKey{"spin"}), 3.0f);  // the exported value is the file's default
  // --set on the file turns the teapot as --set on the built-in scene does.
  auto built = buildScene(diffuse, paramsOf(diffuse, {"spin=-1.5"}), 2.0f, warnings);
  auto fromFile = buildScene(*file, paramsOf(*file, {"spin=-1.5"}), 2.0f, warnings);
  ASSERT_TRUE(built && fromFile);
  expectSameScene(*built, *fromFile);
}

// Catches a built-in motion the file cannot say (then written posed, it stands still) or says
// with other numbers: the scenegraph's swinging joints, waving target and facing head, exported
// once, move as the built-in scene does at every time, under --set too, node for node, bit for bit.
TEST(SceneExport, TheScenegraphsJointsMoveAsTheBuiltInAtEveryTime) {
  test::TempDir dir;
  std::vector<std::string> warnings;
  const SceneSpec& scenegraph = *findBuiltinScene("scenegraph");
  auto text =
      exportScene(scenegraph, defaultParams(scenegraph), 0.0f, dir.path("s.json"), warnings);
  ASSERT_TRUE(text) << text.error().message;
  EXPECT_NE(text->find("\"swing\""), std::string::npos) << "written with its motion, not posed";
  auto file = parseSceneFile(*text, dir.path("s.json"));
  ASSERT_TRUE(file) << file.error().message;
  for (const std::vector<std::string>& sets :
       {std::vector<std::string>{}, std::vector<std::string>{"speed=2.5", "target.radius=4"}})
    for (float t : {0.0f, 0.7f, 1.3f, 5.1f, 12.4f}) {
      SCOPED_TRACE(fmt::format("t = {}, {} Params set", t, sets.size()));
      auto built = buildScene(scenegraph, paramsOf(scenegraph, sets), t, warnings);
      auto loaded = buildScene(*file, paramsOf(*file, sets), t, warnings);
      ASSERT_TRUE(built && loaded);
      expectSameScene(*built, *loaded);
    }
}

TEST(SceneExport, SceneFilesExportToo) {
  test::TempDir dir;
  for (const char* example :
       {"examples/toon.json", "examples/slide23.json", "examples/scene-w.json"}) {
    SCOPED_TRACE(example);
    auto spec = loadSceneFile(test::sourcePath(example));
    ASSERT_TRUE(spec) << spec.error().message;
    std::vector<std::string> warnings;
    auto text = exportScene(*spec, paramsOf(*spec, {}), 1.3f, dir.path("x.json"), warnings);
    ASSERT_TRUE(text) << text.error().message;
    auto file = parseSceneFile(*text, dir.path("x.json"));
    ASSERT_TRUE(file) << file.error().message;
    auto a = buildScene(*spec, defaultParams(*spec), 1.3f, warnings);
    auto b = buildScene(*file, defaultParams(*file), 1.3f, warnings);
    ASSERT_TRUE(a && b);
    expectSameScene(*a, *b);
  }
}

TEST(SceneExport, AModelsMeshIsRefusedByNodeNotWrittenWrong) {
  test::TempDir dir;
  const SceneSpec& diffuse = *findBuiltinScene("diffuse");
  std::vector<std::string> warnings;
  auto text = exportScene(diffuse, paramsOf(diffuse, {"mesh=" + test::dataPath("obj/cube.obj")}),
                          0.0f, dir.path("m.json"), warnings);
  ASSERT_FALSE(text);
  EXPECT_NE(text.error().message.find("mesh comes from a model file"), std::string::npos)
      << text.error().message;
  EXPECT_EQ(text.error().message.find('\n'), std::string::npos);
}

TEST(SceneExport, FloatsAreWrittenSoTheyReadBackExactly) {
  for (float f : {0.1f, 1.0f / 3.0f, 0.7f, 1e-7f, -2.5e-3f, 3.4e38f, 1.17549435e-38f, 1e-45f, -0.0f,
                  16777217.0f, 0.55f, 123456.789f}) {
    OrderedJson j = scene_file::floatJson(f);
    float back = float(j.get<double>());
    EXPECT_EQ(std::memcmp(&back, &f, sizeof f), 0) << f << " written as " << j.dump();
  }
  EXPECT_EQ(scene_file::floatJson(0.8f).dump(), "0.8");
  EXPECT_EQ(scene_file::floatJson(4.0f).dump(), "4");
}

TEST(SceneExport, EveryRecipeReadsBackAsWritten) {
  const MeshRecipe meshes[] = {
      TeapotDesc{.subdivisions = 5},
      PlaneDesc{.halfSize = 2.5f, .uvRepeat = 0.3f, .subdivisions = 4},
      SphereDesc{.radius = 0.25f, .slices = 7, .stacks = 5}, CubeDesc{.halfSize = 0.1f},
      TorusDesc{.majorRadius = 2, .minorRadius = 0.5f, .majorSegments = 9, .minorSegments = 5}};
  for (const MeshRecipe& r : meshes) {
    OrderedJson j = scene_file::writeMeshRecipe(r);
    Json plain = Json::parse(j.dump());
    auto back = scene_file::meshRecipe(JsonValue(plain, "t.json", nullptr));
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_EQ(*back, r) << j.dump();
  }
  const TextureRecipe textures[] = {
      WoodDesc{
          .size = 64, .planks = 3, .grainLines = 2.5f, .light = {0.9f, 0.8f, 0.7f}, .seed = 44},
      CheckerDesc{.size = 16, .squares = 2, .a = {1, 0, 0}},
      BrickDesc{.size = 32, .rows = 3, .perRow = 2, .mortar = 0.1f, .bevel = 0.2f, .seed = 8},
      NormalMapDesc{.height = RivetDesc{.size = 32, .perSide = 2, .radius = 0.1f, .seed = 4},
                    .depth = 3.5f,
                    .channels = 2},
      NormalMapDesc{.height = NoiseDesc{.size = 16, .cells = 2, .seed = 6}, .depth = 9},
      NormalMapDesc{.height = BrickDesc{.rows = 5}},
      StrandDesc{.size = 32, .density = 0.25f, .seed = 12},
      ImageFileDesc{.path = "images/x.png", .channels = 2}};
  static const char* const kExtra[] = {"srgb", "anisotropy"};
  for (const TextureRecipe& r : textures) {
    OrderedJson j = scene_file::writeTextureRecipe(r, [](const std::string& p) { return p; });
    Json plain = Json::parse(j.dump());
    auto back = scene_file::textureRecipe(JsonValue(plain, "t.json", nullptr), kExtra);
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_EQ(*back, r) << j.dump();
  }
  SkyDesc sky{.size = 32, .zenith = {0, 0, 1}, .sunDirection = {0, 1, 0}, .sunRadius = 0.1f};
  Json plain = Json::parse(scene_file::writeSkyRecipe(sky).dump());
  auto back = scene_file::skyRecipe(JsonValue(plain, "t.json", nullptr), kExtra);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(*back, sky);
}

}  // namespace
}  // namespace shadelab
