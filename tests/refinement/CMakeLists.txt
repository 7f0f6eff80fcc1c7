refinery_add_test(refiner_test LABELS sanitize SOURCES refiner_test.cpp)
refinery_add_test(refinement_bookkeeping_test LABELS sanitize SOURCES refinement_bookkeeping_test.cpp)
# The tally of failed steps that `refinery run` prints for a run it could not solve.
refinery_add_test(failure_tally_test SOURCES failure_tally_test.cpp LINK_LIBRARIES refinery_app)
# The learned refinement rules: the stall return, the resample pick, the fit from traces.
refinery_add_test(refinement_rules_test LABELS sanitize SOURCES refinement_rules_test.cpp)
