#pragma once
/// @file
/// The conformance suite every ParameterSampler must pass (Refinery's `uniform` and
/// `baseline` do; so should a third-party one), with extra checks for a LearnableSampler.
/// GoogleTest, value-parameterised over a factory function, so it does not care how a
/// sampler is made (plugin loader, direct construction).
///
/// Use it from ONE test source of your project (it defines the tests):
///
///     #include <refinery/sdk/conformance/sampler.h>
///     using refinery::testing::SamplerConformance;   // the fixture
///     INSTANTIATE_TEST_SUITE_P(MyPlugin, SamplerConformance,
///         ::testing::Values(refinery::testing::SamplerFactoryParam{
///             "my_sampler", [] { return std::shared_ptr<refinery::ParameterSampler>(
///                                    std::make_unique<MySampler>()); }}),
///         refinery::testing::SamplerFactoryParam::name);
///
/// and link GTest::gtest_main and refinery::sdk. A LearnableSampler instantiates
/// LearnableSamplerConformance as well, with the same kind of parameter (its factory must
/// make LearnableSamplers). The contexts sampled default to the three
/// parameter types of the pick-place scenarios (grasp_pose and putdown_pose: a 30 cm cube
/// around the object; base_pose: a 1 m square), with no scene; pass your own in `contexts`
/// when your sampler serves other types or needs a scene.
///
/// What is checked (each a TEST_P below): every sample has the bounds' dimension, is finite
/// and lies inside the bounds; the same seed gives the same samples from a fresh sampler;
/// when canEnumerate(), enumerate() is non-empty, repeatable, inside the bounds and every
/// sample() is one of its values, and otherwise enumerate() throws PluginError.
/// LearnableSamplerConformance: logDensity() is finite on its samples; after
/// observe() and update(), save() -> load() into a fresh sampler gives the same weights, the
/// same log densities and the same samples; load() refuses weights whose feature names
/// differ with a ConfigError naming the source.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include "refinery/error.h"
#include "refinery/parameter_sampler.h"
#include "refinery/rng.h"

namespace refinery::testing {

/// Makes a fresh sampler (each call a new, untrained instance).
using SamplerFactoryFn = std::function<std::shared_ptr<ParameterSampler>()>;

/// A context of parameter type `type` (and role `role`, plan_steps.h) with bounds
/// [-half, half]^dimension.
inline SampleContext cubeContext(const std::string& type, const std::string& target, int dimension,
                                 double half, const std::string& role = "") {
  SampleContext context;
  context.parameter = type + "_" + target;
  context.type = type;
  context.role = role;
  context.target = target;
  context.bounds.lower = Eigen::VectorXd::Constant(dimension, -half);
  context.bounds.upper = Eigen::VectorXd::Constant(dimension, half);
  return context;
}

/// The parameter types of the pick-place scenarios, with the bounds the interface layer
/// gives them (plugins/manipulation/manipulation_plan.cpp).
inline std::vector<SampleContext> pickPlaceContexts() {
  return {cubeContext("grasp_pose", "can1", 3, 0.15, "grasp"),
          cubeContext("putdown_pose", "goal", 3, 0.15, "place"),
          cubeContext("base_pose", "can1", 2, 0.5, "base")};
}

struct SamplerFactoryParam {
  std::string label;  ///< a C identifier: it names the instantiated tests
  SamplerFactoryFn make;
  /// The contexts every check samples in (the parameter types the sampler serves).
  std::vector<SampleContext> contexts = pickPlaceContexts();
  /// Samples drawn per context and check.
  int samples = 200;

