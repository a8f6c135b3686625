// Scene files without GL: what a file declares, how it builds and animates, and one clear line
// for every kind of bad file (syntax, unknown key, wrong type, missing file, duplicate node,
// out-of-range value, bad reference, bad annotation).
#include <gtest/gtest.h>

#include <cmath>

#include "base/file.h"
#include "base/image_io.h"
#include "base/shader_params.h"
#include "scenefile/scene_file.h"
#include "test_support.h"

namespace shadelab {
namespace {

// A minimal valid file with `extra` spliced in at the top level.
std::string scene(const std::string& extra = "") {
  return R"({)" + extra + R"(
  "meshes": {"ball": {"shape": "sphere", "slices": 8, "stacks": 4}},
  "materials": {"red": {"technique": "phong", "color": [0.8, 0.1, 0.1]}},
  "nodes": [{"name": "ball", "mesh": "ball", "material": "red", "translate": [1, 2, 3]}]
})";
}

Result<Scene> built(const std::string& text, const std::vector<std::string>& sets = {},
                    float t = 0.0f) {
  auto spec = parseSceneFile(text, "/nowhere/test.json");
  if (!spec) return spec.error();
  Params params = defaultParams(*spec);
  for (const std::string& s : sets)
    if (auto r = params.assign(s); !r) return r.error();
  std::vector<std::string> warnings;
  return buildScene(*spec, params, t, warnings);
}

std::string error(const std::string& text) {
  auto spec = parseSceneFile(text, "/nowhere/test.json");
  return spec ? std::string("(loaded)") : spec.error().message;
}

TEST(SceneFile, BuildsNodesMaterialsMeshesAndTheCommonParams) {
  auto s = built(scene(R"("camera": {"eye": [0, 3, 8], "fov": 0.7}, "exposure": 3,
                          "lights": [{"position": [1, 5, 1], "color": [4, 4, 4]}],)"));
  ASSERT_TRUE(s) << s.error().message;
  ASSERT_EQ(s->materials.size(), 1u);
  EXPECT_EQ(s->materials[0].technique, Technique::Phong);
  EXPECT_EQ(s->camera.eye, glm::vec3(0, 3, 8));
  EXPECT_FLOAT_EQ(s->camera.fovY, 0.7f);
  EXPECT_FLOAT_EQ(s->exposure, 3.0f);
  ASSERT_EQ(s->lights.size(), 1u);
  EXPECT_EQ(s->lights[0].position, glm::vec3(1, 5, 1));
  glm::mat4 world;
  ASSERT_TRUE(worldTransform(s->root, "ball", world));
  EXPECT_EQ(glm::vec3(world[3]), glm::vec3(1, 2, 3));
  // The camera and lights are Params as in a built-in scene.
  auto moved = built(scene(R"("lights": [{"position": [1, 5, 1]}],)"), {"light0.pos=2,6,1"});
  ASSERT_TRUE(moved);
  EXPECT_EQ(moved->lights[0].position, glm::vec3(2, 6, 1));
}

TEST(SceneFile, ParamsReachEveryValueThatNamesThem) {
  std::string text = R"({
    "params": [{"name": "tint", "type": "color", "default": [0.2, 0.4, 0.6], "min": 0, "max": 1},
               {"name": "lift", "type": "float", "default": 1.5, "min": 0, "max": 10}],
    "materials": {"m": {"color": "$tint"}},
    "meshes": {"cube": {"shape": "cube"}},
    "nodes": [{"name": "c", "mesh": "cube", "material": "m", "translate": [0, "$lift", 0]}]
  })";
  auto s = built(text, {"tint=1,0,0", "lift=4"});
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(s->materials[0].color, glm::vec3(1, 0, 0));
  glm::mat4 world;
  ASSERT_TRUE(worldTransform(s->root, "c", world));
  EXPECT_FLOAT_EQ(world[3].y, 4.0f);
  EXPECT_FALSE(built(text, {"lift=11"})) << "the Param's range holds";
}

