// The 2D ray tracer of the lecture's title slide (docs/references.md), in readable
// code: four point lights, three circles that cast shadows, one value per pixel.
#pragma once

#include <string>

#include "base/image.h"

namespace shadelab {

// The scene at `size` x `size` pixels (the slide's program: 80). Values 0..99 as the program
// prints them.
Image8 traceGolf(int size = 80);
// The program's exact output: "P2 N N 99", then one value per line, last pixel first — the
// slide's loop counts down from the end.
std::string golfPgm(int size = 80);

}  // namespace shadelab
