// my-app: the course template's MyApplication on the installed shadelab framework. A teapot on a
// wooden floor under a world-space point light, a two-level scene graph animated in code, drawn
// with my own shader pair (shaders/lambert.*: slide 27's brdf on the surface entry point); drag
// to orbit. `--headless out.png [--time T]` renders one frame to a file instead; `--builtin`
// draws with shadelab's diffuse technique; `--scene FILE.json` draws a scene file instead
// (docs/scene-format.md), animated as it says.
#include <shadelab/gpu/gl.h>  // epoxy before GLFW
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include <shadelab/base/image_io.h>
#include <shadelab/gpu/context.h>
#include <shadelab/raster/renderer.h>
#include <shadelab/scene/orbit.h>
#include <shadelab/scene/procedural.h>
#include <shadelab/scene/shapes.h>
#include <shadelab/scene/teapot.h>
#include <shadelab/scene/transform.h>
#include <shadelab/scenefile/scene_file.h>

using namespace shadelab;

Scene createScene(bool builtin) {
  Scene scene;
  Material mine{.technique = builtin ? Technique::Diffuse : Technique::Custom,
                .vertexShader = MY_SHADER_DIR "/lambert.vert",
                .fragmentShader = MY_SHADER_DIR "/lambert.frag"};
  Material wood = mine, clay = mine;
  wood.texture = scene.addTexture({.name = "wood", .image = createWoodTexture()});
  clay.color = {0.8f, 0.45f, 0.3f};
  scene.root.add({.name = "floor",
                  .mesh = scene.addMesh(createPlane({.halfSize = 8.0f, .uvRepeat = 1.6f})),
                  .material = scene.addMaterial(wood)});
  // Two levels: a turntable carries the teapot, which turns on its own as well.
  Node turntable{.name = "turntable"};
  turntable.add({.name = "teapot",
                 .mesh = scene.addMesh(createTeapot()),
                 .material = scene.addMaterial(clay)});
  scene.root.add(std::move(turntable));
  scene.lights = {{.position = {0.0f, 10.0f, 0.0f}, .color = {10.0f, 10.0f, 8.0f}}};
  scene.exposure = 5.0f;
  scene.camera = {.eye = {0.0f, 2.6f, 4.2f}, .target = {0.0f, 0.7f, 0.0f}};
  return scene;
}

void animate(Scene& scene, float t) {
  findNode(scene.root, "turntable")->local = rotate(0.5f * t, {0, 1, 0});
  findNode(scene.root, "teapot")->local =
      translate({1.2f, 0.0f, 0.0f}) * rotate(-2.0f * t, {0, 1, 0}) * scale(glm::vec3(0.3f));
}

int fail(const std::string& message) {
  std::fprintf(stderr, "my-app: %s\n", message.c_str());
  return 2;
}

int main(int argc, char** argv) {
  std::string headless, scenePath;
  float time = 0.0f;
  bool builtin = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i], value = i + 1 < argc ? argv[i + 1] : "";
    char* end = nullptr;
    if (a == "--builtin") {
      builtin = true;
    } else if (a == "--time" &&
               (time = std::strtof(value.c_str(), &end), end != value.c_str() && *end == 0)) {
      ++i;
    } else if ((a == "--headless" || a == "--scene") && !value.empty()) {
      (a == "--headless" ? headless : scenePath) = value;
      ++i;
    } else {
      return fail("usage: my-app [--headless out.png] [--time T] [--builtin] [--scene F.json]");
    }
  }
  auto context =
      headless.empty() ? createWindowContext({.title = "my-app"}) : createHeadlessContext();
  if (!context) return fail(context.error().message);
  glm::ivec2 size = headless.empty() ? (*context)->framebufferSize() : glm::ivec2(640, 360);
  auto renderer =
      Renderer::create({.shaderDir = SHADELAB_SHADER_DIR, .width = size.x, .height = size.y});
  if (!renderer) return fail(renderer.error().message);
  // A scene file is opened, built and posed by the framework; mine is built and posed here.
  std::vector<std::string> warnings;
  auto file = scenePath.empty() ? Result<OpenedScene>(makeError("no file"))
                                : openAndBuild(scenePath, time, warnings);
  if (!scenePath.empty() && !file) return fail(file.error().message);
  for (const std::string& w : warnings) std::fprintf(stderr, "my-app: warning: %s\n", w.c_str());
  Scene mine = file ? Scene() : createScene(builtin);
  Scene& scene = file ? file->scene : mine;
  auto pose = [&](float t) { file ? file->pose(t) : animate(scene, t); };
  if (auto r = renderer->upload(scene); !r) return fail(r.error().message);
  if (!headless.empty()) {
    pose(time);
    renderer->render(scene);
    auto saved = saveImage(renderer->readback(), headless);
    return saved ? 0 : fail(saved.error().message);
  }
  auto* window = static_cast<GLFWwindow*>((*context)->nativeWindow());
  Orbit orbit = Orbit::fromCamera(scene.camera);
  glm::dvec2 last(0.0), cursor;
  while (!glfwWindowShouldClose(window)) {
    glfwPollEvents();
    glfwGetCursorPos(window, &cursor.x, &cursor.y);
    if (glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS)
      orbit.rotate(glm::vec2(cursor - last));
    last = cursor;
    pose(float(glfwGetTime()));
    orbit.applyTo(scene.camera);
    renderer->render(scene);
    renderer->output().blitToWindow((*context)->framebufferSize());
    (*context)->swapBuffers();
  }
  return 0;
}
