// The lower-bound programs' shaders and textures (bench/lower_bound.cpp draws with them): GLSL
// generated per material with its constants and light count written in, the same equations as
// the framework's (docs/shading.md).
#pragma once

#include <string>

#include <epoxy/gl.h>

#include "scene/environment.h"
#include "scene/material.h"

namespace shadelab::lower_bound {

// What a program draws: a surface in the direct view; the same seen in the mirror (times the
// mirror's reflectance there, so that the 8-bit target holds reflection x F, not a reflection
// clipped at 1 before F dims it); the mirror's own surface over its reflection (times 1 - F,
// added) or alone (seen from behind).
enum class Variant { Direct, Reflected, MirrorOver, MirrorAlone };

extern const char* const kVertex;       // the surfaces' vertex stage
extern const char* const kSkyVertex;    // the sky: one triangle at the far plane
extern const char* const kSkyFragment;  // ... its fragment stage, after a #version and defines

// A mirror material's reflectance as a GLSL function of cos = N.V (common/reflectance.glsl's).
std::string reflectanceMacro(const Material& mirror);
// The fragment shader for one material (`mapChannels`: its normal map's; `mirror`: the mirror a
// Reflected variant is seen in).
std::string fragmentSource(const Material& m, int lights, int mapChannels, float skySize,
                           Variant variant, const Material* mirror);
// Fur's shells, instanced, the material's constants written in.
std::string furVertex(const Material& m);
std::string furFragment(const Material& m, int lights);
// Scene W's material (examples/scene-w.frag), whose program is written from docs/scene-w.md.
bool isSceneW(const Material& m);
std::string sceneWFragment(const Material& m);

// A linked program, or 0 with the compile or link log in `log`.
GLuint compile(const std::string& vertex, const std::string& fragment, std::string& log);
GLuint uploadTexture(const Texture& t);
GLuint uploadSky(const Environment& env);

}  // namespace shadelab::lower_bound
