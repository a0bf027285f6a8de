#pragma once

// CLI11 check for board strings, so a misspelt board is a usage error (exit 2) with the
// parser's message.

#include <CLI/CLI.hpp>

#include "stereotrack/calib/board.h"
#include "stereotrack/util/error.h"

namespace stereotrack::apps {

inline CLI::Validator BoardValidator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        try {
          ParseBoardSpec(text);
          return "";
        } catch (const Error& e) {
          return e.what();
        }
      },
      "BOARD");
}

}  // namespace stereotrack::apps
