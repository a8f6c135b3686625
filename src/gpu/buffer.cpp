// Buffers and vertex arrays.
#include "gpu/buffer.h"

#include <algorithm>

namespace shadelab {

Buffer Buffer::create(const BufferDesc& desc) {
  GLuint id = 0;
  glGenBuffers(1, &id);
  Buffer buffer;
  buffer.name_ = BufferName(id);
  buffer.target_ = desc.target;
  buffer.update(desc.data, desc.usage);
  return buffer;
}

void Buffer::update(std::span<const std::byte> data, GLenum usage) {
  const void* bytes = data.empty() ? nullptr : data.data();
  size_ = data.size();
  if (target_ == GL_ELEMENT_ARRAY_BUFFER) {
    // WebGL types a buffer by its first binding, and an index buffer must be first bound as one;
    // that binding is a VAO's state, so it is made with no VAO bound, and the VAO put back.
    GLint vao = 0;
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao);
    glBindVertexArray(0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, name_.id());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(data.size()), bytes, usage);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glBindVertexArray(GLuint(vao));
    return;
  }
  // Through the copy target: no other binding is touched.
  glBindBuffer(GL_COPY_WRITE_BUFFER, name_.id());
  glBufferData(GL_COPY_WRITE_BUFFER, GLsizeiptr(data.size()), bytes, usage);
  glBindBuffer(GL_COPY_WRITE_BUFFER, 0);
}

void Buffer::bindUniform(GLuint binding) const {
  glBindBufferBase(GL_UNIFORM_BUFFER, binding, name_.id());
}

void Buffer::bindUniform(GLuint binding, size_t offset, size_t size) const {
  glBindBufferRange(GL_UNIFORM_BUFFER, binding, name_.id(), GLintptr(offset), GLsizeiptr(size));
}

size_t uniformOffsetAlignment() {
  GLint alignment = 256;
  glGetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &alignment);
  return size_t(std::max(alignment, 1));
}

VertexArray VertexArray::create() {
  GLuint id = 0;
  glGenVertexArrays(1, &id);
  VertexArray vao;
  vao.name_ = VertexArrayName(id);
  return vao;
}

void VertexArray::setAttribute(GLuint location, const Buffer& buffer, int components, size_t stride,
                               size_t offset) {
  bind();
  glBindBuffer(GL_ARRAY_BUFFER, buffer.id());
  glEnableVertexAttribArray(location);
  glVertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, GLsizei(stride),
                        reinterpret_cast<const void*>(offset));
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindVertexArray(0);
}

void VertexArray::setIndices(const Buffer& buffer) {
  bind();
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffer.id());
  glBindVertexArray(0);
}

}  // namespace shadelab
