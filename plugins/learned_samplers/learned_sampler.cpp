#include "learned_sampler.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "metropolis.h"
#include "refinery/config.h"
#include "refinery/error.h"

namespace refinery::learned {

namespace {

void checkBounds(const SampleContext& context) {
  const Bounds& b = context.bounds;
  if (b.lower.size() != b.upper.size()) {
    throw PluginError("learned sampler: parameter '" + context.parameter +
                      "' has bounds of different sizes (" + std::to_string(b.lower.size()) +
                      " and " + std::to_string(b.upper.size()) + ")");
  }
  for (Eigen::Index i = 0; i < b.lower.size(); ++i) {
    if (!std::isfinite(b.lower[i]) || !std::isfinite(b.upper[i]) || b.lower[i] > b.upper[i]) {
      throw PluginError("learned sampler: parameter '" + context.parameter + "' dimension " +
                        std::to_string(i) + " has invalid bounds [" + std::to_string(b.lower[i]) +
                        ", " + std::to_string(b.upper[i]) + "]");
    }
  }
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return "[" + out + "]";
}

std::vector<std::string> missingFrom(const std::vector<std::string>& a,
                                     const std::vector<std::string>& b) {
  std::vector<std::string> out;
  for (const auto& name : a) {
    if (std::find(b.begin(), b.end(), name) == b.end()) out.push_back(name);
  }
  return out;
}

}  // namespace

LearnedSampler::LearnedSampler(LearnedSettings settings) : settings_(std::move(settings)) {}

void LearnedSampler::checkLength(const std::string& type, const Eigen::VectorXd& theta,
                                 int dimension) const {
  const int expected = settings_.features.size(dimension);
  if (theta.size() == expected) return;
  throw ConfigError((source_.empty() ? std::string("learned sampler") : source_) + ": theta." +
                    type + " has " + std::to_string(theta.size()) + " numbers, but the features " +
                    joined(settings_.features.names()) + " give " + std::to_string(expected) +
                    " for " + std::to_string(dimension) + "-D values");
}

const Eigen::VectorXd& LearnedSampler::thetaFor(const std::string& type, int dimension) {
  auto it = theta_.find(type);
  if (it == theta_.end()) {
    it = theta_.emplace(type, Eigen::VectorXd::Zero(settings_.features.size(dimension))).first;
  }
  checkLength(type, it->second, dimension);
  return it->second;
}

const Eigen::VectorXd* LearnedSampler::theta(const std::string& type) const {
  const auto it = theta_.find(type);
  return it == theta_.end() ? nullptr : &it->second;
}

void LearnedSampler::setTheta(const std::string& type, Eigen::VectorXd theta) {
  theta_[type] = std::move(theta);
}

ParameterValue LearnedSampler::sample(const SampleContext& context, Rng& rng) {
  checkBounds(context);
  const int dim = context.bounds.dimension();
  const Eigen::VectorXd theta = thetaFor(context.type, dim);
  const FeatureContext features = makeFeatureContext(context);
  const FeatureSet& f = settings_.features;
  const int m = settings_.expectation_samples;

  Eigen::VectorXd x;
  Eigen::VectorXd expectation = Eigen::VectorXd::Zero(theta.size());
  Eigen::VectorXd buffer;
  if ((theta.array() == 0.0).all()) {
    // Uniform: exact and cheap, no chain.
    x = uniformIn(context.bounds, rng);
    for (int i = 0; i < m; ++i) {
      f.evaluateInto(features, uniformIn(context.bounds, rng), buffer);
      expectation += buffer;
    }
  } else {
    const auto log_density = [&](const Eigen::VectorXd& value) {
      f.evaluateInto(features, value, buffer);
      return theta.dot(buffer);
    };
    const MetropolisSettings& mh = settings_.metropolis;
    MetropolisChain chain(context.bounds, log_density, mh.proposal_scale, rng);
    chain.advance(mh.burn_in);
    x = chain.state();
    MetropolisChain second(context.bounds, log_density, mh.proposal_scale, rng);
    second.advance(mh.burn_in);
    for (int i = 0; i < m; ++i) {
      second.advance(mh.thin);
      f.evaluateInto(features, second.state(), buffer);
      expectation += buffer;
    }
  }
  expectation /= m;

  last_deviation_ = f.evaluate(features, x) - expectation;
  Episode& episode = episode_[context.type];
  if (episode.samples == 0) episode.deviation_sum = Eigen::VectorXd::Zero(theta.size());
  episode.deviation_sum += last_deviation_;
  ++episode.samples;
  last_type_ = context.type;
  return ParameterValue{x};
}

void LearnedSampler::observe(double reward) {
  // A reward before any sample has nothing to be credited to.
  if (last_type_.empty()) return;
  episode_[last_type_].reward += reward;
}

void LearnedSampler::update(double step_size) {
  if (!std::isfinite(step_size))
    throw PluginError("learned sampler: update() with a step size that is not a finite number");
  for (const auto& [type, episode] : episode_) {
    if (episode.samples == 0) continue;
    Eigen::VectorXd& theta = theta_.at(type);
    // Zucker et al.: θ ← θ + α (R(ξ) / ε) Σ_i (f(x_i) − E_q[f]).
    theta += step_size * (episode.reward / episode.samples) * episode.deviation_sum;
  }
  episode_.clear();
}

double LearnedSampler::logDensity(const SampleContext& context, const Eigen::VectorXd& x) const {
  const int dim = context.bounds.dimension();
  const auto it = theta_.find(context.type);
  if (it == theta_.end()) return 0.0;
  checkLength(context.type, it->second, dim);
  return it->second.dot(settings_.features.evaluate(makeFeatureContext(context), x));
}

void LearnedSampler::addReference(const SampleContext& context,
                                  const std::vector<Eigen::VectorXd>& values, Rng& rng) {
  checkBounds(context);
  if (values.empty()) return;
  const int dim = context.bounds.dimension();
  const int length = thetaFor(context.type, dim).size();
  const FeatureContext features = makeFeatureContext(context);
  const FeatureSet& f = settings_.features;
  ReferenceExample example;
  example.mean = Eigen::VectorXd::Zero(length);
  Eigen::VectorXd buffer;
  for (const auto& value : values) {
    f.evaluateInto(features, value, buffer);
    example.mean += buffer;
  }
  example.mean /= static_cast<double>(values.size());
  example.uniform.resize(kReferencePoints, length);
  for (int i = 0; i < kReferencePoints; ++i) {
    f.evaluateInto(features, uniformIn(context.bounds, rng), buffer);
    example.uniform.row(i) = buffer.transpose();
  }
  references_[context.type].push_back(std::move(example));
}

std::vector<std::string> LearnedSampler::fitReference(double l2) {
  std::vector<std::string> lines;
  for (const auto& [type, examples] : references_) {
    const ReferenceFitResult fit = learned::fitReference(examples, l2);
    theta_[type] = fit.theta;
    char text[200];
    std::snprintf(text, sizeof text,
                  "%s: %zu contexts, %d Newton steps, |gradient| %.1e, %.3f nats per value "
                  "over uniform, |theta| %.2f",
                  type.c_str(), examples.size(), fit.iterations, fit.gradient_norm, fit.objective,
                  fit.theta.norm());
    lines.emplace_back(text);
  }
  references_.clear();
  episode_.clear();
  last_type_.clear();
  return lines;
}

YAML::Node LearnedSampler::save() const {
  YAML::Node out;
  YAML::Node names(YAML::NodeType::Sequence);
  for (const auto& name : settings_.features.names()) names.push_back(name);
  names.SetStyle(YAML::EmitterStyle::Flow);
  out["features"] = names;
  YAML::Node theta(YAML::NodeType::Map);
  for (const auto& [type, values] : theta_) {
    YAML::Node list(YAML::NodeType::Sequence);
    for (Eigen::Index i = 0; i < values.size(); ++i) list.push_back(values[i]);
    list.SetStyle(YAML::EmitterStyle::Flow);
    theta[type] = list;
  }
  out["theta"] = theta;
  return out;
}

void LearnedSampler::load(const YAML::Node& weights, const std::string& source) {
  ConfigReader reader(weights, source, "");
  const std::vector<std::string> names = reader.require<std::vector<std::string>>("features");
  const std::vector<std::string>& configured = settings_.features.names();
  if (names != configured) {
    const auto only_file = missingFrom(names, configured);
    const auto only_config = missingFrom(configured, names);
    std::string what;
    if (!only_file.empty()) what += "; only in the file: " + joined(only_file);
    if (!only_config.empty()) what += "; only in the config: " + joined(only_config);
    if (what.empty()) what = "; the same names in a different order";
    reader.failAt("features", "the weights' features " + joined(names) +
                                  " differ from the configured " + joined(configured) + what);
  }
  const YAML::Node theta_node = reader.child("theta");
  reader.finish();
  if (!theta_node.IsDefined() || theta_node.IsNull()) reader.fail("missing required key 'theta'");
  if (!theta_node.IsMap()) reader.failAt("theta", "expected a mapping of parameter types to lists");

  std::map<std::string, Eigen::VectorXd> loaded;
  for (const auto& item : theta_node) {
    const std::string type = item.first.as<std::string>();
    const YAML::Node list = item.second;
    const std::string where = nodeLocation(source, list) + ": theta." + type;
    if (!list.IsSequence()) throw ConfigError(where + ": expected a list of numbers");
    Eigen::VectorXd values(static_cast<Eigen::Index>(list.size()));
    for (std::size_t i = 0; i < list.size(); ++i) {
      double v = 0.0;
      try {
        v = list[i].as<double>();
      } catch (const YAML::Exception&) {
        throw ConfigError(nodeLocation(source, list[i]) + ": theta." + type + "[" +
                          std::to_string(i) + "]: expected a number, got '" +
                          (list[i].IsScalar() ? list[i].Scalar() : std::string("a collection")) +
                          "'");
      }
      if (!std::isfinite(v)) {
        throw ConfigError(nodeLocation(source, list[i]) + ": theta." + type + "[" +
                          std::to_string(i) + "]: not a finite number (" + list[i].Scalar() + ")");
      }
      values[static_cast<Eigen::Index>(i)] = v;
    }
    // The length is checked here against every dimension a feature list can give; for
    // dimension-dependent features (rbf) again on first use, when the dimension is known.
    bool fits = false;
    std::string expected;
    for (int dim = 1; dim <= 3; ++dim) {
      const int n = settings_.features.size(dim);
      fits = fits || values.size() == n;
      if (dim == 1 || settings_.features.sizeDependsOnDimension())
        expected += (expected.empty() ? "" : " or ") + std::to_string(n);
      if (!settings_.features.sizeDependsOnDimension()) break;
    }
    if (!fits) {
      throw ConfigError(where + ": has " + std::to_string(values.size()) +
                        " numbers, but the features " + joined(configured) + " give " + expected);
    }
    loaded[type] = values;
  }
  theta_ = std::move(loaded);
  episode_.clear();
  last_type_.clear();
  source_ = source;
}

}  // namespace refinery::learned