  /// For INSTANTIATE_TEST_SUITE_P's name generator.
  static std::string name(const ::testing::TestParamInfo<SamplerFactoryParam>& info) {
    return info.param.label;
  }
};

inline void PrintTo(const SamplerFactoryParam& param, std::ostream* os) {
  *os << param.label;
}

/// The fixture: sampler() makes a fresh sampler through the parameter's factory.
class SamplerConformance : public ::testing::TestWithParam<SamplerFactoryParam> {
 protected:
  std::shared_ptr<ParameterSampler> sampler() const {
    auto s = GetParam().make();
    if (!s) throw Error("the conformance factory '" + GetParam().label + "' returned null");
    return s;
  }
  const std::vector<SampleContext>& contexts() const { return GetParam().contexts; }
  int samples() const { return GetParam().samples; }
};

/// The fixture of the learnable checks: learnable() makes a fresh LearnableSampler.
class LearnableSamplerConformance : public SamplerConformance {
 protected:
  std::shared_ptr<LearnableSampler> learnable() const {
    auto s = std::dynamic_pointer_cast<LearnableSampler>(sampler());
    if (!s)
      throw Error("the conformance factory '" + GetParam().label +
                  "' does not make a LearnableSampler");
    return s;
  }
};
// A project with only plain samplers instantiates SamplerConformance alone.
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(LearnableSamplerConformance);

/// Why `value` is not a valid sample in `context` ("" when it is).
inline std::string sampleProblem(const SampleContext& context, const ParameterValue& value) {
  const Bounds& b = context.bounds;
  if (value.values.size() != b.lower.size()) {
    return "has " + std::to_string(value.values.size()) + " values, the bounds " +
           std::to_string(b.lower.size());
  }
  for (Eigen::Index i = 0; i < value.values.size(); ++i) {
    const double x = value.values[i];
    if (!std::isfinite(x) || x < b.lower[i] || x > b.upper[i]) {
      return "value " + std::to_string(i) + " = " + std::to_string(x) + " is outside [" +
             std::to_string(b.lower[i]) + ", " + std::to_string(b.upper[i]) + "]";
    }
  }
  return "";
}

/// Draws `count` samples per context, contexts interleaved, from one Rng.
inline std::vector<ParameterValue> drawInterleaved(ParameterSampler& sampler,
                                                   const std::vector<SampleContext>& contexts,
                                                   int count, Rng& rng) {
  std::vector<ParameterValue> out;
  for (int k = 0; k < count; ++k)
    for (const auto& context : contexts) out.push_back(sampler.sample(context, rng));
  return out;
}

/// Trains `sampler` a little: samples, a reward for each (higher for values near the
/// bounds' upper corner, so that the gradient is not zero), and one update().
inline void trainBriefly(LearnableSampler& sampler, const std::vector<SampleContext>& contexts,
                         Rng& rng) {
  for (int episode = 0; episode < 3; ++episode) {
    for (int k = 0; k < 8; ++k) {
      for (const auto& context : contexts) {
        const ParameterValue v = sampler.sample(context, rng);
        const Eigen::VectorXd span = context.bounds.upper - context.bounds.lower;
        const Eigen::VectorXd unit =
            (v.values - context.bounds.lower).cwiseQuotient(span.cwiseMax(1e-12));
        sampler.observe(unit.size() > 0 ? unit.mean() : 0.0);
      }
    }
    sampler.update(0.1);
  }
}

}  // namespace refinery::testing

namespace refinery::testing {

TEST_P(SamplerConformance, SamplesLieInsideTheBounds) {
  auto s = sampler();
  Rng rng(7);
  for (const auto& context : contexts()) {
    for (int k = 0; k < samples(); ++k) {
      const ParameterValue v = s->sample(context, rng);
      const std::string problem = sampleProblem(context, v);
      ASSERT_EQ(problem, "") << "sample " << k << " of type '" << context.type << "'";
    }
  }
}

TEST_P(SamplerConformance, TheSameSeedGivesTheSameSamples) {
  auto a = sampler();
  auto b = sampler();
  Rng rng_a(2024), rng_b(2024);
  const auto first = drawInterleaved(*a, contexts(), samples() / 4 + 1, rng_a);
  const auto second = drawInterleaved(*b, contexts(), samples() / 4 + 1, rng_b);
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    ASSERT_EQ(first[i].values.size(), second[i].values.size()) << "sample " << i;
    EXPECT_TRUE(first[i].values == second[i].values)
        << "sample " << i << ": " << first[i].values.transpose() << " vs "
        << second[i].values.transpose();
  }
}

