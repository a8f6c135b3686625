// GLSL text helpers (base/glsl_text.h).
#include "base/glsl_text.h"

#include <cctype>
#include <sstream>

namespace shadelab {

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
  }
  return lines;
}

std::string trimmed(const std::string& s) {
  size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

std::string withoutComments(const std::string& text) {
  std::string code = text;
  for (size_t i = 0; i + 1 < code.size(); ++i) {
    if (code.compare(i, 2, "//") == 0) {
      while (i < code.size() && code[i] != '\n') code[i++] = ' ';
    } else if (code.compare(i, 2, "/*") == 0) {
      size_t end = code.find("*/", i + 2);
      end = end == std::string::npos ? code.size() : end + 2;
      for (; i < end; ++i)
        if (code[i] != '\n') code[i] = ' ';
      --i;
    }
  }
  return code;
}

bool identifierChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

std::string replaceWord(const std::string& text, const std::string& from, const std::string& to) {
  std::string out;
  size_t pos = 0;
  for (size_t at; (at = text.find(from, pos)) != std::string::npos; pos = at + from.size()) {
    bool before = at > 0 && identifierChar(text[at - 1]);
    bool after = at + from.size() < text.size() && identifierChar(text[at + from.size()]);
    out.append(text, pos, at - pos);
    out += before || after ? from : to;
  }
  out.append(text, pos, std::string::npos);
  return out;
}

bool hasWord(const std::string& code, const std::string& word) {
  for (size_t at = code.find(word); at != std::string::npos; at = code.find(word, at + 1))
    if ((at == 0 || !identifierChar(code[at - 1])) &&
        (at + word.size() >= code.size() || !identifierChar(code[at + word.size()])))
      return true;
  return false;
}

}  // namespace shadelab
