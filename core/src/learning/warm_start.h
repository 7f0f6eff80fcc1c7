#pragma once
/// @file
/// The trainer's warm start (training.warm_start, docs/learning.md): theta fitted by maximum
/// likelihood to a reference sampler's values in the contexts its own refinements meet.

#include <cstdint>
#include <string>
#include <vector>

#include "refinery/deadline.h"

namespace refinery {

class Pipeline;

struct WarmStartReport {
  int problems = 0;               ///< problems refined with the reference sampler
  std::size_t examples = 0;       ///< contexts given to the learnable samplers
  std::vector<std::string> fits;  ///< one line per parameter type, from fitReference()
};

/// Refines training.warm_start.problems problems (seeds derived from `seed`) with the
/// reference sampler in place of every learnable one, L resamples each; every context a
/// learnable type is sampled in becomes an example of it; then fits each learnable sampler.
WarmStartReport warmStart(Pipeline& pipeline, std::uint64_t seed, Deadline deadline);

}  // namespace refinery
