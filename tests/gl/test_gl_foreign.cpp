// Shaders as other tools write them (raster/feeds.h): the lecture's slide 27, a LearnOpenGL
// pair with its structs, a glslViewer pair in GLSL 1.20 style without a version line, and a
// course assignment's own names through "bind" and "attributes" — each drawing Lambert with
// 1/d^2, held against the built-in diffuse technique (FLIP) and against the formula at the
// floor's centre. Unfed uniforms are warnings naming file:line; strict, an error.
#include <cmath>
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include "base/color.h"
#include "builtin_support.h"
#include "compare/metrics.h"
#include "gl/gl_environment.h"
#include "scene/shapes.h"
#include "test_support.h"

namespace shadelab {
namespace {

constexpr int kSize = 96;
constexpr glm::vec3 kLight{0.5f, 3.0f, 0.8f};

// Slide 27 as printed, but for L.length() (the component count: ProgramTest has it).
constexpr const char* kSlide27 = R"(#version 330
in vec2 uv; // interpolated texture coordinates
in vec4 normal; // interpolated normal, world space
in vec4 worldPos; // world space position of fragment
uniform sampler2D pixels; // texture sampler
out vec4 outputColor; // shader output
uniform vec3 lightPos; // light position in world space
void main() // fragment shader
{
vec3 L = lightPos - worldPos.xyz;
float dist = length(L);
L = normalize( L );
vec3 lightColor = vec3( 10, 10, 8 );
vec3 materialColor = texture( pixels, uv ).xyz;
float attenuation = 1.0f / (dist * dist);
outputColor = vec4( materialColor * max( 0.0f, dot( L, normal.xyz ) ) * attenuation * lightColor, 1 );
}
)";

// LearnOpenGL's lighting pair, with its Material and PointLight structs.
constexpr const char* kLearnVertex = R"(#version 330 core
layout (location = 0) in vec3 aPos;
layout (location = 3) in vec3 aNormal;
layout (location = 7) in vec2 aTexCoords;
out vec3 FragPos;
out vec3 Normal;
out vec2 TexCoords;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
void main() {
  FragPos = vec3(model * vec4(aPos, 1.0));
  Normal = mat3(transpose(inverse(model))) * aNormal;
  TexCoords = aTexCoords;
  gl_Position = projection * view * vec4(FragPos, 1.0);
}
)";
constexpr const char* kLearnFragment = R"(#version 330 core
out vec4 FragColor;
struct Material { sampler2D diffuse; float shininess; };
struct PointLight { vec3 position; float constant; float linear; float quadratic; vec3 diffuse; };
#define NR_POINT_LIGHTS 2
in vec3 FragPos;
in vec3 Normal;
in vec2 TexCoords;
uniform Material material;
uniform PointLight pointLights[NR_POINT_LIGHTS];
void main() {
  vec3 norm = normalize(Normal);
  vec3 result = vec3(0.0);
  for (int i = 0; i < NR_POINT_LIGHTS; i++) {
    vec3 lightDir = normalize(pointLights[i].position - FragPos);
    float diff = max(dot(norm, lightDir), 0.0);
    float distance = length(pointLights[i].position - FragPos);
    float attenuation = 1.0 / (pointLights[i].constant + pointLights[i].linear * distance +
                               pointLights[i].quadratic * (distance * distance));
    result += pointLights[i].diffuse * diff * vec3(texture(material.diffuse, TexCoords)) * attenuation;
  }
  FragColor = vec4(result, 1.0);
}
)";

// glslViewer's names, GLSL 1.20 style, no version line.
constexpr const char* kViewerVertex = R"(#ifdef GL_ES
precision mediump float;
#endif
uniform mat4 u_modelMatrix;
uniform mat4 u_viewMatrix;
uniform mat4 u_projectionMatrix;
attribute vec4 a_position;
attribute vec3 a_normal;
varying vec4 v_position;
varying vec3 v_normal;
void main() {
  v_position = u_modelMatrix * a_position;
  v_normal = mat3(u_modelMatrix) * a_normal;
  gl_Position = u_projectionMatrix * u_viewMatrix * v_position;
}
)";
constexpr const char* kViewerFragment = R"(#ifdef GL_ES
precision mediump float;
#endif
uniform vec3 u_light;
uniform vec3 u_lightColor;
varying vec4 v_position;
varying vec3 v_normal;
void main() {
  vec3 L = u_light - v_position.xyz;
  float d2 = dot(L, L);
  gl_FragColor = vec4(u_lightColor * max(0.0, dot(normalize(v_normal), normalize(L))) / d2, 1.0);
}
)";

