// Two plugins of different interfaces in one library, for the loader's tests.
#include "refinery/config.h"
#include "refinery/sdk/register.h"

namespace {

class ConstantSampler final : public refinery::ParameterSampler {
 public:
  explicit ConstantSampler(double value) : value_(value) {}
  refinery::ParameterValue sample(const refinery::SampleContext& context, refinery::Rng&) override {
    refinery::ParameterValue out;
    out.values = Eigen::VectorXd::Constant(context.bounds.dimension(), value_);
    return out;
  }

 private:
  double value_;
};

class NoopPlanner final : public refinery::TaskPlanner {
 public:
  refinery::TaskPlanResult plan(const refinery::pddl::Task&, refinery::Deadline) override {
    refinery::TaskPlanResult result;
    result.status = refinery::TaskPlanStatus::Unsolvable;
    result.message = "the no-op planner never finds a plan";
    return result;
  }
};

}  // namespace

class ConstantSamplerFactory final : public refinery::SamplerFactory {
 public:
  std::string description() const override { return "always the same value (test plugin)"; }
  std::unique_ptr<refinery::ParameterSampler> create(
      const std::string&, const YAML::Node& config,
      const refinery::PluginContext& context) const override {
    refinery::ConfigReader reader(config, context.config_file, context.key_path);
    reader.allow("plugin");
    const double value = reader.get<double>("value", 0.5);
    reader.finish();
    return std::make_unique<ConstantSampler>(value);
  }
};

class NoopPlannerFactory final : public refinery::TaskPlannerFactory {
 public:
  std::unique_ptr<refinery::TaskPlanner> create(const std::string&, const YAML::Node&,
                                                const refinery::PluginContext&) const override {
    return std::make_unique<NoopPlanner>();
  }
};

REFINERY_REGISTER_SAMPLER(ConstantSamplerFactory, "test_constant")
REFINERY_REGISTER_TASK_PLANNER(NoopPlannerFactory, "test_noop")
