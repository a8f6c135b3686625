// What shades a live reference's custom materials with their own shaders: the viewer's
// (trace/progressive.h) on its worker's thread, the page's (trace/stepped.h) on its one thread.
// explain/shaded_trace.h has the lab's.
#pragma once

#include "base/error.h"
#include "base/hit_records.h"
#include "scene/scene.h"

namespace shadelab {

// Called on the one thread that traces the reference (where its GL context is current).
class ReferenceShading {
 public:
  virtual ~ReferenceShading() = default;
  // For this view (null: nothing to shade), made again only where the scene changed what it
  // compiles; valid until the next call.
  virtual Result<RecordShader*> shaderFor(const Scene& scene) = 0;
  // Its GL objects and context let go, on the worker thread, before the worker ends.
  virtual void release() = 0;
};

}  // namespace shadelab
