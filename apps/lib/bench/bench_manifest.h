#pragma once
/// @file
/// DIR/bench.json: which bench a result folder holds (the config, a fingerprint of its
/// contents, the code that ran it, --quick, the shard). `refinery bench merge` refuses
/// folders of different benches or code, `--resume` refuses a folder of another bench, and
/// `refinery bench compare` finds the config of each folder in it.

#include <filesystem>
#include <string>

#include "bench/bench_config.h"

namespace refinery::app {

struct BenchManifest {
  std::string config;       ///< the bench config as given on the command line
  std::string config_file;  ///< the same, absolute (merge and compare load it from here)
  std::string fingerprint;  ///< benchFingerprint of the config
  std::string code;         ///< benchCodeVersion of the binary that ran it
  bool quick = false;
  int shard = 1;  ///< 1-based
  int shards = 1;

  std::string json() const;
  /// Throws Error naming the file (and the key) when it is missing or malformed.
  static BenchManifest read(const std::filesystem::path& file);
  /// The first key in which `other` is another bench ("" when it is the same one; the
  /// shard is not compared).
  std::string differingKey(const BenchManifest& other) const;
};

/// A hash (hex) of what fixes the results: the bench config's text, every system's run
/// config text for every scenario, and --quick. Paths do not count, so a cluster node
/// with the checkout elsewhere has the same fingerprint.
std::string benchFingerprint(const BenchConfig& config);

/// Refinery's version and the commit it was built from (`git describe --dirty`).
std::string benchCodeVersion();

}  // namespace refinery::app