TEST_P(SamplerConformance, EnumerateAgreesWithSample) {
  auto s = sampler();
  if (!s->canEnumerate()) {
    for (const auto& context : contexts())
      EXPECT_THROW(s->enumerate(context), PluginError)
          << "canEnumerate() is false, so enumerate() must throw PluginError";
    return;
  }
  Rng rng(11);
  for (const auto& context : contexts()) {
    const auto listed = s->enumerate(context);
    ASSERT_FALSE(listed.empty()) << "type '" << context.type << "'";
    const auto again = s->enumerate(context);
    ASSERT_EQ(listed.size(), again.size()) << "enumerate() must be repeatable";
    for (std::size_t i = 0; i < listed.size(); ++i) {
      EXPECT_EQ(sampleProblem(context, listed[i]), "") << "enumerated value " << i;
      EXPECT_TRUE(listed[i].values == again[i].values) << "enumerate() must be repeatable";
    }
    for (int k = 0; k < samples(); ++k) {
      const ParameterValue v = s->sample(context, rng);
      const bool listed_value = std::any_of(listed.begin(), listed.end(), [&](const auto& e) {
        return e.values.size() == v.values.size() && (e.values - v.values).norm() <= 1e-9;
      });
      ASSERT_TRUE(listed_value) << "sample " << v.values.transpose() << " of type '" << context.type
                                << "' is not one of the enumerated values";
    }
  }
}

TEST_P(LearnableSamplerConformance, LogDensityIsFiniteOnSamples) {
  auto s = learnable();
  Rng rng(5);
  for (const auto& context : contexts()) {
    for (int k = 0; k < samples() / 4 + 1; ++k) {
      const ParameterValue v = s->sample(context, rng);
      const double log_q = s->logDensity(context, v.values);
      ASSERT_TRUE(std::isfinite(log_q))
          << "logDensity of " << v.values.transpose() << " is " << log_q;
    }
  }
}

TEST_P(LearnableSamplerConformance, SaveLoadRoundTrips) {
  auto trained = learnable();
  Rng train_rng(3);
  trainBriefly(*trained, contexts(), train_rng);
  const YAML::Node weights = trained->save();
  ASSERT_TRUE(weights.IsMap()) << "save() must give a mapping {features, theta}";
  ASSERT_TRUE(weights["features"]) << YAML::Dump(weights);
  ASSERT_TRUE(weights["theta"]) << YAML::Dump(weights);

  auto restored = learnable();
  // Through text, as a weights file would carry them.
  restored->load(YAML::Load(YAML::Dump(weights)), "conformance_weights.yaml");
  EXPECT_EQ(YAML::Dump(restored->save()), YAML::Dump(weights));

  Rng rng_a(99), rng_b(99);
  for (const auto& context : contexts()) {
    for (int k = 0; k < 10; ++k) {
      const ParameterValue a = trained->sample(context, rng_a);
      const ParameterValue b = restored->sample(context, rng_b);
      ASSERT_TRUE(a.values == b.values) << "type '" << context.type << "': " << a.values.transpose()
                                        << " vs " << b.values.transpose();
      EXPECT_DOUBLE_EQ(trained->logDensity(context, a.values),
                       restored->logDensity(context, a.values));
    }
  }
}

TEST_P(LearnableSamplerConformance, LoadRefusesOtherFeatures) {
  auto trained = learnable();
  Rng rng(3);
  trainBriefly(*trained, contexts(), rng);
  YAML::Node weights = YAML::Load(YAML::Dump(trained->save()));
  weights["features"].push_back("refinery_conformance_no_such_feature");
  auto fresh = learnable();
  try {
    fresh->load(weights, "conformance_weights.yaml");
    ADD_FAILURE() << "load() accepted weights with an unknown feature";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("conformance_weights.yaml"), std::string::npos)
        << e.what();
  }
}

}  // namespace refinery::testing
