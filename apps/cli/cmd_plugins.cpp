// `refinery plugins [--json] [--verbose] [--path DIR...]`: what the loader finds.
#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "command.h"
#include "plugins_output.h"
#include "refinery/plugin_loader.h"

namespace refinery::app {
namespace {

struct PluginsOptions {
  bool json = false;
  bool verbose = false;
  std::vector<std::string> paths;
};

int runPlugins(const PluginsOptions& options) {
  PluginLoader::Options loader_options;
  for (const auto& path : options.paths) loader_options.paths.emplace_back(path);
  PluginLoader loader(loader_options);
  const auto plugins = loader.list();

  if (options.json) {
    const nlohmann::json out = pluginsJson(loader, options.verbose);
    std::cout << out.dump(2) << "\n";
    return kExitOk;
  }

  if (plugins.empty()) {
    std::cout << "no plugins found\n";
  } else {
    std::cout << fmt::format("{:<16} {:<16} {:<4} {}\n", "interface", "name", "abi", "library");
    for (const auto& info : plugins) {
      std::cout << fmt::format("{:<16} {:<16} {:<4} {}\n", toString(info.interface), info.name,
                               info.abi_version, info.library.string());
      if (options.verbose && !info.description.empty()) {
        std::cout << fmt::format("{:<16} {}\n", "", info.description);
      }
    }
  }
  if (options.verbose) {
    std::cout << "\nsearch path:\n";
    for (const auto& dir : loader.searchPath()) {
      std::error_code ec;
      std::cout << "  " << dir.string()
                << (std::filesystem::is_directory(dir, ec) ? "" : "  (no such folder)") << "\n";
    }
    std::cout << "libraries:\n";
    for (const auto& attempt : loader.attempts()) {
      std::cout << "  " << (attempt.accepted ? "[ok]      " : "[refused] ") << attempt.path.string()
                << ": " << attempt.outcome << "\n";
    }
  }
  return kExitOk;
}

const RegisterCommand registration(10, [](CLI::App& root) {
  auto options = std::make_shared<PluginsOptions>();
  auto* app =
      root.add_subcommand("plugins", "List the plugins found (name, interface, ABI, library)");
  app->add_flag("--json", options->json,
                "Print a JSON array of {name, interface, library, abi_version}");
  app->add_flag("-v,--verbose", options->verbose,
                "Also show every folder searched and every library tried, and why it was refused");
  app->add_option("--path", options->paths, "Extra folders to search first");
  return Command{app, [options] { return runPlugins(*options); }};
});

}  // namespace
}  // namespace refinery::app
