// GL query objects.
#include "gpu/query.h"

namespace shadelab {

Query Query::create(GLenum target) {
  GLuint id = 0;
  glGenQueries(1, &id);
  Query q;
  q.name_ = QueryName(id);
  q.target_ = target;
  return q;
}

uint64_t Query::result() const {
#ifdef __EMSCRIPTEN__
  GLuint value = 0;  // ES 3.0 has 32-bit results only (occlusion queries)
  glGetQueryObjectuiv(name_.id(), GL_QUERY_RESULT, &value);
#else
  GLuint64 value = 0;
  glGetQueryObjectui64v(name_.id(), GL_QUERY_RESULT, &value);
#endif
  return value;
}

}  // namespace shadelab
