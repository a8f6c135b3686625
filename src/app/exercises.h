// `shadelab new-shader NAME --exercise TECHNIQUE` (docs/explain.md, "Exercises"): starters
// whose key lines, the lecture's, are marked TODOs: each compiles and draws something neutral,
// and `check --as TECHNIQUE` fails, property by property, until they are written.
#pragma once

#include <string>
#include <vector>

namespace shadelab {

struct Exercise {
  const char* technique;  // what `check --as` takes, and the scene file's trace_as
  const char* slides;     // the lecture's slides it follows
  const char* vertex;     // NAME.vert (fmt: {name}); empty: none (the lab's vertex stage)
  const char* fragment;   // NAME.frag
  // NAME.json's: the teapot's material's fields beyond its color (JSON, each ending in a comma)
  // and the scene's own top-level fields (an environment, the textures a normal map needs).
  const char* material = "";
  const char* scene = "";
  // NAME.json's materials "mine" (the teapot) and "floor" (fmt: {name}) where the starter is not
  // a custom material traced as the technique (fur draws its shells itself); null: that.
  const char* materials = nullptr;
  bool spins = false;  // the teapot spins (fur's shells trail it)
};

const std::vector<Exercise>& exercises();

}  // namespace shadelab
