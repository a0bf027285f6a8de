#pragma once

// Logs go to stderr (DESIGN.md); stdout is kept for machine-readable results.

namespace stereotrack {

// Sends spdlog's default logger to stderr. verbosity: 0 warnings and errors, 1 info (the
// default), 2 debug.
void InitLogging(int verbosity);

}  // namespace stereotrack
