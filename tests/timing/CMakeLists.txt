# Timed trajectories: the rest-at-corners time parameterisation and its independent checker,
# the `timing:` config and URDF velocity limits, every example config's trajectories checked
# against the limits, and the times in `refinery run --json`.
refinery_add_test(timing_test LABELS sanitize SOURCES time_parameterization_test.cpp
  timing_config_test.cpp)
refinery_add_test(timing_examples_test SOURCES timing_examples_test.cpp TIMEOUT 600)
refinery_add_test(timing_cli_test LABELS sanitize SOURCES timing_cli_test.cpp)
