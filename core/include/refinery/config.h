#pragma once
/// @file
/// Strict reading of YAML settings. Every error names the file, the line and column, and
/// the key path, e.g.
///   "run.yaml:12:5: plugins.samplers.grasp_pose: unknown key 'weigths' (valid keys: plugin,
///   weights)".

#include <filesystem>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "refinery/error.h"

namespace refinery {

/// Parses a YAML file. Throws ConfigError "file: cannot read" or "file:line:col: <parser message>".
YAML::Node loadYamlFile(const std::filesystem::path& file);

/// "file:line:col" of a node (1-based), or just the file when the node has no mark.
std::string nodeLocation(const std::string& file, const YAML::Node& node);

/// Reads one YAML mapping, remembering which keys were read, so that finish() can refuse
/// the others by name. A null node reads as an empty mapping (every key takes its default).
class ConfigReader {
 public:
  /// `key_path` is where the mapping sits ("" for the top level, "plugins.motion_planner").
  ConfigReader(YAML::Node node, std::string file, std::string key_path);

  const std::string& file() const { return file_; }
  const std::string& keyPath() const { return key_path_; }
  const YAML::Node& node() const { return node_; }

  bool has(const std::string& key) const;
  /// Marks a key as known without reading it (e.g. `plugin`, read by the caller).
  void allow(const std::string& key);

  /// The value of `key` converted to T, or `fallback` when absent.
  template <class T>
  T get(const std::string& key, const T& fallback) {
    allow(key);
    const YAML::Node value = node_[key];
    if (!value.IsDefined() || value.IsNull()) return fallback;
    return convert<T>(key, value);
  }
  /// The value of `key`; a ConfigError when absent.
  template <class T>
  T require(const std::string& key) {
    allow(key);
    const YAML::Node value = node_[key];
    if (!value.IsDefined() || value.IsNull()) fail("missing required key '" + key + "'");
    return convert<T>(key, value);
  }
  /// A number that must be > 0 (or >= 0 when `allow_zero`).
  double getPositive(const std::string& key, double fallback, bool allow_zero = false);
  /// An integer in [min, max].
  long long getInt(const std::string& key, long long fallback, long long min, long long max);
  /// A string that must be one of `choices`.
  std::string getChoice(const std::string& key, const std::string& fallback,
                        const std::vector<std::string>& choices);
  /// A path, resolved against `base` when relative; "" when absent and not required.
  std::filesystem::path getPath(const std::string& key, const std::filesystem::path& base,
                                bool required = false);
  /// The raw node of `key` (marked as known); undefined when absent.
  YAML::Node child(const std::string& key);
  /// A reader for the mapping at `key` (a ConfigError if it is there but not a mapping).
  ConfigReader childReader(const std::string& key);

  /// Throws ConfigError for the first key that was never read or allowed, listing the valid keys.
  void finish() const;
  /// The same, the message followed by hint(key) (e.g. where such a key belongs instead).
  void finish(const std::function<std::string(const std::string& key)>& hint) const;

  /// The text of a key of this mapping (e.g. `item.first` while iterating over node()); a
  /// key that is not a plain scalar (YAML allows lists and mappings as keys) is a
  /// ConfigError located at it.
  std::string keyText(const YAML::Node& key) const;

  /// Throws ConfigError located at this mapping.
  [[noreturn]] void fail(const std::string& message) const;
  /// Throws ConfigError located at the value of `key`.
  [[noreturn]] void failAt(const std::string& key, const std::string& message) const;

  /// "key_path.key" (or "key" at the top level).
  std::string qualified(const std::string& key) const;

 private:
  template <class T>
  T convert(const std::string& key, const YAML::Node& value) const {
    try {
      return value.as<T>();
    } catch (const YAML::Exception&) {
      failAt(key, "expected " + typeName<T>() + ", got '" + describe(value) + "'");
    }
  }
  template <class T>
  static std::string typeName();
  static std::string describe(const YAML::Node& value);

  YAML::Node node_;
  std::string file_;
  std::string key_path_;
  std::set<std::string> known_;
};

template <>
inline std::string ConfigReader::typeName<double>() {
  return "a number";
}
template <>
inline std::string ConfigReader::typeName<int>() {
  return "an integer";
}
template <>
inline std::string ConfigReader::typeName<long long>() {
  return "an integer";
}
template <>
inline std::string ConfigReader::typeName<unsigned long>() {
  return "a non-negative integer";
}
template <>
inline std::string ConfigReader::typeName<unsigned long long>() {
  return "a non-negative integer";
}
template <>
inline std::string ConfigReader::typeName<bool>() {
  return "true or false";
}
template <>
inline std::string ConfigReader::typeName<std::string>() {
  return "a string";
}
template <>
inline std::string ConfigReader::typeName<std::vector<std::string>>() {
  return "a list of strings";
}
template <>
inline std::string ConfigReader::typeName<std::vector<double>>() {
  return "a list of numbers";
}

}  // namespace refinery
