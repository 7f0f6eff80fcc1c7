# Hand-coded samplers: `uniform` (uniform over the parameter's bounds); the discretized
# distributions of the original system come with the refinement issue.
refinery_add_plugin(baseline_samplers SOURCES uniform_sampler.cpp)
