# Hand-coded samplers: `uniform` (uniform over the parameter's bounds) and `baseline` (the
# discretized distributions of the original system, which can enumerate for backtracking).
refinery_add_plugin(baseline_samplers SOURCES uniform_sampler.cpp hand_coded_sampler.cpp)
