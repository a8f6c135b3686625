// `shadelab new-shader NAME`: a commented starter pair, NAME.vert and NAME.frag, that compiles
// and lights a surface with the scene's lights; and a scene file that shows it, NAME.json.
#include <filesystem>

#include <fmt/format.h>

#include "app/app.h"
#include "base/file.h"

namespace shadelab {

namespace {

namespace fs = std::filesystem;

constexpr const char* kVertex = R"(#version 330 core
// {name}.vert: the vertex stage. Model space in, world space and screen space out.
#include "common/blocks.glsl"  // shadelab's uniform blocks: ViewBlock, LightsBlock, MaterialBlock

layout(location = 0) in vec3 vPosition;  // model space
layout(location = 1) in vec3 vNormal;
layout(location = 2) in vec2 vUV;

uniform mat4 transform;      // model -> screen (clip space), set per draw
uniform mat4 toWorld;        // model -> world
uniform mat3 normalToWorld;  // for normals: the inverse transpose of toWorld

out vec4 worldPos;
out vec4 normal;
out vec2 uv;

void main() {{
  gl_Position = transform * vec4(vPosition, 1.0);
  worldPos = toWorld * vec4(vPosition, 1.0);
  normal = vec4(normalToWorld * vNormal, 0.0);
  uv = vUV;
  gl_ClipDistance[0] = dot(clipPlane, worldPos);  // keep: the mirror pass clips here
}}
)";

constexpr const char* kFragment = R"(#version 330 core
// {name}.frag: the fragment stage. Everything the renderer knows is in the blocks:
//   cameraPos, time, viewportSize                     (ViewBlock)
//   lights[i].position / .color / .specular, lightCount, ambient   (LightsBlock; colors are
//                                                       already times the scene's exposure)
//   materialColor, specularColor, shininess, ...      (MaterialBlock: the scene file's material)
#include "common/blocks.glsl"

in vec4 worldPos;  // world space, interpolated
in vec4 normal;
in vec2 uv;

uniform sampler2D pixels;  // the material's "texture" (white when it has none)
// A uniform with an annotation is a Param: a widget in the viewer, a --set key.
uniform float wrap;        // param 0 [0, 1] light wrapping around the terminator (0: Lambert)

out vec4 outputColor;

void main() {{
  vec3 N = normalize(normal.xyz) * (gl_FrontFacing ? 1.0 : -1.0);  // interpolation shortens it
  vec3 albedo = texture(pixels, uv).rgb * materialColor;
  vec3 color = ambient * albedo;
  for (int i = 0; i < lightCount; ++i) {{
    vec3 L = lights[i].position - worldPos.xyz;
    float dist = length(L);  // not L.length(): in GLSL that is 3, the component count
    L /= dist;
    float lit = max(0.0, (dot(N, L) + wrap) / (1.0 + wrap));
    color += albedo * lit * lights[i].color / (dist * dist);  // slide 27: 1/d^2
  }}
  outputColor = vec4(color, 1.0);  // linear light; the post pass encodes sRGB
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

Result<void> newShader(const std::string& path) {
  fs::path base(path);
  std::string name = base.filename().string();
  if (name.empty() || name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                             "0123456789_-") != std::string::npos)
    return makeError("new-shader '{}': a name of letters, digits, '_' and '-'", printable(path));
  std::error_code ec;
  if (!base.parent_path().empty() && !fs::is_directory(base.parent_path(), ec))
    return makeError("new-shader: folder '{}' does not exist", base.parent_path().string());
  const std::pair<const char*, const char*> files[] = {
      {".vert", kVertex}, {".frag", kFragment}, {".json", kScene}};
  for (auto [ext, text] : files)
    if (fs::exists(path + ext, ec))
      return makeError("new-shader: {}{} exists; it is left as it is", path, ext);
  for (auto [ext, text] : files)
    if (auto r =
            writeFileAtomic(path + ext, fmt::format(fmt::runtime(text), fmt::arg("name", name)));
        !r)
      return r.error();
  fmt::print("{0}.vert\n{0}.frag\n{0}.json   (try: shadelab view {0}.json)\n", path);
  return {};
}

}  // namespace

int runNewShader(const std::string& path) {
  return exitCode(newShader(path));
}

}  // namespace shadelab
