// Reading a float from text the same way on every standard library: std::from_chars where it
// reads floating point (libstdc++), strtof held to from_chars' grammar where it does not (the web
// build's libc++ 13).
#pragma once

#include <string_view>

namespace shadelab {

// The whole of `s` as a decimal float (no leading '+', no spaces, no hexadecimal), finite; false
// otherwise, `out` then unspecified.
bool parseFloatExact(std::string_view s, float& out);

}  // namespace shadelab
