#pragma once
// The plugin loader the tests use: only the plugins of this build tree.

#include "refinery/plugin_loader.h"

namespace refinery::test {

/// Only the plugins of this build tree (no environment, no installed ones).
inline PluginLoader::Options buildTreePlugins() {
  PluginLoader::Options options;
  options.paths = {REFINERY_PLUGIN_DIR};
  options.use_environment = false;
  options.use_default_paths = false;
  return options;
}

}  // namespace refinery::test
