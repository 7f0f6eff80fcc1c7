# The `learned` sampler: gradient estimate, Metropolis goodness of fit, weights files,
# config errors, determinism, features. Links the plugin's objects for the feature tests
# and loads the plugin itself (REFINERY_PLUGIN_DIR) for the config tests.
refinery_add_test(learned_sampler_test SOURCES
  learned_gradient_test.cpp
  learned_metropolis_test.cpp
  learned_weights_test.cpp
  learned_config_test.cpp
  learned_features_test.cpp
  LINK_LIBRARIES learned_samplers_objects)
add_dependencies(learned_sampler_test learned_samplers)
