#pragma once
// The Python view of what a sampler is given: SampleContext with its bounds, frame, scene,
// scene state, plan parameters and typed plan steps, and the run's Rng. Vectors are numpy
// arrays, poses 4x4 numpy arrays. A context and what it points to are valid during the
// call of sample()/enumerate()/log_density() only (they are the refiner's own objects,
// not copies: a copy per sample would cost more than the sample).

#include <pybind11/pybind11.h>

namespace refinery::python {

void bindSampleTypes(pybind11::module_& module);

}  // namespace refinery::python
