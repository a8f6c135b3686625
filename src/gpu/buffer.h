// Buffers and vertex arrays.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "gpu/gl.h"

namespace shadelab {

template <class T>
std::span<const std::byte> bytesOf(const std::vector<T>& v) {
  return std::as_bytes(std::span(v));
}

struct BufferDesc {
  GLenum target = GL_ARRAY_BUFFER;
  std::span<const std::byte> data;  // may be empty: an empty buffer
  GLenum usage = GL_STATIC_DRAW;
};

class Buffer {
 public:
  Buffer() = default;
  static Buffer create(const BufferDesc& desc);
  // Replaces the contents (and size).
  void update(std::span<const std::byte> data, GLenum usage = GL_STATIC_DRAW);
  // Uniform buffers: the whole buffer, or `size` bytes from `offset` (a multiple of
  // uniformOffsetAlignment()), at a uniform block binding point.
  void bindUniform(GLuint binding) const;
  void bindUniform(GLuint binding, size_t offset, size_t size) const;

  GLuint id() const { return name_.id(); }
  GLenum target() const { return target_; }
  size_t size() const { return size_; }

 private:
  BufferName name_;
  GLenum target_ = GL_ARRAY_BUFFER;
  size_t size_ = 0;
};

// GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT: where a bound range of a uniform buffer may start.
size_t uniformOffsetAlignment();

// The bytes of one plain struct (a uniform block's contents).
template <class T>
std::span<const std::byte> bytesOfValue(const T& value) {
  return std::as_bytes(std::span(&value, 1));
}

class VertexArray {
 public:
  VertexArray() = default;
  static VertexArray create();

  void bind() const { glBindVertexArray(name_.id()); }
  GLuint id() const { return name_.id(); }
  // Float attribute `location` read from `buffer`: `components` floats per vertex.
  void setAttribute(GLuint location, const Buffer& buffer, int components, size_t stride = 0,
                    size_t offset = 0);
  // The element buffer is part of the vertex array's state.
  void setIndices(const Buffer& buffer);

 private:
  VertexArrayName name_;
};

}  // namespace shadelab
