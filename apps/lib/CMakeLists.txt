# refinery_app: what only applications need — the bench harness (bench/), the pictures
# (pictures/: run SVGs, density plots, the browser replay), the progress bar and the JSON of
# a run. Linked into the `refinery` executable and the tests of those parts; not part of
# refinery::core, which stays the framework.
file(GLOB_RECURSE REFINERY_APP_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")

# The browser replay (pictures/replay/) embeds three.js r111 and its OrbitControls from
# Debian's libjs-three (cmake/debian-packages.txt; docs/viewer.md says why not npm), and the
# viewer's own files, so that the page it writes holds everything and the executable needs
# nothing installed beside it.
find_path(REFINERY_THREE_JS_DIR three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH
          DOC "Folder of three.min.js (Debian: libjs-three)")
if(NOT REFINERY_THREE_JS_DIR)
  message(FATAL_ERROR "three.js not found: install libjs-three (cmake/debian-packages.txt) or set "
                      "REFINERY_THREE_JS_DIR to the folder holding three.min.js and "
                      "examples/js/controls/OrbitControls.js")
endif()
set(replay_viewer "${CMAKE_CURRENT_SOURCE_DIR}/pictures/replay/viewer")
set(replay_embedded)
foreach(part
    "${REFINERY_THREE_JS_DIR}/three.min.js=kThreeJs"
    "${REFINERY_THREE_JS_DIR}/examples/js/controls/OrbitControls.js=kOrbitControlsJs"
    "${replay_viewer}/replay.css=kReplayCss"
    "${replay_viewer}/replay_body.html=kReplayBodyHtml"
    "${replay_viewer}/geometry.js=kReplayGeometryJs"
    "${replay_viewer}/player.js=kReplayPlayerJs"
    "${replay_viewer}/overlays.js=kReplayOverlaysJs"
    "${replay_viewer}/controls.js=kReplayControlsJs"
    "${replay_viewer}/main.js=kReplayMainJs")
  string(REPLACE "=" ";" part "${part}")
  list(GET part 0 file)
  list(GET part 1 symbol)
  refinery_embed_text(source FILE "${file}" SYMBOL ${symbol})
  list(APPEND replay_embedded "${source}")
endforeach()
# three.js is one 850 kB string literal: longer than ISO C++ asks compilers to take, which
# GCC and Clang do take.
set_source_files_properties(${replay_embedded} PROPERTIES COMPILE_OPTIONS "-Wno-overlength-strings")

add_library(refinery_app STATIC ${REFINERY_APP_SOURCES} ${replay_embedded})
target_include_directories(refinery_app PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(refinery_app PUBLIC refinery::core
  PRIVATE fmt::fmt spdlog::spdlog nlohmann_json::nlohmann_json Threads::Threads
          urdfdom::urdfdom_model)
refinery_set_warnings(refinery_app)

# The build's commit (refinery_build_id.h), for `refinery bench`'s shard manifests.
set(REFINERY_BUILD_ID_HEADER "${CMAKE_CURRENT_BINARY_DIR}/generated/refinery_build_id.h")
add_custom_target(refinery_build_id
  COMMAND "${CMAKE_COMMAND}" -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${REFINERY_BUILD_ID_HEADER}
          -P "${PROJECT_SOURCE_DIR}/cmake/build_id.cmake"
  BYPRODUCTS "${REFINERY_BUILD_ID_HEADER}"
  COMMENT "" VERBATIM)
add_dependencies(refinery_app refinery_build_id)
target_include_directories(refinery_app PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
