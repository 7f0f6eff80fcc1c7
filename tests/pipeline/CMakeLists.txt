# The Pipeline's loop with a fake domain (no geometry): replanning on a failure's fact,
# the facts forgotten when they leave no plan, the replan bound, the deadline.
refinery_add_test(pipeline_test LABELS sanitize SOURCES fake_domain_pipeline_test.cpp)
