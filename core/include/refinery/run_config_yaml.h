#pragma once
/// @file
/// A run config from YAML already in memory: the text of `file` as read, then changed (e.g.
/// some keys replaced by a sweep of `refinery bench`). Kept out of run_config.h so that only
/// the code that needs it includes yaml-cpp's node building.

#include <filesystem>

#include "refinery/run_config.h"

namespace refinery {

/// As RunConfig::load(file, weights_must_exist), from `root` instead of the file's text;
/// relative paths still resolve against the folder of `file`, and messages name it.
RunConfig runConfigFromYaml(const YAML::Node& root, const std::filesystem::path& file,
                            bool weights_must_exist);

}  // namespace refinery
