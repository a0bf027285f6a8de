#pragma once

// The command line as a library, for the binary's main() and the Python module alike: the
// subcommand table (commands.h) on one CLI11 app, and one command run with its printed output
// captured.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace stereotrack::apps {

// Adds every subcommand and the global flags (-v, --version) to `app`; `verbosity` receives
// -v's value.
void AddCommands(CLI::App& app, int* verbosity);

// Sets stereotrack's and OpenCV's logging for -v 0, 1 or 2 (OpenCV's own lines show at 2 only:
// they come before, and say less than, our message about the same file).
void SetVerbosity(int verbosity);

// Runs one command line (`args` without the program's name, e.g. {"simulate", "pen", "--out",
// "scene"}) and returns what it printed on stdout (for --help, the help). Throws UsageError
// with CLI11's message for flags it refuses, and whatever the command throws.
std::string RunCommand(const std::vector<std::string>& args);

}  // namespace stereotrack::apps
