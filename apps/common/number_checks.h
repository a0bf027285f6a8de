#pragma once

// Checks for numeric flags that say what was expected. CLI11's NonNegativeNumber and
// PositiveNumber answer `--frames -3` with "Value -3 not in range 0.000000 to 1797693134862..."
// (the largest double, 300 digits); these answer "expected a number >= 0, got -3".

#include <CLI/CLI.hpp>

namespace stereotrack::apps {

// A number >= 0 (type name NONNEGATIVE).
extern const CLI::Validator kNonNegative;
// A number > 0 (type name POSITIVE).
extern const CLI::Validator kPositive;

}  // namespace stereotrack::apps
