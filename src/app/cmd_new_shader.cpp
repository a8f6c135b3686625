// `shadelab new-shader NAME`: a commented starter pair, NAME.vert and NAME.frag, that compiles
// and lights a surface with the scene's lights; and a scene file that shows it, NAME.json.
#include <filesystem>

#include <fmt/format.h>

#include "app/app.h"
#include "app/exercises.h"
#include "base/file.h"

namespace shadelab {

namespace {

namespace fs = std::filesystem;

constexpr const char* kVertex = R"(#version 330 core
// {name}.vert: the vertex stage. Model space in, world space and screen space out, under the
// names the surface entry point (common/entry.glsl) reads. Without this file the material gets
// shaders/surface.vert, which writes the same and the tangent frame too.
#include "common/blocks.glsl"  // shadelab's uniform blocks and named values (common/abi.h)

layout(location = SHADELAB_ATTRIBUTE_POSITION) in vec3 vPosition;  // model space
layout(location = SHADELAB_ATTRIBUTE_NORMAL) in vec3 vNormal;
layout(location = SHADELAB_ATTRIBUTE_UV) in vec2 vUV;
layout(location = SHADELAB_ATTRIBUTE_COLOR) in vec4 vColor;  // white where the mesh has none

uniform mat4 transform;      // model -> screen (clip space), set per draw
uniform mat4 toWorld;        // model -> world
uniform mat3 normalToWorld;  // for normals: the inverse transpose of toWorld

out vec4 worldPos;
out vec4 normal;
out vec2 uv;
out vec4 vertexColor;

void main() {{
  gl_Position = transform * vec4(vPosition, 1.0);
  worldPos = toWorld * vec4(vPosition, 1.0);
  normal = vec4(normalToWorld * vNormal, 0.0);
  uv = vUV;
  vertexColor = vColor;
  gl_ClipDistance[0] = dot(clipPlane, worldPos);  // keep: the mirror pass clips here
}}
)";

constexpr const char* kFragment = R"(#version 330 core
// {name}.frag: a brdf on shadelab's surface entry point (common/entry.glsl). Its main() builds
// the Surface s (s.position, s.normal facing the viewer, s.view toward the eye, s.uv, s.albedo:
// the texture times the material's color), starts from the ambient light, and for every light
// that is on — point, spot or directional, with its cone and shadow — adds
//   brdf(s, l) / l.d2 * l.cone * l.visibility
// (l.L: unit, toward the light; l.color, l.specular: its intensities, exposure included).
// Hooks, each enabled by a #define before the include: SHADELAB_SURFACE_HOOK (surface(inout
// Surface s)), SHADELAB_AMBIENT_HOOK (ambientLight(s)), SHADELAB_OUTPUT_HOOK (shade(s, lit)).
// Everything else the renderer knows is in the blocks: cameraPos, time (ViewBlock);
// materialColor, specularColor, shininess, ... (MaterialBlock: the scene file's material).
#include "common/entry.glsl"

// A uniform with an annotation is a Param: a widget in the viewer, a --set key.
uniform float wrap;  // param 0 [0, 1] light wrapping around the terminator (0: Lambert)

vec3 brdf(Surface s, LightSample l) {{
  float lit = max(0.0, (dot(s.normal, l.L) + wrap) / (1.0 + wrap));
  return s.albedo * lit * l.color;  // linear light; the entry point divides by d^2 (slide 27)
}}
)";

constexpr const char* kScene = R"({{
  "shadelab": 1,
  "description": "{name}: a teapot on a floor, drawn with {name}.vert and {name}.frag",
  "camera": {{"eye": [0, 2.6, 4.2], "target": [0, 0.7, 0]}},
  "exposure": 5,
  "lights": [{{"position": [2, 6, 3], "color": [10, 10, 8]}}],
  "textures": {{"wood": {{"procedural": "wood"}}}},
  "materials": {{
    "mine": {{"technique": "custom", "vertex": "{name}.vert", "fragment": "{name}.frag",
             "trace_as": "diffuse", "color": [0.8, 0.5, 0.3]}},
    "floor": {{"technique": "custom", "vertex": "{name}.vert", "fragment": "{name}.frag",
              "trace_as": "diffuse", "texture": "wood"}}
  }},
  "meshes": {{"teapot": {{"shape": "teapot"}}, "floor": {{"shape": "plane", "half_size": 8, "uv_repeat": 1.6}}}},
  "nodes": [
    {{"name": "floor", "mesh": "floor", "material": "floor"}},
    {{"name": "teapot", "mesh": "teapot", "material": "mine", "scale": 0.5}}
  ],
  "animation": [{{"node": "teapot", "spin": {{"axis": [0, 1, 0], "speed": 1}}}}]
}}
)";

// An exercise scene's teapot spinning (fur's shells trail it).
constexpr const char* kSpin =
    ",\n  \"animation\": [{\"node\": \"teapot\", \"spin\": {\"axis\": [0, 1, 0], \"speed\": 1}}]";

