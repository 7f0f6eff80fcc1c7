# The run picture (renderRunSvg, in refinery_app) and `refinery run --svg`.
refinery_add_test(pick_place_svg_test SOURCES svg_render_test.cpp cli_run_svg_test.cpp
  LINK_LIBRARIES tinyxml2::tinyxml2 refinery_app manipulation_objects)
