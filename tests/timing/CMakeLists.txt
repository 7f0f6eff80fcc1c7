# Timed trajectories: the rest-at-corners time parameterisation and its independent checker.
refinery_add_test(timing_test LABELS sanitize SOURCES time_parameterization_test.cpp)