// The exercise's scene: the starter's teapot on a floor, traced as its technique.
constexpr const char* kExerciseScene = R"({{
  "shadelab": 1,
  "description": "{name}: exercise {technique} (slides {slides}); shadelab check {name}.frag{vertexArg} --as {technique} --lecture",
  "camera": {{"eye": [0, 2.6, 4.2], "target": [0, 0.7, 0]}},
  "exposure": 1,
  "ambient": [0.03, 0.03, 0.04],
  "lights": [{{"position": [2, 4, 3], "color": [10, 10, 8]}}],
  {scene}
  "materials": {{
{materials}
  }},
  "meshes": {{"teapot": {{"shape": "teapot"}}, "floor": {{"shape": "plane", "half_size": 8, "uv_repeat": 1.6}}}},
  "nodes": [
    {{"name": "floor", "mesh": "floor", "material": "floor"}},
    {{"name": "teapot", "mesh": "teapot", "material": "mine", "scale": 0.5}}
  ]{animation}
}}
)";

// Its materials: the starter as a custom material traced as the technique, on the teapot and
// the floor.
constexpr const char* kExerciseMaterials =
    R"(    "mine": {{"technique": "custom",{vertexField} "fragment": "{name}.frag", {material}
             "trace_as": "{technique}", "color": [0.8, 0.5, 0.3], "specular": [0.5, 0.5, 0.5],
             "shininess": 24}},
    "floor": {{"technique": "custom",{vertexField} "fragment": "{name}.frag",
              "trace_as": "{technique}", "texture": "wood"}})";

Result<void> newShader(const std::string& path, const std::string& exercise) {
  fs::path base(path);
  std::string name = base.filename().string();
  if (name.empty() || name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                             "0123456789_-") != std::string::npos)
    return makeError("new-shader '{}': a name of letters, digits, '_' and '-'", printable(path));
  std::error_code ec;
  if (!base.parent_path().empty() && !fs::is_directory(base.parent_path(), ec))
    return makeError("new-shader: folder '{}' does not exist", base.parent_path().string());
  std::vector<std::pair<const char*, const char*>> files = {
      {".vert", kVertex}, {".frag", kFragment}, {".json", kScene}};
  const Exercise* chosen = nullptr;
  if (!exercise.empty()) {
    std::string names;
    for (const Exercise& e : exercises()) {
      names += (names.empty() ? "" : ", ") + std::string(e.technique);
      if (exercise == e.technique) chosen = &e;
    }
    if (!chosen)
      return makeError("--exercise '{}': expected one of {}", printable(exercise), names);
    files = {{".frag", chosen->fragment}, {".json", kExerciseScene}};
    if (*chosen->vertex) files.insert(files.begin(), {".vert", chosen->vertex});
  }
  for (auto [ext, text] : files)
    if (fs::exists(path + ext, ec))
      return makeError("new-shader: {}{} exists; it is left as it is", path, ext);
  bool vertex = !chosen || *chosen->vertex;
  std::string vertexField = vertex ? " \"vertex\": \"" + name + ".vert\"," : "";
  std::string materials =
      chosen ? fmt::format(fmt::runtime(chosen->materials ? chosen->materials : kExerciseMaterials),
                           fmt::arg("name", name), fmt::arg("technique", chosen->technique),
                           fmt::arg("material", chosen->material),
                           fmt::arg("vertexField", vertexField))
             : "";
  for (auto [ext, text] : files) {
    std::string body =
        fmt::format(fmt::runtime(text), fmt::arg("name", name), fmt::arg("materials", materials),
                    fmt::arg("animation", chosen && chosen->spins ? kSpin : ""),
                    fmt::arg("technique", chosen ? chosen->technique : ""),
                    fmt::arg("slides", chosen ? chosen->slides : ""),
                    fmt::arg("vertexArg", vertex ? " --vertex " + name + ".vert" : ""),
                    fmt::arg("material", chosen ? chosen->material : ""),
                    fmt::arg("scene", chosen && *chosen->scene
                                          ? chosen->scene
                                          : R"("textures": {"wood": {"procedural": "wood"}},)"),
                    fmt::arg("vertexField", vertexField));
    if (auto r = writeFileAtomic(path + ext, body); !r) return r.error();
  }
  for (auto [ext, text] : files) fmt::print("{}{}\n", path, ext);
  if (chosen)
    fmt::print(
        "(exercise {}: write the TODOs; shadelab check {}.frag{} --as {} --lecture says "
        "what is missing)\n",
        chosen->technique, path, vertex ? " --vertex " + path + ".vert" : "", chosen->technique);
  else
    fmt::print("(try: shadelab view {}.json)\n", path);
  return {};
}

}  // namespace

int runNewShader(const std::string& path, const std::string& exercise) {
  return exitCode(newShader(path, exercise));
}

}  // namespace shadelab