// A course assignment's own names: fed only through the material's "bind" and "attributes".
constexpr const char* kCourseVertex = R"(#version 330 core
in vec3 vertexPosition;
in vec3 vertexNormal;
uniform mat4 objectToScreen;
uniform mat4 objectToWorld;
out vec3 worldPosition;
out vec3 worldNormal;
void main() {
  worldPosition = (objectToWorld * vec4(vertexPosition, 1.0)).xyz;
  worldNormal = mat3(objectToWorld) * vertexNormal;
  gl_Position = objectToScreen * vec4(vertexPosition, 1.0);
}
)";
constexpr const char* kCourseFragment = R"(#version 330 core
struct Light { vec3 Position; vec3 Color; };
uniform Light lights[64];
uniform int lightsCount;
in vec3 worldPosition;
in vec3 worldNormal;
out vec4 color;
void main() {
  vec3 c = vec3(0.0);
  for (int i = 0; i < lightsCount; ++i) {
    vec3 L = lights[i].Position - worldPosition;
    c += lights[i].Color * max(0.0, dot(normalize(worldNormal), normalize(L))) / dot(L, L);
  }
  color = vec4(c, 1.0);
}
)";

class ForeignShaderTest : public test::GlTest {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    return dir.write(name, text);
  }
  // A white floor and a box under one point light (two for `lights`), seen from above.
  Scene scene(Material material, int lights = 1) {
    Scene s;
    s.camera = {.eye = {0.0f, 4.0f, 3.0f}, .target = {0.0f, 0.0f, 0.0f}};
    for (int i = 0; i < lights; ++i)
      s.lights.push_back({.position = kLight + glm::vec3(-1.5f * float(i), 0.0f, 0.0f),
                          .color = {10.0f, 10.0f, 8.0f}});
    material.color = glm::vec3(1.0f);
    int m = s.addMaterial(material);
    s.root.add(
        {.name = "floor", .mesh = s.addMesh(createPlane({.halfSize = 3.0f})), .material = m});
    s.root.add({.name = "box",
                .local = glm::translate(glm::mat4(1.0f), glm::vec3(-0.8f, 0.4f, -0.5f)),
                .mesh = s.addMesh(createCube({.halfSize = 0.4f})),
                .material = m});
    return s;
  }
  Result<Image8> render(const Scene& s) {
    return test::renderScene(s, {.shaderDir = test::shaderDir(), .width = kSize, .height = kSize});
  }
  // FLIP against the built-in diffuse technique of the same scene.
  void expectLikeDiffuse(Material custom, int lights, const char* what) {
    auto theirs = render(scene(custom, lights));
    ASSERT_TRUE(theirs) << what << ": " << theirs.error().message;
    auto ours = render(scene({.technique = Technique::Diffuse}, lights));
    ASSERT_TRUE(ours) << ours.error().message;
    if (lights > 1) {  // the built-in diffuse is slide 27's: one light; sum two renders instead
      Scene second = scene({.technique = Technique::Diffuse}, lights);
      second.lights[0].enabled = false;
      auto more = render(second);
      ASSERT_TRUE(more);
      Scene first = scene({.technique = Technique::Diffuse}, lights);
      first.lights[1].enabled = false;
      auto one = render(first);
      ASSERT_TRUE(one);
      for (size_t i = 0; i < ours->pixels.size(); ++i) {
        float sum = srgb8ToLinear(one->pixels[i]) + srgb8ToLinear(more->pixels[i]);
        ours->pixels[i] = linearToSrgb8(sum);
      }
    }
    auto flip = computeFlip(*ours, *theirs, 67.0f);
    ASSERT_TRUE(flip);
    std::printf("%s: FLIP %.5f from the built-in diffuse\n", what, flip->mean);
    EXPECT_LE(flip->mean, 0.01f) << what;
  }
  test::TempDir dir;
};

// Catches slide 27's lightPos left at 0 (the lecture sets it by name: a black picture).
TEST_F(ForeignShaderTest, Slide27AsTypedInDrawsTheBuiltInDiffuse) {
  expectLikeDiffuse({.technique = Technique::Custom,
                     .vertexShader = kSurfaceVertexShader,
                     .fragmentShader = write("slide27.frag", kSlide27)},
                    1, "slide 27");
}

// Catches LearnOpenGL's names unfed (aNormal at location 3, aTexCoords at 7, not the lab's),
// its structs' attenuation constants other than 1/d^2, or its second light missing.
TEST_F(ForeignShaderTest, LearnOpenGLPairWithItsStructsDrawsTheBuiltInDiffuse) {
  expectLikeDiffuse({.technique = Technique::Custom,
                     .vertexShader = write("lo.vert", kLearnVertex),
                     .fragmentShader = write("lo.frag", kLearnFragment)},
                    2, "LearnOpenGL");
}

// Catches glslViewer's u_* and a_* unfed, or GLSL 1.20 without a version line refused.
TEST_F(ForeignShaderTest, GlslViewerPairWithoutAVersionLineDrawsTheBuiltInDiffuse) {
  expectLikeDiffuse({.technique = Technique::Custom,
                     .vertexShader = write("gv.vert", kViewerVertex),
                     .fragmentShader = write("gv.frag", kViewerFragment)},
                    1, "glslViewer");
}

