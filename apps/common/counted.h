#pragma once

// "1 frame", "3 frames": a count and its noun for the commands' summaries.

#include <fmt/format.h>

#include <string>
#include <string_view>

namespace stereotrack::apps {

inline std::string Counted(long long count, std::string_view noun) {
  return fmt::format("{} {}{}", count, noun, count == 1 ? "" : "s");
}

}  // namespace stereotrack::apps
