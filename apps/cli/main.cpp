// refinery: the command-line front end. Errors from bad input (refinery::Error) print one
// line and exit 2; "no solution within the limits" is exit 1, decided by each subcommand.
#include <algorithm>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "command.h"
#include "error_text.h"
#include "refinery/error.h"
#include "refinery/version.h"

namespace refinery::app {

std::vector<RegisteredCommand>& commandRegistry() {
  static std::vector<RegisteredCommand> registry;
  return registry;
}

RegisterCommand::RegisterCommand(int order, CommandSetup setup) {
  commandRegistry().push_back({order, std::move(setup)});
}

}  // namespace refinery::app

int main(int argc, char** argv) {
  using namespace refinery::app;
  CLI::App app{
      "Refinery: task and motion planning by plan refinement with learned proposal "
      "distributions"};
  app.set_version_flag("--version", std::string("refinery ") + REFINERY_VERSION_STRING +
                                        " (plugin ABI " +
                                        std::to_string(REFINERY_PLUGIN_ABI_VERSION) + ")");
  app.require_subcommand(1);

  auto& registry = commandRegistry();
  std::stable_sort(registry.begin(), registry.end(),
                   [](const auto& a, const auto& b) { return a.order < b.order; });
  std::vector<Command> commands;
  commands.reserve(registry.size());
  for (const auto& entry : registry) commands.push_back(entry.setup(app));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    // CLI11 uses 0 for --help/--version; any real parse error is bad input.
    return code == 0 ? kExitOk : kExitBadInput;
  }

  try {
    for (const auto& command : commands) {
      if (command.app != nullptr && command.app->parsed()) return command.run();
    }
  } catch (const refinery::Error& e) {
    std::cerr << "refinery: error: " << oneLine(e.what()) << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "refinery: internal error: " << oneLine(e.what()) << "\n";
    return kExitBadInput;
  }
  return kExitOk;
}
