# `ff`: the FF planner (h_FF, enforced hill-climbing with helpful actions, greedy
# best-first fallback; Hoffmann and Nebel 2001) over its own grounding of the PDDL task.
# The search and the grounder are an object library, so that tests/pddl and the
# benchmarks can call them directly.
add_library(ff_task_objects OBJECT ff_search.cpp grounding.cpp)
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
