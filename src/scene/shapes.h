// Procedural shapes: plane, UV sphere, cube, torus (the teapot is in teapot.h).
#pragma once

#include "scene/mesh.h"
#include "scene/recipes.h"

namespace shadelab {

Mesh createPlane(const PlaneDesc& desc = {});
Mesh createSphere(const SphereDesc& desc = {});
Mesh createCube(const CubeDesc& desc = {});
Mesh createTorus(const TorusDesc& desc = {});

}  // namespace shadelab
