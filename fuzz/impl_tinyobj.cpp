// tinyobjloader's implementation, instrumented (see impl_stb.cpp).
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
