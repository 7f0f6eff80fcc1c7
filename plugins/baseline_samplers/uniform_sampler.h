#pragma once
// The `uniform` sampler: every value inside the parameter's bounds is equally likely.

#include "refinery/parameter_sampler.h"

namespace refinery::baseline {

class UniformSampler final : public ParameterSampler {
 public:
  ParameterValue sample(const SampleContext& context, Rng& rng) override;
};

}  // namespace refinery::baseline
