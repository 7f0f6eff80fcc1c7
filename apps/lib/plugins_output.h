#pragma once
// The JSON of `refinery plugins --json`, shared by the CLI and the Python module's
// refinery.plugins().

#include <nlohmann/json.hpp>

#include "refinery/plugin_loader.h"

namespace refinery::app {

/// Without `verbose`: an array of {name, interface, library, abi_version, description}.
/// With it: {plugins: that array, search_path: [...], libraries: [{library, accepted, outcome}]}.
nlohmann::json pluginsJson(PluginLoader& loader, bool verbose);

}  // namespace refinery::app
