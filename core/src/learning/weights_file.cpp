#include "refinery/learning/weights_file.h"

#include <cmath>

#include "refinery/atomic_file.h"
#include "refinery/config.h"
#include "refinery/error.h"

namespace refinery {

namespace {

/// theta must be a mapping of parameter types to lists of finite numbers: a NaN or an
/// infinity would silently turn every density into NaN.
void checkTheta(const std::string& file, const std::string& key_path, const YAML::Node& node) {
  if (!node.IsMap()) {
    throw ConfigError(nodeLocation(file, node) + ": " + key_path +
                      ": expected a mapping with 'features' and 'theta'");
  }
  const YAML::Node theta = node["theta"];
  if (!theta.IsDefined() || theta.IsNull()) {
    throw ConfigError(nodeLocation(file, node) + ": " + key_path +
                      ": missing required key 'theta'");
  }
  if (!theta.IsMap()) {
    throw ConfigError(nodeLocation(file, theta) + ": " + key_path +
                      ".theta: expected a mapping of parameter types to lists of numbers");
  }
  for (const auto& entry : theta) {
    const std::string where = key_path + ".theta." + entry.first.as<std::string>();
    if (!entry.second.IsSequence()) {
      throw ConfigError(nodeLocation(file, entry.second) + ": " + where +
                        ": expected a list of numbers");
    }
    for (const auto& value : entry.second) {
      double x = 0.0;
      try {
        x = value.as<double>();
      } catch (const YAML::Exception&) {
        throw ConfigError(nodeLocation(file, value) + ": " + where + ": expected a number, got '" +
                          value.Scalar() + "'");
      }
      if (!std::isfinite(x)) {
        throw ConfigError(nodeLocation(file, value) + ": " + where +
                          ": weights must be finite numbers, got '" + value.Scalar() + "'");
      }
    }
  }
}

std::map<std::string, YAML::Node> readSamplers(ConfigReader& parent, const std::string& key) {
  if (!parent.has(key)) parent.fail("missing required key '" + key + "'");
  ConfigReader reader = parent.childReader(key);
  std::map<std::string, YAML::Node> samplers;
  for (const auto& entry : reader.node()) {
    const std::string name = entry.first.as<std::string>();
    reader.allow(name);
    checkTheta(reader.file(), reader.qualified(name), entry.second);
    samplers[name] = entry.second;
  }
  return samplers;
}

/// `with_rules`: the rules were fitted, so how many problems they came from is said too.
YAML::Node trainingNode(const TrainingSettings& t, bool with_rules) {
  YAML::Node node(YAML::NodeType::Map);
  node["problems"] = t.problems;
  node["samples_per_problem"] = t.samples_per_problem;
  node["episode_length"] = t.episode_length;
  node["step_size"] = t.step_size;
  node["reward_baseline"] = t.reward_baseline;
  if (t.reward_violations) node["reward_violations"] = true;
  if (with_rules) node["rule_problems"] = t.rule_problems;
  YAML::Node rewards(YAML::NodeType::Map);
  rewards["ik_infeasible"] = t.rewards.ik_infeasible;
  rewards["ik_feasible"] = t.rewards.ik_feasible;
  rewards["motion_failure"] = t.rewards.motion_failure;
  rewards["motion_success"] = t.rewards.motion_success;
  node["rewards"] = rewards;
  if (t.warm_start.enabled) {
    YAML::Node warm(YAML::NodeType::Map);
    warm["sampler"] = YAML::Clone(t.warm_start.sampler.settings);
    warm["problems"] = t.warm_start.problems;
    warm["l2"] = t.warm_start.l2;
    warm["draws"] = t.warm_start.draws;
    node["warm_start"] = warm;
  }
  return node;
}

YAML::Node samplersNode(const std::map<std::string, YAML::Node>& samplers) {
  YAML::Node node(YAML::NodeType::Map);
  for (const auto& [key, value] : samplers) node[key] = value;
  return node;
}

}  // namespace

WeightsFile WeightsFile::read(const std::filesystem::path& path) {
  const std::string file = path.string();
  const YAML::Node root = loadYamlFile(path);
  if (!root.IsDefined() || root.IsNull()) throw ConfigError(file + ": the weights file is empty");
  ConfigReader top(root, file, "");
  const std::string format = top.require<std::string>("format");
  if (format != kFormat) {
    top.failAt("format", "not a weights file: format is '" + format + "', expected '" +
                             std::string(kFormat) + "'");
  }
  const long long version = top.getInt("version", -1, -1000000, 1000000);
  if (!top.has("version")) top.fail("missing required key 'version'");
  if (version != kVersion) {
    top.failAt("version", "weights file format version " + std::to_string(version) +
                              ", but this Refinery reads version " + std::to_string(kVersion));
  }
  WeightsFile weights;
  weights.config = top.get<std::string>("config", "");
  weights.seed = top.require<std::uint64_t>("seed");
  {
    if (!top.has("training")) top.fail("missing required key 'training'");
    ConfigReader training = top.childReader("training");
    weights.training = TrainingSettings::read(training);
  }
  weights.samplers = readSamplers(top, "samplers");
  if (top.has("refinement_rules"))
    weights.rules = RefinementRules::fromYaml(top.child("refinement_rules"), file);
  const YAML::Node history = top.child("history");
  if (history.IsDefined() && !history.IsNull()) {
    if (!history.IsSequence()) {
      throw ConfigError(nodeLocation(file, history) + ": history: expected a list of snapshots");
    }
    for (std::size_t i = 0; i < history.size(); ++i) {
      ConfigReader item(history[i], file, "history[" + std::to_string(i) + "]");
      WeightsSnapshot snapshot;
      snapshot.problems_done = static_cast<int>(item.getInt("problems_done", 0, 0, 100000000));
      if (!item.has("problems_done")) item.fail("missing required key 'problems_done'");
      snapshot.mean_reward = item.require<double>("mean_reward");
      if (!std::isfinite(snapshot.mean_reward)) item.failAt("mean_reward", "must be finite");
      snapshot.samplers = readSamplers(item, "samplers");
      item.finish();
      weights.history.push_back(std::move(snapshot));
    }
  }
  top.finish();
  return weights;
}

std::string WeightsFile::toYaml() const {
  YAML::Emitter out;
  out.SetDoublePrecision(17);  // theta round-trips exactly
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << kFormat;
  out << YAML::Key << "version" << YAML::Value << kVersion;
  out << YAML::Key << "config" << YAML::Value << config;
  out << YAML::Key << "seed" << YAML::Value << seed;
  out << YAML::Key << "training" << YAML::Value << YAML::Flow
      << trainingNode(training, !rules.empty());
  out << YAML::Key << "samplers" << YAML::Value << samplersNode(samplers);
  if (!rules.empty()) out << YAML::Key << "refinement_rules" << YAML::Value << rules.toYaml();
  out << YAML::Key << "history" << YAML::Value << YAML::BeginSeq;
  for (const auto& snapshot : history) {
    out << YAML::BeginMap;
    out << YAML::Key << "problems_done" << YAML::Value << snapshot.problems_done;
    out << YAML::Key << "mean_reward" << YAML::Value << snapshot.mean_reward;
    out << YAML::Key << "samplers" << YAML::Value << samplersNode(snapshot.samplers);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void WeightsFile::write(const std::filesystem::path& file) const {
  writeFileAtomically(file, toYaml());
}

void loadWeights(const WeightsFile& weights, const std::string& source,
                 const std::map<std::string, ParameterSampler*>& samplers_by_key) {
  for (const auto& [key, node] : weights.samplers) {
    const auto it = samplers_by_key.find(key);
    if (it == samplers_by_key.end()) {
      std::string known;
      for (const auto& entry : samplers_by_key) known += (known.empty() ? "" : ", ") + entry.first;
      throw ConfigError(source + ": samplers." + key +
                        ": the config has no sampler of that name (its samplers: " + known + ")");
    }
    auto* learnable = dynamic_cast<LearnableSampler*>(it->second);
    if (learnable == nullptr) {
      throw ConfigError(source + ": samplers." + key +
                        ": the config's sampler for it is not learnable (not a learned sampler)");
    }
    // The sampler names lines of `source`, the file the nodes come from.
    learnable->load(node, source);
  }
  for (const auto& [key, sampler] : samplers_by_key) {
    if (dynamic_cast<LearnableSampler*>(sampler) != nullptr && !weights.samplers.count(key)) {
      throw ConfigError(source + ": samplers: missing required key '" + key +
                        "' (the config's learned sampler of that name)");
    }
  }
}

}  // namespace refinery