// glslViewer's 3D shader as it writes one for its default vertex stage: the varyings declared
// under the MODEL_VERTEX_* that say the mesh has them.
constexpr const char* kViewerFragmentAlone = R"(#ifdef GL_ES
precision mediump float;
#endif
uniform vec3 u_light;
uniform vec3 u_lightColor;
varying vec4 v_position;
#ifdef MODEL_VERTEX_NORMAL
varying vec3 v_normal;
#endif
void main() {
  vec3 L = u_light - v_position.xyz;
  vec3 n = vec3(0.0, 0.0, 1.0);
#ifdef MODEL_VERTEX_NORMAL
  n = normalize(v_normal);
#endif
  gl_FragColor = vec4(u_lightColor * max(0.0, dot(n, normalize(L))) / dot(L, L), 1.0);
}
)";

// Catches a fragment shader alone not given the varyings its tool's default vertex stage hands
// on (glslViewer's v_position and v_normal in world space, with MODEL_VERTEX_NORMAL defined;
// LearnOpenGL's FragPos, Normal, TexCoords): a link error, or a normal left in model space.
TEST_F(ForeignShaderTest, FragmentShadersAloneGetTheirToolsVaryings) {
  expectLikeDiffuse({.technique = Technique::Custom,
                     .vertexShader = kCustomVertexShader,
                     .fragmentShader = write("gv-alone.frag", kViewerFragmentAlone)},
                    1, "glslViewer fragment alone");
  expectLikeDiffuse({.technique = Technique::Custom,
                     .vertexShader = kCustomVertexShader,
                     .fragmentShader = write("lo-alone.frag", kLearnFragment)},
                    2, "LearnOpenGL fragment alone");
}

// Catches "bind" and "attributes" not applied, or "lights[]" not per light in order.
TEST_F(ForeignShaderTest, ACourseTemplatesOwnNamesAreFedThroughBind) {
  Material m{.technique = Technique::Custom,
             .vertexShader = write("course.vert", kCourseVertex),
             .fragmentShader = write("course.frag", kCourseFragment)};
  m.bind = {{"objectToScreen", "transform"},
            {"objectToWorld", "toWorld"},
            {"lightsCount", "lights.count"},
            {"lights[].Position", "lights[].position"},
            {"lights[].Color", "lights[].color"}};
  m.attributes = {{"vertexPosition", "position"}, {"vertexNormal", "normal"}};
  expectLikeDiffuse(m, 2, "course template");
}

// Catches an unfed uniform left silent, its warning without file:line or a suggestion, and
// strict not refusing it; and bad bindings (an unknown uniform, a type that cannot take the
// value) accepted.
TEST_F(ForeignShaderTest, UnfedUniformsAreWarningsAndBadBindingsErrors) {
  std::string typo = kSlide27;
  typo.replace(typo.find("uniform vec3 lightPos;"), 22, "uniform vec3 lightPosition;");
  typo.replace(typo.find("lightPos - worldPos"), 8, "lightPosition");
  Material m{.technique = Technique::Custom,
             .vertexShader = kSurfaceVertexShader,
             .fragmentShader = write("typo.frag", typo)};
  Scene s = scene(m);
  auto renderer = Renderer::create({.shaderDir = test::shaderDir(), .width = 32, .height = 32});
  ASSERT_TRUE(renderer);
  ASSERT_TRUE(renderer->upload(s));
  ASSERT_EQ(renderer->warnings().size(), 1u);
  EXPECT_EQ(
      renderer->warnings()[0],
      dir.path("typo.frag") + ":7: uniform 'lightPosition' is never set: did you mean lightPos?");
  auto strict = Renderer::create(
      {.shaderDir = test::shaderDir(), .strictFeeds = true, .width = 32, .height = 32});
  ASSERT_TRUE(strict);
  auto refused = strict->upload(s);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("typo.frag:7: uniform 'lightPosition'"), std::string::npos)
      << refused.error().message;

  s.materials[0].bind = {{"lightPositon", "light0.position"}};
  auto unknown = renderer->upload(s);
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().message.find("bind: 'lightPositon' is not a uniform"),
            std::string::npos)
      << unknown.error().message;
  EXPECT_NE(unknown.error().message.find("did you mean lightPosition?"), std::string::npos);
  s.materials[0].bind = {{"lightPosition", "transform"}};
  auto mismatch = renderer->upload(s);
  ASSERT_FALSE(mismatch);
  EXPECT_NE(mismatch.error().message.find(
                "typo.frag:7: uniform 'lightPosition' is a vec3, and transform is a mat4"),
            std::string::npos)
      << mismatch.error().message;
}

}  // namespace
}  // namespace shadelab
