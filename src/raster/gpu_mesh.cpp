// A Mesh in GPU buffers, drawn once or instanced.
#include <glm/geometric.hpp>

#include "raster/scene_gpu.h"

namespace shadelab {

GpuMesh GpuMesh::create(const Mesh& mesh) {
  GpuMesh g;
  g.vao = VertexArray::create();
  g.positions = Buffer::create({.data = bytesOf(mesh.positions)});
  g.vao.setAttribute(SHADELAB_ATTRIBUTE_POSITION, g.positions, 3);
  g.normals = Buffer::create({.data = bytesOf(mesh.normals)});
  g.vao.setAttribute(SHADELAB_ATTRIBUTE_NORMAL, g.normals, 3);
  g.uvs = Buffer::create({.data = bytesOf(mesh.uvs)});
  g.vao.setAttribute(SHADELAB_ATTRIBUTE_UV, g.uvs, 2);
  if (!mesh.tangents.empty()) {
    g.tangents = Buffer::create({.data = bytesOf(mesh.tangents)});
    g.vao.setAttribute(SHADELAB_ATTRIBUTE_TANGENT, g.tangents, 4);
    // For a custom shader that reads the bitangent (LearnOpenGL's aBitangent): B = w N x T.
    std::vector<glm::vec3> bitangents(mesh.tangents.size());
    for (size_t i = 0; i < bitangents.size() && i < mesh.normals.size(); ++i)
      bitangents[i] = mesh.tangents[i].w * glm::cross(mesh.normals[i], glm::vec3(mesh.tangents[i]));
    g.bitangents = Buffer::create({.data = bytesOf(bitangents)});
    g.vao.setAttribute(SHADELAB_ATTRIBUTE_BITANGENT, g.bitangents, 3);
  }
  if (!mesh.colors.empty()) {
    g.colors = Buffer::create({.data = bytesOf(mesh.colors)});
    g.vao.setAttribute(SHADELAB_ATTRIBUTE_COLOR, g.colors, 4);
  }
  g.indices = Buffer::create({.target = GL_ELEMENT_ARRAY_BUFFER, .data = bytesOf(mesh.indices)});
  g.vao.setIndices(g.indices);
  g.indexCount = GLsizei(mesh.indices.size());
  return g;
}

namespace {

// Without a color array, the attribute reads the context's current value, which GL starts at
// (0, 0, 0, 1): black. Set per draw, as anything may have changed it.
void whiteWithoutColors(const GpuMesh& mesh) {
  if (!mesh.colors.id()) glVertexAttrib4f(SHADELAB_ATTRIBUTE_COLOR, 1.0f, 1.0f, 1.0f, 1.0f);
}

}  // namespace

void GpuMesh::draw() const {
  whiteWithoutColors(*this);
  vao.bind();
  glDrawElements(GL_TRIANGLES, indexCount, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
}

void GpuMesh::drawInstanced(int instances) const {
  whiteWithoutColors(*this);
  vao.bind();
  glDrawElementsInstanced(GL_TRIANGLES, indexCount, GL_UNSIGNED_INT, nullptr, instances);
  glBindVertexArray(0);
}

}  // namespace shadelab
