#pragma once

// SIGINT and SIGTERM for long runs: the first asks the runner to stop after the frame in hand,
// so every output is flushed and closed as at a normal end; a second exits at once.

#include <atomic>

namespace stereotrack::apps {

// Installs the handlers (once) and returns the flag they set.
const std::atomic<bool>* StopOnSignals();

// Sets the same flag from the program itself (the viewer's quit key).
void RequestStop();

}  // namespace stereotrack::apps
