#include "base/number.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>
#include <system_error>

namespace shadelab {

bool parseFloatExact(std::string_view s, float& out) {
  if (s.empty()) return false;
#if defined(__cpp_lib_to_chars) && __cpp_lib_to_chars >= 201611L
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size() && std::isfinite(out);
#else
  // strtof takes more than from_chars: a '+', leading spaces, hexadecimal, inf and nan.
  char first = s.front();
  if (!(first == '-' || first == '.' || (first >= '0' && first <= '9'))) return false;
  if (s.find_first_of("xXpP") != std::string_view::npos) return false;
  std::string text(s);
  char* end = nullptr;
  out = std::strtof(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(out);
#endif
}

}  // namespace shadelab
