// A text check before any JSON parser sees a file: nlohmann's parser and destructor recurse, so
// a deeply nested file must be refused first.
#pragma once

#include <string_view>

#include "base/error.h"

namespace shadelab {

// The JSON's nesting, counted outside strings: a deep file must not reach a recursive parser.
inline Result<void> checkJsonDepth(std::string_view json, int maxDepth) {
  int depth = 0;
  bool inString = false;
  for (size_t i = 0; i < json.size(); ++i) {
    char c = json[i];
    if (inString) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '{' || c == '[') {
      if (++depth > maxDepth)
        return makeError("JSON nests deeper than {} levels (at byte {})", maxDepth, i);
    } else if (c == '}' || c == ']') {
      --depth;
    }
  }
  return {};
}

}  // namespace shadelab
