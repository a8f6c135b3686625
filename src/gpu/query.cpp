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
  GLuint64 value = 0;
  glGetQueryObjectui64v(name_.id(), GL_QUERY_RESULT, &value);
  return value;
}

}  // namespace shadelab
