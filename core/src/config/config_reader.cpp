#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <yaml-cpp/depthguard.h>

#include "refinery/config.h"

namespace refinery {

YAML::Node loadYamlFile(const std::filesystem::path& file) {
  // A folder opens as a stream that reads nothing: it would pass for an empty file.
  if (std::filesystem::is_directory(file))
    throw ConfigError(file.string() + ": is a folder, not a YAML file");
  std::ifstream in(file);
  if (!in) throw ConfigError(file.string() + ": cannot read the file (missing or not readable)");
  std::stringstream text;
  text << in.rdbuf();
  try {
    return YAML::Load(text.str());
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's own text for this is "bad file".
    throw ConfigError(formatLocation(file.string(), e.mark.line + 1, e.mark.column + 1) +
                      ": malformed YAML: nested " + std::to_string(e.depth()) +
                      " levels deep, too deep to read");
  } catch (const YAML::ParserException& e) {
    throw ConfigError(formatLocation(file.string(), e.mark.line + 1, e.mark.column + 1) +
                      ": malformed YAML: " + e.msg);
  }
}

std::string nodeLocation(const std::string& file, const YAML::Node& node) {
  if (!node.IsDefined() || node.Mark().is_null()) return formatLocation(file);
  return formatLocation(file, node.Mark().line + 1, node.Mark().column + 1);
}

ConfigReader::ConfigReader(YAML::Node node, std::string file, std::string key_path)
    : node_(std::move(node)), file_(std::move(file)), key_path_(std::move(key_path)) {
  if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap()) {
    fail("expected a mapping of keys to values, got '" + describe(node_) + "'");
  }
}

bool ConfigReader::has(const std::string& key) const {
  if (!node_.IsMap()) return false;
  const YAML::Node value = node_[key];
  return value.IsDefined() && !value.IsNull();
}

void ConfigReader::allow(const std::string& key) {
  known_.insert(key);
}

std::string ConfigReader::qualified(const std::string& key) const {
  return key_path_.empty() ? key : key_path_ + "." + key;
}

void ConfigReader::fail(const std::string& message) const {
  const std::string where = key_path_.empty() ? "" : key_path_ + ": ";
  throw ConfigError(nodeLocation(file_, node_) + ": " + where + message);
}

void ConfigReader::failAt(const std::string& key, const std::string& message) const {
  const YAML::Node value = node_.IsMap() ? node_[key] : YAML::Node();
  const std::string location =
      value.IsDefined() ? nodeLocation(file_, value) : nodeLocation(file_, node_);
  throw ConfigError(location + ": " + qualified(key) + ": " + message);
}

double ConfigReader::getPositive(const std::string& key, double fallback, bool allow_zero) {
  const double value = get<double>(key, fallback);
  if (!std::isfinite(value) || value < 0.0 || (!allow_zero && value == 0.0)) {
    failAt(key, std::string("must be a finite number ") + (allow_zero ? ">= 0" : "> 0") + ", got " +
                    describe(node_[key]));
  }
  return value;
}

long long ConfigReader::getInt(const std::string& key, long long fallback, long long min,
                               long long max) {
  const long long value = get<long long>(key, fallback);
  if (value < min || value > max) {
    failAt(key, "must be an integer in [" + std::to_string(min) + ", " + std::to_string(max) +
                    "], got " + std::to_string(value));
  }
  return value;
}

std::string ConfigReader::getChoice(const std::string& key, const std::string& fallback,
                                    const std::vector<std::string>& choices) {
  const std::string value = get<std::string>(key, fallback);
  for (const auto& choice : choices) {
    if (choice == value) return value;
  }
  std::string list;
  for (const auto& choice : choices) list += (list.empty() ? "" : ", ") + choice;
  failAt(key, "unknown value '" + value + "' (valid: " + list + ")");
}

std::filesystem::path ConfigReader::getPath(const std::string& key,
                                            const std::filesystem::path& base, bool required) {
  const std::string text = required ? require<std::string>(key) : get<std::string>(key, "");
  if (text.empty()) return {};
  std::filesystem::path path(text);
  if (path.is_relative()) path = base / path;
  return path.lexically_normal();
}

YAML::Node ConfigReader::child(const std::string& key) {
  allow(key);
  return node_.IsMap() ? node_[key] : YAML::Node();
}

ConfigReader ConfigReader::childReader(const std::string& key) {
  allow(key);
  const YAML::Node value = node_.IsMap() ? node_[key] : YAML::Node();
  if (value.IsDefined() && !value.IsNull() && !value.IsMap()) {
    failAt(key, "expected a mapping of keys to values, got '" + describe(value) + "'");
  }
  return ConfigReader(value, file_, qualified(key));
}

std::string ConfigReader::keyText(const YAML::Node& key) const {
  if (!key.IsScalar()) {
    const std::string where = key_path_.empty() ? "" : key_path_ + ": ";
    throw ConfigError(nodeLocation(file_, key) + ": " + where + "expected a key name, got " +
                      (key.IsDefined() && !key.IsNull() ? describe(key) : "an empty key"));
  }
  return key.Scalar();
}

void ConfigReader::finish() const {
  finish(nullptr);
}

void ConfigReader::finish(const std::function<std::string(const std::string& key)>& hint) const {
  if (!node_.IsMap()) return;
  for (const auto& item : node_) {
    const std::string key = keyText(item.first);
    if (known_.count(key) != 0) continue;
    std::string valid;
    for (const auto& k : known_) valid += (valid.empty() ? "" : ", ") + k;
    const std::string where = key_path_.empty() ? "" : key_path_ + ": ";
    throw ConfigError(nodeLocation(file_, item.first) + ": " + where + "unknown key '" + key +
                      "' (valid keys: " + (valid.empty() ? "none" : valid) + ")" +
                      (hint ? hint(key) : std::string()));
  }
}

std::string ConfigReader::describe(const YAML::Node& value) {
  if (!value.IsDefined()) return "nothing";
  if (value.IsScalar()) {
    // Quoted in one-line errors: a long or binary value is cut and its control characters
    // shown as '?', so that the message stays one readable line.
    constexpr std::size_t kMaxShown = 40;
    std::string text = value.Scalar();
    if (text.size() > kMaxShown) {
      std::size_t cut = kMaxShown;  // not inside a UTF-8 sequence
      while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
      text = text.substr(0, cut) + "...";
    }
    for (char& c : text) {
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
    }
    return text;
  }
  if (value.IsSequence()) return "a list";
  if (value.IsMap()) return "a mapping";
  return "null";
}

}  // namespace refinery
