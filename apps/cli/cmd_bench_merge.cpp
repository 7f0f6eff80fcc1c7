// `refinery bench merge DIR1 DIR2 … --out DIR [--ompl-log DIR]`: joins the folders of
// `refinery bench … --shard K/N` into the folder one unsharded run would have written
// (runs.jsonl, table1.md/csv/svg, weights/; timings aside, byte for byte). It refuses
// folders of different benches or code, says which shards are missing, and which are
// unfinished (and how to finish them).
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <tuple>

#include <unistd.h>

#include "bench/bench_config.h"
#include "bench/bench_manifest.h"
#include "bench/bench_ompl_log.h"
#include "bench/bench_outputs.h"
#include "bench/bench_plan.h"
#include "bench/bench_runs_file.h"
#include "bench/bench_shard.h"
#include "bench_subcommands.h"
#include "refinery/atomic_file.h"
#include "refinery/error.h"

namespace refinery::app {
namespace {

namespace fs = std::filesystem;

struct MergeOptions {
  std::vector<std::string> dirs;
  std::string out;
  std::string ompl_log;
};

std::string fileText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The shards' manifests, checked to be the N shards of one bench, each once.
std::vector<BenchManifest> readShardManifests(const std::vector<std::string>& dirs) {
  std::vector<BenchManifest> manifests;
  std::map<int, std::string> seen;  // shard -> its folder
  for (const std::string& dir : dirs) {
    const fs::path file = fs::path(dir) / "bench.json";
    BenchManifest manifest = BenchManifest::read(file);
    if (!manifests.empty()) {
      const std::string key = manifests.front().differingKey(manifest);
      if (!key.empty()) {
        throw Error(file.string() + ": key '" + key + "' differs from " + dirs.front() +
                    "/bench.json: the folders hold different benches (config, --quick, code "
                    "or shard count)");
      }
    }
    const auto [at, inserted] = seen.emplace(manifest.shard, dir);
    if (!inserted) {
      throw Error(file.string() + ": key 'shard': shard " + std::to_string(manifest.shard) +
                  " is also in " + at->second);
    }
    manifests.push_back(std::move(manifest));
  }
  const int count = manifests.front().shards;
  std::string missing;
  for (int k = 1; k <= count; ++k) {
    if (seen.count(k) == 0) missing += (missing.empty() ? "" : ", ") + std::to_string(k);
  }
  if (!missing.empty()) {
    throw Error("bench merge: shards " + missing + " of " + std::to_string(count) +
                " are missing (run `refinery bench " + manifests.front().config + " --shard K/" +
                std::to_string(count) + "` for them)");
  }
  return manifests;
}

int runMerge(const MergeOptions& options) {
  const std::vector<BenchManifest> manifests = readShardManifests(options.dirs);
  const BenchManifest& first = manifests.front();
  BenchConfig config = BenchConfig::load(first.config_file);
  if (first.quick) config = config.quickVersion();
  if (benchFingerprint(config) != first.fingerprint) {
    throw Error(first.config_file +
                ": changed since the shards ran (bench.json key "
                "'fingerprint'); run them again");
  }
  const BenchPlan plan = makeBenchPlan(config);

  std::vector<BenchRunRecord> runs;
  for (std::size_t i = 0; i < options.dirs.size(); ++i) {
    const fs::path dir = options.dirs[i];
    const BenchManifest& manifest = manifests[i];
    const BenchPlan part =
        benchShardPlan(config, plan, BenchShard{manifest.shard, manifest.shards});
    std::set<std::tuple<std::size_t, BenchScenario, int>> expected;
    for (const BenchBatch& batch : part.batches) {
      for (int env : batch.environments) expected.insert({batch.system, batch.scenario, env});
    }
    std::size_t finished = 0;
    for (BenchRunRecord& run : readBenchRuns(dir / "runs.jsonl", config)) {
      if (expected.count({run.system_index, run.scenario, run.environment}) == 0) {
        throw Error((dir / "runs.jsonl").string() + ": run " + run.system + ", scenario " +
                    run.scenario.text() + ", environment " + std::to_string(run.environment) +
                    " is not of shard " + std::to_string(manifest.shard) + "/" +
                    std::to_string(manifest.shards));
      }
      if (!run.ran()) continue;
      ++finished;
      runs.push_back(std::move(run));
    }
    if (finished != expected.size()) {
      throw Error(
          dir.string() + ": shard " + std::to_string(manifest.shard) + "/" +
          std::to_string(manifest.shards) + " has " + std::to_string(expected.size() - finished) +
          " of " + std::to_string(expected.size()) +
          " runs not run; finish it with `refinery bench " + manifest.config +
          (manifest.quick ? " --quick" : "") + " --shard " + std::to_string(manifest.shard) + "/" +
          std::to_string(manifest.shards) + " --resume " + dir.string() + "`");
    }
  }
  sortBenchRuns(runs);

  const fs::path out = options.out;
  fs::create_directories(out);
  BenchManifest merged = first;
  merged.shard = 1;
  merged.shards = 1;
  writeFileAtomically(out / "bench.json", merged.json());
  for (const std::string& dir : options.dirs) {
    const fs::path weights = fs::path(dir) / "weights";
    if (!fs::is_directory(weights)) continue;
    fs::create_directories(out / "weights");
    for (const auto& entry : fs::directory_iterator(weights)) {
      if (entry.path().extension() != ".yaml") continue;  // not the temporaries of a crash
      writeFileAtomically(out / "weights" / entry.path().filename(), fileText(entry.path()));
    }
  }
  BenchOutputText text;
  text.config = first.config;
  text.quick = first.quick;
  std::string sources;
  for (const std::string& dir : options.dirs) sources += " " + dir;
  text.notes.push_back("Command: `refinery bench merge" + sources + " --out " + options.out +
                       "`: " + std::to_string(manifests.size()) + " shards of `refinery bench " +
                       first.config + (first.quick ? " --quick" : "") + "`; " +
                       std::to_string(runs.size()) + " of " + std::to_string(runs.size()) +
                       " runs finished.");
  writeBenchOutputs(out, config, runs, text);
  if (!options.ompl_log.empty()) {
    double total = 0.0;  // the shards ran apart: their runs' time, not a wall time
    for (const BenchRunRecord& run : runs) total += run.wall_time_s;
    writeBenchOmplLogs(options.ompl_log, config, runs,
                       BenchOmplLogInfo{first.config, benchHostname(), benchDateNow(), total});
  }
  std::cout << "bench merge: " << manifests.size() << " shards, " << runs.size() << " runs of "
            << first.config << (first.quick ? " (--quick)" : "") << "\n"
            << "  wrote " << (out / "table1.md").string()
            << ", table1.csv, table1.svg, runs.jsonl, bench.json"
            << (config.ladder.scenarios.empty() ? "" : ", ladder.csv, ladder.svg") << "\n";
  return kExitOk;
}

}  // namespace

std::string benchHostname() {
  char name[256] = {};
  if (::gethostname(name, sizeof(name) - 1) != 0) return "unknown";
  return name;
}

std::string benchDateNow() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  ::gmtime_r(&now, &utc);
  char text[64];
  std::strftime(text, sizeof(text), "%Y-%m-%d %H:%M:%S UTC", &utc);
  return text;
}

Command addBenchMergeCommand(CLI::App& bench) {
  auto options = std::make_shared<MergeOptions>();
  auto* app = bench.add_subcommand(
      "merge", "Join the folders of `bench --shard K/N` into the folder of one unsharded run");
  app->add_option("dirs", options->dirs, "The shards' output folders")->required();
  app->add_option("--out", options->out, "Output folder")->required();
  app->add_option("--ompl-log", options->ompl_log,
                  "Also write OMPL benchmark logs here (one per scenario)");
  return Command{app, [options] { return runMerge(*options); }};
}

}  // namespace refinery::app
