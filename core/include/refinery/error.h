#pragma once
/// @file
/// The error hierarchy. Exceptions are for bad input and broken setups only; outcomes
/// that planning expects (no plan, timeout, collision) are status values. Every message
/// names the file, line or key at fault, in the form "file:line:column: what is wrong".

#include <stdexcept>
#include <string>

namespace refinery {

/// Base of every error Refinery throws.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message);
  ~Error() override;
};

/// A run config, scene or weights file is malformed or names something that is not there.
class ConfigError : public Error {
 public:
  using Error::Error;
  ~ConfigError() override;
};

/// A plugin could not be found, loaded or created, or failed inside its own code.
class PluginError : public Error {
 public:
  using Error::Error;
  ~PluginError() override;
};

/// A robot model (URDF, SRDF, mesh) is malformed or inconsistent.
class ModelError : public Error {
 public:
  using Error::Error;
  ~ModelError() override;
};

/// A PDDL domain or problem is malformed or uses an unsupported feature.
class PddlError : public Error {
 public:
  using Error::Error;
  ~PddlError() override;
};

/// "file:line:column" (line and column omitted when 0), the prefix of located messages.
std::string formatLocation(const std::string& file, int line = 0, int column = 0);

}  // namespace refinery
