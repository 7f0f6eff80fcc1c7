# `ff`: the FF planner (h_FF, enforced hill-climbing with helpful actions, greedy
# best-first fallback; Hoffmann and Nebel 2001) over its own grounding of the PDDL task.
# The search and the grounder are an object library, so that tests/pddl and the
# benchmarks can call them directly.
# Grounding: grounding.cpp (entry point) over lifted_task.cpp (the task numbered),
# reachability.cpp (phase 1) with atom_set.cpp, instantiation.cpp and clauses.cpp
# (phase 2). Search: ff_search.cpp (entry point) over relaxed_plan.cpp (h_FF),
# search_context.cpp (what the searches share), enforced_hill_climbing.cpp and
# best_first.cpp.
# #include "ff_task/ff_search.h" from here, from the tests and from the benchmarks.
refinery_add_plugin_objects(ff_task_objects INCLUDE_DIR "${PROJECT_SOURCE_DIR}/plugins"
  SOURCES
    grounding.cpp
    lifted_task.cpp
    reachability.cpp
    atom_set.cpp
    instantiation.cpp
    clauses.cpp
    ff_search.cpp
    relaxed_plan.cpp
    search_context.cpp
    enforced_hill_climbing.cpp
    best_first.cpp
    plan_elimination.cpp)

refinery_add_plugin(ff_task SOURCES ff_planner.cpp LINK_LIBRARIES ff_task_objects)
