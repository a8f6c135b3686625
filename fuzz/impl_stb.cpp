// The fuzz build compiles the Debian packages' header-only implementations itself (here
// stb_image; tinygltf and tinyobjloader beside it), so that AddressSanitizer and libFuzzer's
// coverage see inside them too. The normal build links the packages' shared libraries.
#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>
