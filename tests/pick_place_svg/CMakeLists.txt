# The run picture (renderRunSvg) and `refinery run --svg`.
refinery_add_test(pick_place_svg_test SOURCES svg_render_test.cpp cli_run_svg_test.cpp
  LINK_LIBRARIES tinyxml2::tinyxml2)
# The CLI test runs a real scenario: the executable and its plugins must be built.
add_dependencies(pick_place_svg_test refinery ff_task ompl_motion bullet_collision fcl_collision
  baseline_samplers)
