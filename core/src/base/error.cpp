#include "refinery/error.h"

namespace refinery {

// Out-of-line destructors anchor the vtables (and type_info) in core, so an exception
// thrown inside a plugin is caught by type in core.
Error::Error(const std::string& message) : std::runtime_error(message) {}
Error::~Error() = default;
ConfigError::~ConfigError() = default;
PluginError::~PluginError() = default;
ModelError::~ModelError() = default;
PddlError::~PddlError() = default;

std::string formatLocation(const std::string& file, int line, int column) {
  std::string out = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    out += ":" + std::to_string(line);
    if (column > 0) out += ":" + std::to_string(column);
  }
  return out;
}

}  // namespace refinery
