# The stack domain: the tower generator, the PDDL it writes (planned by ff and checked by
# the validator), the scene-file form and its errors, and towers built end to end.
refinery_add_test(stack_test LABELS sanitize SOURCES stack_test.cpp
  LINK_LIBRARIES stack_objects manipulation_objects)
