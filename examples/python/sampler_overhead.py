"""What a call of a Python sampler costs next to a C++ one.

Draws N grasp samples in a C++ loop (Sampler.sample_many: as a refiner calls a sampler)
from the C++ `uniform` plugin and from `PyUniform` below, which does the same in Python,
and prints the time per sample of each and the difference: the overhead of a Python
sampler (taking the GIL, wrapping the context and the Rng, converting the numpy result).

    PYTHONPATH=build/python python3 examples/python/sampler_overhead.py [N]
"""

import sys
import time

import numpy as np

import refinery


class PyUniform(refinery.ParameterSampler):
    """Uniform over the bounds, in Python"""

    def sample(self, context, rng):
        return rng.uniform(context.bounds.lower, context.bounds.upper)


def per_sample_us(sampler, context, n, repeats=5):
    """The best of `repeats` timings of n samples, in microseconds per sample."""
    best = float("inf")
    for repeat in range(repeats):
        rng = refinery.Rng(repeat)
        start = time.perf_counter()
        sampler.sample_many(context, rng, n)
        best = min(best, time.perf_counter() - start)
    return best / n * 1e6


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 20000
    refinery.register_sampler("py_uniform", PyUniform)
    context = refinery.SampleContext(
        "grasp_pose", refinery.Bounds(-0.15 * np.ones(3), 0.15 * np.ones(3)), "can1")
    cpp = per_sample_us(refinery.make_sampler("uniform"), context, n)
    python = per_sample_us(refinery.make_sampler("py_uniform"), context, n)
    print(f"{n} samples, best of 5: C++ uniform {cpp:.2f} us/sample, "
          f"Python uniform {python:.2f} us/sample, overhead {python - cpp:.2f} us/sample")


if __name__ == "__main__":
    main()