TEST(SceneFile, AnimationSpinsOrbitsFacesAndInterpolatesKeyframes) {
  std::string text = R"({
    "meshes": {"cube": {"shape": "cube"}},
    "lights": [{"position": [4, 1, 0]}],
    "nodes": [{"name": "spinner", "translate": [1, 0, 0], "mesh": "cube"},
              {"name": "moon", "translate": [2, 0, 0], "mesh": "cube"},
              {"name": "eye", "translate": [0, 0, 0], "mesh": "cube"},
              {"name": "slider", "mesh": "cube"}],
    "animation": [
      {"node": "spinner", "spin": {"axis": [0, 1, 0], "speed": 2}},
      {"node": "moon", "orbit": {"axis": [0, 1, 0], "speed": 1.5707963}},
      {"node": "eye", "face": "moon"},
      {"lights": "all", "orbit": {"axis": [0, 1, 0], "speed": 3.1415927}},
      {"node": "slider", "keyframes": [{"time": 0, "translate": [0, 0, 0]},
                                       {"time": 2, "translate": [4, 0, 0]}], "loop": false}
    ]
  })";
  auto s = built(text, {}, 1.0f);
  ASSERT_TRUE(s) << s.error().message;
  glm::mat4 w;
  ASSERT_TRUE(worldTransform(s->root, "spinner", w));
  EXPECT_NEAR(w[0].x, std::cos(2.0f), 1e-5f) << "turned 2 rad about its own origin";
  EXPECT_NEAR(w[3].x, 1.0f, 1e-5f);
  ASSERT_TRUE(worldTransform(s->root, "moon", w));
  EXPECT_NEAR(w[3].x, 0.0f, 1e-4f) << "a quarter turn about y: (2, 0, 0) -> (0, 0, -2)";
  EXPECT_NEAR(w[3].z, -2.0f, 1e-4f);
  ASSERT_TRUE(worldTransform(s->root, "eye", w));
  glm::vec3 forward = glm::normalize(glm::vec3(w[2]));
  EXPECT_NEAR(forward.z, -1.0f, 1e-4f) << "+z points at the moon";
  EXPECT_NEAR(s->lights[0].position.x, -4.0f, 1e-4f) << "half a turn";
  ASSERT_TRUE(worldTransform(s->root, "slider", w));
  EXPECT_NEAR(w[3].x, 2.0f, 1e-5f) << "halfway between the keyframes";
  auto later = built(text, {}, 5.0f);
  ASSERT_TRUE(worldTransform(later->root, "slider", w));
  EXPECT_NEAR(w[3].x, 4.0f, 1e-5f) << "no loop: the last keyframe holds";
}

