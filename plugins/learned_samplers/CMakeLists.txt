# The `learned` sampler (Chitnis et al. 2016, Sec. V): exp-linear distributions over the bounds,
# sampled by Metropolis, trained by policy gradient. Everything but the registration is an
# object library, so tests/learning can link the features and the sampler directly.
add_library(learned_samplers_objects OBJECT
  features/feature_context.cpp
  features/feature_table.cpp
  features/height.cpp
  features/obstruction_approach.cpp
  features/obstruction_distance.cpp
  features/plan_alignment.cpp
  features/rbf.cpp
  features/target_distance.cpp
  feature_set.cpp
  learned_sampler.cpp
  learned_settings.cpp
  metropolis.cpp)
target_include_directories(learned_samplers_objects PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(learned_samplers_objects PUBLIC refinery::core)
set_target_properties(learned_samplers_objects PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_compile_options(learned_samplers_objects PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-gnu-unique>)
if(COMMAND refinery_set_warnings)
  refinery_set_warnings(learned_samplers_objects)
endif()

refinery_add_plugin(learned_samplers SOURCES learned_sampler_factory.cpp
  LINK_LIBRARIES learned_samplers_objects)
