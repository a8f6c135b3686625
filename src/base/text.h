// Text helpers shared by the messages that suggest a name ("did you mean ...?").
#pragma once

#include <algorithm>
#include <cctype>
#include <string_view>
#include <vector>

namespace shadelab {

// Levenshtein distance between a and b; with ignoreCase, letters compare without case.
inline size_t editDistance(std::string_view a, std::string_view b, bool ignoreCase = false) {
  auto same = [ignoreCase](char x, char y) {
    return ignoreCase ? std::tolower(static_cast<unsigned char>(x)) ==
                            std::tolower(static_cast<unsigned char>(y))
                      : x == y;
  };
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      size_t up = row[j];
      row[j] =
          std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same(a[i - 1], b[j - 1]) ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace shadelab