// Bad scene files, each with what its one-line error must say.
struct BadFile {
  std::string text, fragment;
};
const BadFile kBadFiles[] = {
    {"{\n  \"nodes\": [\n    {\"name\": \"a\",}\n  ]\n}", "test.json:3:18: malformed JSON"},
    {scene(R"("camra": {},)"), "unknown key \"camra\" (did you mean \"camera\"?)"},
    {R"({"nodes": [{"name": "a", "mesh": "nope"}]})", "nodes[0].mesh: no mesh named \"nope\""},
    {R"({"nodes": [{"name": "a", "translate": [0, "x", 0]}]})", "expected a number"},
    {R"({"nodes": [{"name": "a", "scale": true}]})", "expected [x, y, z], found a boolean"},
    {R"({"nodes": [{"name": "a"}, {"name": "a"}]})", "a second node named \"a\""},
    {R"({"passes": [{"name": "A", "fragment": "a.glsl", "channels": ["B"]}]})",
     "passes[0].channels[0]: no pass, texture or volume named \"B\" (or \"scene\", \"scene.depth\", "
     "\"environment\", \"keyboard\")"},
    {R"({"passes": [{"name": "A"}]})", "passes[0]: a pass names its \"fragment\" shader"},
    {R"({"passes": [{"name": "A", "fragment": "a"}, {"name": "A", "fragment": "b"}]})",
     "pass name \"A\": expected a new identifier"},
    {R"({"passes": [{"fragment": "a", "channels": ["scene", "scene", "scene", "scene", "scene"]}]})",
     "expected an array of at most 4 channels"},
    {R"({"materials": {"m": {"reflectivity": 2}}, "nodes": []})",
     "materials.m.reflectivity: 2 is out of range, expected 0 to 1"},
    {R"({"materials": {"m": {"technique": "phongg"}}, "nodes": []})",
     "\"phongg\" is not one of the choices (did you mean \"phong\"?)"},
    {R"({"textures": {"t": {"file": "missing.png"}}, "nodes": []})", "missing.png"},
    {R"({"materials": {"m": {"color": "$nope"}}, "nodes": []})", "\"$nope\" names no Param"},
    {R"({"materials": {"m": {"technique": "custom", "fragment": "none.frag"}}, "nodes": []})",
     "none.frag"},
    {R"({"materials": {"m": {"technique": "phong", "fragment": "x.frag"}}, "nodes": []})",
     "only a custom material has \"fragment\""},
    {R"({"animation": [{"node": "ghost", "spin": {}}], "nodes": []})", "no node named \"ghost\""},
    {R"({"lights": [{}, {}, {}, {}, {}, {}, {}, {}, {}], "nodes": []})", "at most 8"},
    {R"({"params": [{"name": "Bad Name", "type": "float", "default": 1}], "nodes": []})",
     "a Param name is letters, digits"},
    {R"({"params": [{"name": "exposure", "type": "float", "default": 1, "min": 0, "max": 2}],
           "nodes": []})",
     "is a common Param already"},
    {R"({"shadelab": 2, "nodes": []})", "version 1"},
    {R"({"nodes": {}})", "expected an array of nodes"},
    {"[1, 2", "malformed JSON"},
    // Found by scripts/fuzz scene: the JSON library throws another exception for these.
    {"{\n  \"exposure\": 66E666}", "test.json:2:15: malformed JSON: 66E666 is too large"},
    {R"({"lights": [{"type": "spot", "direction": [0, 0, 0]}], "nodes": []})",
     "a direction cannot be zero"},
    {R"({"lights": [{"type": "lamp"}], "nodes": []})", "\"lamp\" is not one of the choices"},
    {R"({"shadow_map": {"size": 8}, "nodes": []})", "shadow_map.size: 8 is out of range"},
    {R"({"shadow_map": {"samples": 0}, "nodes": []})", "shadow_map.samples: 0 is out of range"},
    {R"({"lights": [{"radius": -0.5}], "nodes": []})", "lights[0].radius: -0.5 is out of range"},
    {R"({"materials": {"m": {"technique": 3}}, "nodes": []})", "materials.m.technique"},
    {R"({"materials": {"m": {"technique": "fur", "cull_back_faces": true}}, "nodes": []})",
     "materials.m.cull_back_faces: a fur material culls its own shells"},
    {R"({"materials": {"m": {"cull_back_faces": 1}}, "nodes": []})", "materials.m.cull_back_faces"},
    {R"({"output": "display", "meshes": {"b": {"shape": "sphere"}},
           "nodes": [{"name": "ball", "mesh": "b"}]})",
     "output: node 'ball' draws with a built-in technique, which writes linear light"},
    {R"({"output": "display", "environment": {"intensity": 1}, "nodes": []})",
     "output: a scene with a sky writes linear light"},
    {R"({"output": "srgb", "nodes": []})", "\"srgb\" is not one of the choices"},
    {R"({"materials": {"m": {"brdf": "a.brdf", "fragment": "a.frag"}}, "nodes": []})",
     "materials.m.fragment: a material names a \"brdf\" or a \"fragment\", not both"},
    {R"({"materials": {"m": {"technique": "phong", "brdf": "a.brdf"}}, "nodes": []})",
     "materials.m.technique: a material with a \"brdf\" is custom"},
};

TEST(SceneFile, BadFilesAreOneLineNamingThePlace) {
  for (const BadFile& c : kBadFiles) {
    std::string e = error(c.text);
    EXPECT_NE(e.find(c.fragment), std::string::npos) << "got: " << e << "\nfor: " << c.text;
    EXPECT_EQ(e.find('\n'), std::string::npos) << "one line: " << e;
    EXPECT_EQ(e.find("/nowhere/test.json"), 0u) << "names the file first: " << e;
  }
}

