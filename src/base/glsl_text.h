// Small text helpers for reading GLSL (and logs) by line and by word, shared by the shader
// source assembly, its dialect translation and the tools that instrument shaders.
#pragma once

#include <string>
#include <vector>

namespace shadelab {

// The lines of `text`, without their '\n' (and a '\r' before it).
std::vector<std::string> splitLines(const std::string& text);
// `s` without the blanks and tabs at either end.
std::string trimmed(const std::string& s);
// The text with its comments blanked to spaces (their newlines kept): the same length, so that
// a position found in it is a position in the text, and lines stay lines.
std::string withoutComments(const std::string& text);
// A letter, digit or underscore.
bool identifierChar(char c);
// Whether `word` stands in `code` as a whole identifier.
bool hasWord(const std::string& code, const std::string& word);
// Every whole-word `from` (not part of a longer identifier) replaced with `to`.
std::string replaceWord(const std::string& text, const std::string& from, const std::string& to);

}  // namespace shadelab
