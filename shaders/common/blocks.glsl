// shadelab's uniform blocks — ViewBlock, LightsBlock, MaterialBlock, ShadowBlock — and the named
// values shaders compare with (SHADELAB_LIGHT_*, SHADELAB_DEBUG_*, ...): common/abi.h, the one
// header the renderer's C++ includes too. Shaders only read the blocks.
#include "common/abi.h"
