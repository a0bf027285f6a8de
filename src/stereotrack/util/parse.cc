#include "stereotrack/util/parse.h"

#include <cctype>
#include <charconv>
#include <cmath>

#include "stereotrack/util/error.h"

namespace stereotrack {

std::vector<std::string> Split(std::string_view text, char separator) {
  std::vector<std::string> fields;
  size_t begin = 0;
  while (true) {
    const size_t end = text.find(separator, begin);
    fields.emplace_back(text.substr(begin, end - begin));
    if (end == std::string_view::npos) break;
    begin = end + 1;
  }
  return fields;
}

bool StartsWith(std::string_view text, std::string_view prefix) {
  return text.substr(0, prefix.size()) == prefix;
}

std::string ToLower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

int ParseInt(const std::string& text, const std::string& what) {
  int value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  THROW_CHECK(!text.empty() && ec == std::errc() && ptr == end,
              "{}: expected an integer, got '{}'",
              what,
              text);
  return value;
}

double ParseDouble(const std::string& text, const std::string& what) {
  double value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  THROW_CHECK(!text.empty() && ec == std::errc() && ptr == end && std::isfinite(value),
              "{}: expected a number, got '{}'",
              what,
              text);
  return value;
}

std::pair<int, int> ParseSize(const std::string& text, const std::string& what) {
  const std::vector<std::string> parts = Split(text, 'x');
  THROW_CHECK(parts.size() == 2, "{}: expected WIDTHxHEIGHT such as 640x480, got '{}'", what, text);
  const int width = ParseInt(parts[0], what + " (width)");
  const int height = ParseInt(parts[1], what + " (height)");
  THROW_CHECK(
      width > 0 && height > 0, "{}: width and height must be positive, got '{}'", what, text);
  return {width, height};
}

}  // namespace stereotrack
