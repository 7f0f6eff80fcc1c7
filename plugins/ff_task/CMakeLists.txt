# `ff`: the FF planner (h_FF, enforced hill-climbing with helpful actions, greedy
# best-first fallback). The search itself is refinery::pddl::ffSearch in core.
refinery_add_plugin(ff_task SOURCES ff_planner.cpp)
