// tinygltf's implementation, instrumented (see impl_stb.cpp).
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
