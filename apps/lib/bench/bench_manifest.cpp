#include "bench/bench_manifest.h"

#include <cstdint>
#include <fstream>
#include <iomanip>
#include <sstream>

#include <nlohmann/json.hpp>

#include "refinery/error.h"
#include "refinery/version.h"
#include "refinery_build_id.h"

namespace refinery::app {

namespace fs = std::filesystem;

namespace {

/// FNV-1a, 64 bits: stable across compilers and machines (std::hash is not).
void fnv1a(std::uint64_t& hash, const std::string& text) {
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
}

std::string fileText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": cannot read");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

std::string benchFingerprint(const BenchConfig& config) {
  std::uint64_t hash = 14695981039346656037ull;
  // Each piece with its length, so that moving text from one file to the next changes it.
  auto add = [&hash](const std::string& text) {
    fnv1a(hash, std::to_string(text.size()) + ":");
    fnv1a(hash, text);
  };
  add(fileText(config.file));
  for (const BenchSystem& system : config.systems) {
    for (const BenchScenario& scenario : config.scenarios)
      add(fileText(config.systemConfigPath(system, scenario)));
  }
  add(config.quick_mode ? "quick" : "full");
  std::ostringstream hex;
  hex << std::hex << std::setw(16) << std::setfill('0') << hash;
  return hex.str();
}

std::string benchCodeVersion() {
  return std::string("refinery ") + REFINERY_VERSION_STRING + " " + REFINERY_BUILD_ID;
}

std::string BenchManifest::json() const {
  nlohmann::ordered_json json;
  json["config"] = config;
  json["config_file"] = config_file;
  json["fingerprint"] = fingerprint;
  json["code"] = code;
  json["quick"] = quick;
  json["shard"] = shard;
  json["shards"] = shards;
  return json.dump(2) + "\n";
}

BenchManifest BenchManifest::read(const fs::path& file) {
  std::ifstream in(file);
  if (!in) {
    throw Error(file.string() + ": not found (a folder written by `refinery bench` has one)");
  }
  const nlohmann::json json = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!json.is_object()) throw Error(file.string() + ": not a JSON object");
  BenchManifest manifest;
  std::string key;
  try {
    auto get = [&](const char* name, auto& field) {
      key = name;
      json.at(name).get_to(field);
    };
    get("config", manifest.config);
    get("config_file", manifest.config_file);
    get("fingerprint", manifest.fingerprint);
    get("code", manifest.code);
    get("quick", manifest.quick);
    get("shard", manifest.shard);
    get("shards", manifest.shards);
  } catch (const nlohmann::json::exception&) {
    throw Error(file.string() + ": key '" + key + "' is missing or has the wrong type");
  }
  if (manifest.shards < 1 || manifest.shard < 1 || manifest.shard > manifest.shards) {
    throw Error(file.string() + ": key 'shard': " + std::to_string(manifest.shard) +
                " is not one of 1.." + std::to_string(manifest.shards));
  }
  return manifest;
}

std::string BenchManifest::differingKey(const BenchManifest& other) const {
  if (fingerprint != other.fingerprint) return "fingerprint";
  if (quick != other.quick) return "quick";
  if (code != other.code) return "code";
  if (shards != other.shards) return "shards";
  return "";
}

}  // namespace refinery::app
