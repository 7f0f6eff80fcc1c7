#pragma once
// Subcommand registry of the refinery executable. A subcommand file does
//
//   static const refinery::app::RegisterCommand registration(30, [](CLI::App& root) {
//     auto* app = root.add_subcommand("plan", "...");
//     auto options = std::make_shared<Options>();  // bound to the app's flags
//     return refinery::app::Command{app, [options] { return runPlan(*options); }};
//   });
//
// The number orders the subcommands in --help.

#include <functional>
#include <vector>

#include <CLI/CLI.hpp>

namespace refinery::app {

/// Exit codes shared by every subcommand.
enum ExitCode : int { kExitOk = 0, kExitNoSolution = 1, kExitBadInput = 2 };

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

using CommandSetup = std::function<Command(CLI::App& root)>;

struct RegisteredCommand {
  int order;
  CommandSetup setup;
};

/// Every subcommand registered by the files linked into the executable.
std::vector<RegisteredCommand>& commandRegistry();

struct RegisterCommand {
  RegisterCommand(int order, CommandSetup setup);
};

}  // namespace refinery::app
