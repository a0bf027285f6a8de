#pragma once

// `stereotrack rig refine`, a subcommand of `rig`.

#include <CLI/CLI.hpp>

namespace stereotrack::apps {

void AddRigRefineCommand(CLI::App* rig);

}  // namespace stereotrack::apps
