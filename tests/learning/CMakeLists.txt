# The `learned` sampler: gradient estimate, Metropolis goodness of fit, weights files,
# config errors, determinism, features. Links the plugin's objects for the feature tests
# and loads the plugin itself (REFINERY_PLUGIN_DIR) for the config tests.
refinery_add_test(learned_sampler_test SOURCES
  learned_gradient_test.cpp
  learned_metropolis_test.cpp
  learned_weights_test.cpp
  learned_config_test.cpp
  learned_features_test.cpp
  learned_warm_start_test.cpp
  LINK_LIBRARIES learned_samplers_objects)

# Training of learned samplers (core's Trainer, the weights file, the CLI).
refinery_add_test(trainer_test SOURCES trainer_test.cpp)
refinery_add_test(weights_file_test SOURCES weights_file_test.cpp)
# These run real scenarios: the executable and its plugins must be built.
refinery_add_test(cli_learning_test SOURCES cli_learning_test.cpp)
refinery_add_test(training_improves_test SOURCES training_improves_test.cpp)
# The CLI's progress bar (in refinery_app).
refinery_add_test(progress_bar_test SOURCES progress_bar_test.cpp LINK_LIBRARIES refinery_app)
# The learned refinement rules through the CLI: fitted after the samplers, switched off.
refinery_add_test(cli_rules_test SOURCES cli_rules_test.cpp)
