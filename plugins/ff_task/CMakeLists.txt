# `ff`: the FF planner (h_FF, enforced hill-climbing with helpful actions, greedy
# best-first fallback; Hoffmann and Nebel 2001) over its own grounding of the PDDL task.
# The search and the grounder are an object library, so that tests/pddl and the
# benchmarks can call them directly.
# Grounding: grounding.cpp (entry point) over lifted_task.cpp (the task numbered),
# reachability.cpp (phase 1), instantiation.cpp and clauses.cpp (phase 2). Search:
# ff_search.cpp (entry point) over relaxed_plan.cpp (h_FF), search_context.cpp (what the
# searches share), enforced_hill_climbing.cpp and best_first.cpp.
add_library(ff_task_objects OBJECT
  grounding.cpp
  lifted_task.cpp
  reachability.cpp
  instantiation.cpp
  clauses.cpp
  ff_search.cpp
  relaxed_plan.cpp
  search_context.cpp
  enforced_hill_climbing.cpp
  best_first.cpp)
# #include "ff_task/ff_search.h" from here, from the tests and from the benchmarks.
target_include_directories(ff_task_objects PUBLIC "${PROJECT_SOURCE_DIR}/plugins")
target_link_libraries(ff_task_objects PUBLIC refinery::core)
set_target_properties(ff_task_objects PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_compile_options(ff_task_objects PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-gnu-unique>)
refinery_set_warnings(ff_task_objects)

refinery_add_plugin(ff_task SOURCES ff_planner.cpp LINK_LIBRARIES ff_task_objects)
