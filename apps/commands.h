#pragma once

// The subcommand table of the stereotrack binary: each command lives in its own file and
// registers itself on the top-level CLI11 app. A command's callback does the work; it throws
// stereotrack::Error for bad input (exit 1) and UsageError for bad flags (exit 2).

#include <CLI/CLI.hpp>

namespace stereotrack::apps {

void AddBallCommand(CLI::App& app);
void AddBenchCommand(CLI::App& app);
void AddBoardCommand(CLI::App& app);
void AddCalibrateCommand(CLI::App& app);
void AddCalibrateTimeCommand(CLI::App& app);
void AddDemoCommand(CLI::App& app);
void AddEvalCommand(CLI::App& app);
void AddGoalCommand(CLI::App& app);
void AddMarkerPenCommand(CLI::App& app);
void AddPenCommand(CLI::App& app);
void AddPlanesCommand(CLI::App& app);
void AddRigCommand(CLI::App& app);
void AddSimulateCommand(CLI::App& app);

}  // namespace stereotrack::apps
