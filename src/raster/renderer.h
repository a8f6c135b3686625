// The rasterizer: uploads a Scene and draws it as a sequence of passes (opaque -> post).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "base/error.h"
#include "base/image.h"
#include "gpu/buffer.h"
#include "gpu/framebuffer.h"
#include "gpu/program.h"
#include "gpu/texture.h"
#include "scene/scene.h"

namespace shadelab {

struct RendererDesc {
  std::string shaderDir;  // required: where <shader>.vert/.frag live
  int width = 1280;
  int height = 720;
  int msaa = 4;  // samples per pixel; 1 turns multisampling off
};

// A Mesh in GPU buffers: positions (0), normals (1), UVs (2), tangents (3), indices.
struct GpuMesh {
  VertexArray vao;
  Buffer positions, normals, uvs, tangents, indices;
  GLsizei indexCount = 0;
  static GpuMesh create(const Mesh& mesh);
  void draw() const;
};

class Renderer {
 public:
  // Needs a current GL context; fails on bad sizes, sample counts or post shaders.
  static Result<Renderer> create(const RendererDesc& desc);

  // Uploads meshes and textures and builds every program the materials name. Call again when the
  // scene's meshes, textures or materials change; transforms, lights and camera may change freely.
  Result<void> upload(const Scene& scene);
  // Rebuilds every program from its files; on failure the old programs stay in use.
  Result<void> reloadShaders();

  // Draws the scene into the output target (linear HDR -> resolve -> post: sRGB).
  void render(const Scene& scene);
  // The last render, RGB8 sRGB, top row first.
  Image8 readback() const;

  int width() const { return desc_.width; }
  int height() const { return desc_.height; }
  const Framebuffer& output() const { return output_; }

 private:
  Result<Program> loadProgram(const std::string& shader) const;
  // Every named program, or the first error (then nothing changes).
  Result<std::map<std::string, Program>> loadPrograms(
      const std::vector<std::string>& shaders) const;
  void passOpaque(const Scene& scene);
  void passPost();
  void drawNode(const Scene& scene, const Node& node, const glm::mat4& world,
                const glm::mat4& viewProj);

  RendererDesc desc_;
  Framebuffer hdr_;       // multisampled when msaa > 1
  Framebuffer resolved_;  // single-sampled copy of hdr_; only made when msaa > 1
  Framebuffer output_;    // RGBA8, sRGB-encoded by the post pass
  ScreenQuad quad_;
  Program post_;
  Texture2D white_;
  std::vector<GpuMesh> meshes_;
  std::vector<Texture2D> textures_;
  std::map<std::string, Program> programs_;  // by Material::shader
};

}  // namespace shadelab
