# Timed trajectories: the rest-at-corners time parameterisation and its independent checker,
# and the `timing:` config and URDF velocity limits.
refinery_add_test(timing_test LABELS sanitize SOURCES time_parameterization_test.cpp
  timing_config_test.cpp)
