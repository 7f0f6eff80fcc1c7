#include "plugins_output.h"

namespace refinery::app {

nlohmann::json pluginsJson(PluginLoader& loader, bool verbose) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& info : loader.list()) {
    out.push_back({{"name", info.name},
                   {"interface", toString(info.interface)},
                   {"library", info.library.string()},
                   {"abi_version", info.abi_version},
                   {"description", info.description}});
  }
  if (!verbose) return out;
  nlohmann::json attempts = nlohmann::json::array();
  for (const auto& attempt : loader.attempts()) {
    attempts.push_back({{"library", attempt.path.string()},
                        {"accepted", attempt.accepted},
                        {"outcome", attempt.outcome}});
  }
  nlohmann::json paths = nlohmann::json::array();
  for (const auto& dir : loader.searchPath()) paths.push_back(dir.string());
  return {{"plugins", out}, {"search_path", paths}, {"libraries", attempts}};
}

}  // namespace refinery::app
