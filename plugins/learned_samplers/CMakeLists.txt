# The `learned` sampler (Chitnis et al. 2016, Sec. V): exp-linear distributions over the bounds,
# sampled by Metropolis, trained by policy gradient. Everything but the registration is an
# object library, so tests/learning can link the features and the sampler directly.
refinery_add_plugin_objects(learned_samplers_objects INCLUDE_DIR "${CMAKE_CURRENT_SOURCE_DIR}"
  SOURCES
    features/feature_context.cpp
    features/feature_table.cpp
    features/height.cpp
    features/obstruction_approach.cpp
    features/obstruction_distance.cpp
    features/plan_alignment.cpp
    features/rbf.cpp
    features/target_distance.cpp
    feature_set.cpp
    learned_sampler.cpp
    learned_settings.cpp
    metropolis.cpp
    reference_fit.cpp)

refinery_add_plugin(learned_samplers SOURCES learned_sampler_factory.cpp
  LINK_LIBRARIES learned_samplers_objects)
