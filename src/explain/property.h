// One of check's properties (explain/check.h) as a declaration: its name and what must hold,
// the techniques it applies to, the scene that shows its mistake, the sentence that names it.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "explain/check_frame.h"
#include "explain/check_scenes.h"

namespace shadelab::checking {

// `diagnose` may name the mistake more exactly from the pictures (the falloff's exponent);
// `after`: the properties that must pass first.
struct Property {
  const char* name;
  const char* statement;
  const char* mistake;
  std::function<bool(Technique)> applies;
  std::function<Scene(const Maker&)> scene;
  std::vector<const char*> after = {};
  std::function<std::string(const Frame&, const Scene&)> diagnose = {};
  bool lecture = true;  // false: what the lab's techniques have beyond the lecture's slides
};

// The families, each in its own file, in the order they run.
std::vector<Property> lightingProperties();     // properties_lighting.cpp
std::vector<Property> normalMapProperties();    // properties_normal_map.cpp
std::vector<Property> environmentProperties();  // properties_environment.cpp
std::vector<Property> furProperties();          // properties_fur.cpp
// All of them: lighting, normal maps, environment, fur.
std::vector<Property> allProperties();

}  // namespace shadelab::checking
