// The driver-log translation: a compile or link log's source-string numbers as file names.
#pragma once

#include <string>
#include <vector>

namespace shadelab {

// Rewrites a driver's compile log so that each "0:12(5): error: ..." (Mesa), "0(12) : error ..."
// (NVIDIA) or "ERROR: 0:12: ..." (AMD, Intel) names the file: "dir/x.frag:12: error: ...".
std::string translateShaderLog(const std::string& log, const std::vector<std::string>& files);

}  // namespace shadelab
