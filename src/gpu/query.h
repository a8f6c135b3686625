// GL query objects (samples passed, time elapsed): one target each, begun and ended around work.
#pragma once

#include <cstdint>

#include "gpu/gl.h"

namespace shadelab {

class Query {
 public:
  Query() = default;
  // target: GL_SAMPLES_PASSED, GL_TIME_ELAPSED, GL_PRIMITIVES_GENERATED, ...
  static Query create(GLenum target);

  void begin() const { glBeginQuery(target_, name_.id()); }
  void end() const { glEndQuery(target_); }
  // Waits for the result of the last begin/end (0 where the driver does not count).
  uint64_t result() const;
  GLuint id() const { return name_.id(); }

 private:
  QueryName name_;
  GLenum target_ = 0;
};

}  // namespace shadelab
