// One plain-GL texture upload for the raw reference and the floor programs: as the framework
// uploads a texture (bench-internal).
#pragma once

#include <epoxy/gl.h>

#include "base/image.h"

namespace shadelab {

// A 2D texture from `image`: sRGB for color (1 and 2 channels widened to RGB and RGBA), mipmaps
// made on the CPU in linear light (glGenerateMipmap would average sRGB bytes), trilinear, and
// `anisotropy` where it is above 1 and there are mipmaps. Leaves the texture bound.
GLuint uploadTexture2D(const Image8& image, bool srgb, float anisotropy, bool mipmaps);

}  // namespace shadelab