// Catches an animation that could fail while posing (its error then dropped every frame): a
// Param it reads must keep every value it may take within the field's range, a keyframe's time
// is a number, and a zero axis is refused where it is written; within range, posing with any
// value the Params allow moves the node.
TEST(SceneFile, AnAnimationIsCheckedWholeWhenTheFileLoads) {
  const std::string node = R"("nodes": [{"name": "a"}, {"name": "b"}])";
  const struct {
    std::string body, fragment;
  } refused[] = {
      {R"("params": [{"name": "s", "type": "float", "default": 1, "min": -1e5, "max": 1e5}],
          "animation": [{"node": "a", "spin": {"speed": "$s"}}])",
       "animation[0].spin.speed: \"$s\" may be -100000 to 100000, and this value takes -10000 to "
       "10000"},
      {R"("params": [{"name": "k", "type": "float", "default": 1, "min": 0, "max": 2}],
          "animation": [{"node": "a", "keyframes": [{"time": "$k"}]}])",
       "a keyframe's time is a number"},
      {R"("animation": [{"node": "a", "swing": [{"axis": [0, 0, 0]}]}])", "the zero vector"},
      {R"("animation": [{"node": "a", "face": "nobody"}])", "no node named \"nobody\" to face"},
      {R"("animation": [{"node": "a", "spin": {}, "loop": false}])", "only \"keyframes\" take"},
      {R"("animation": [{"node": "a", "wave": {"w": {}}}])", "unknown key \"w\""},
  };
  for (const auto& c : refused) {
    std::string e = error("{" + c.body + ", " + node + "}");
    EXPECT_NE(e.find(c.fragment), std::string::npos) << "got: " << e;
  }
  // In range: the Param's extremes pose the node, through a rest transform that reads a Param too.
  const std::string fine = R"({"params": [
      {"name": "s", "type": "float", "default": 1, "min": -3, "max": 3},
      {"name": "at", "type": "vec3", "default": [1, 2, 3], "min": -5, "max": 5}],
    "nodes": [{"name": "a", "translate": "$at"}],
    "animation": [{"node": "a", "spin": {"speed": "$s"}, "time_scale": "$s"}]})";
  for (const char* set : {"s=-3", "s=3"}) {
    auto scene = built(fine, {set, "at=4,-5,0"}, 0.5f);
    ASSERT_TRUE(scene) << scene.error().message;
    glm::mat4 local = findNode(scene->root, "a")->local;
    EXPECT_EQ(glm::vec3(local[3]), glm::vec3(4, -5, 0)) << "the rest read from the Param";
    EXPECT_NEAR(local[0][0], std::cos(9.0f * 0.5f), 1e-5f) << set << ": turned by s * (t * s)";
  }
}

TEST(SceneFile, DeepNestingIsRefusedNotRecursedInto) {
  std::string text = R"({"nodes": [)";
  for (int i = 0; i < 270; ++i)
    text += R"({"name": "n)" + std::to_string(i) + R"(", "children": [)";
  for (int i = 0; i < 270; ++i) text += "]}";
  text += "]}";
  EXPECT_NE(error(text).find("nested deeper than 256"), std::string::npos) << error(text);
  std::string deep(100000, '[');
  EXPECT_NE(error(deep).find("nests deeper than 600"), std::string::npos)
      << "refused before the parser: " << error(deep);
}

TEST(ShaderParams, AnnotationsDeclareTypedRangedParams) {
  auto found = annotatedUniforms(R"(#version 330 core
uniform int bands;  // param 4 [1, 8] number of bands
uniform float gain; // param 0.5 [0, 2]
uniform bool rim;   // param true light the rim
uniform vec3 tint;  // color 1,0.5,0.25 a tint
uniform vec3 plain; // no annotation
uniform float other;
)",
                                 "toon.frag");
  ASSERT_TRUE(found) << found.error().message;
  ASSERT_EQ(found->size(), 4u);
  EXPECT_EQ((*found)[0].param.name, "bands");
  EXPECT_EQ((*found)[0].param.type, ParamType::Int);
  EXPECT_EQ(std::get<int>((*found)[0].param.value), 4);
  EXPECT_EQ((*found)[0].param.max, 8.0f);
  EXPECT_EQ((*found)[0].param.description, "number of bands");
  EXPECT_EQ((*found)[1].param.type, ParamType::Float);
  EXPECT_EQ((*found)[2].param.type, ParamType::Bool);
  EXPECT_EQ((*found)[3].param.type, ParamType::Color);
  EXPECT_EQ(std::get<glm::vec3>((*found)[3].param.value), glm::vec3(1, 0.5f, 0.25f));
  for (const char* bad :
       {"uniform float x; // param 9 [0, 1] outside", "uniform float x; // param 1 no range",
        "uniform int x; // param 1.5 [0, 4]", "uniform bool x; // param maybe",
        "uniform float x; // param 1 [2, 1]", "uniform float x; // color 1,1,1"}) {
    auto r = annotatedUniforms(std::string("// first line\n") + bad, "s.frag");
    ASSERT_FALSE(r) << bad;
    EXPECT_NE(r.error().message.find("s.frag:2: uniform x:"), std::string::npos)
        << r.error().message;
  }
}

}  // namespace
}  // namespace shadelab
