#pragma once

// Strict parsing of the small strings users type in flags and board descriptions: the whole
// string must be a number, or the call throws Error naming `what`.

#include <string>
#include <string_view>
#include <vector>

namespace stereotrack {

// Splits `text` at every `separator` (empty fields kept).
std::vector<std::string> Split(std::string_view text, char separator);

// True if `text` begins with `prefix`.
bool StartsWith(std::string_view text, std::string_view prefix);
// ASCII lower case.
std::string ToLower(std::string text);

// The whole of `text` as an int / double; throws Error("<what>: expected ..., got '<text>'").
int ParseInt(const std::string& text, const std::string& what);
double ParseDouble(const std::string& text, const std::string& what);

// "640x480" -> {640, 480}; both positive, or Error naming `what`.
std::pair<int, int> ParseSize(const std::string& text, const std::string& what);

}  // namespace stereotrack
