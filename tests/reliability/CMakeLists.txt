# Reliability of whole runs through the CLI: the same config and seed give the same run;
# --time-limit ends pathological runs (exit 1, a clear status) instead of letting them hang.
refinery_add_test(reliability_determinism_test SOURCES determinism_test.cpp LABELS sanitize
  TIMEOUT 600)
refinery_add_test(reliability_deadline_test SOURCES deadline_test.cpp LABELS sanitize
  TIMEOUT 300)
foreach(test reliability_determinism_test reliability_deadline_test)
  add_dependencies(${test} refinery ff_task ompl_motion bullet_collision fcl_collision
    baseline_samplers)
endforeach()
