// Procedural shapes: plane, UV sphere, cube, torus (the teapot is in teapot.h).
#pragma once

#include "scene/mesh.h"

namespace shadelab {

// A square in the xz plane facing +y, centered at the origin.
struct PlaneDesc {
  float halfSize = 1.0f;
  float uvRepeat = 1.0f;  // UVs run 0..uvRepeat across the plane
  int subdivisions = 1;   // quads per side
};

struct SphereDesc {
  float radius = 1.0f;
  int slices = 48;  // around y
  int stacks = 24;  // pole to pole
};

struct CubeDesc {
  float halfSize = 1.0f;
};

// A ring around the y axis.
struct TorusDesc {
  float majorRadius = 1.0f;
  float minorRadius = 0.35f;
  int majorSegments = 48;
  int minorSegments = 24;
};

Mesh createPlane(const PlaneDesc& desc = {});
Mesh createSphere(const SphereDesc& desc = {});
Mesh createCube(const CubeDesc& desc = {});
Mesh createTorus(const TorusDesc& desc = {});

}  // namespace shadelab
