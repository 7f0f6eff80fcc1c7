# The install test (ctest: sdk_install_test), run as `cmake -P` with
#   BUILD_DIR  Refinery's build tree (already built)
#   WORK_DIR   a scratch folder, emptied first
#   GENERATOR  the CMake generator for the template's build
#   TEMPLATE_CMAKE_ARGS  extra configure arguments for the template (;-list), e.g. ccache
# It installs Refinery into WORK_DIR/prefix, checks that nothing installed names the build
# tree, copies the installed plugin template (as a user would) and builds it against the
# prefix with nothing but find_package(Refinery), runs its conformance test, and runs the
# INSTALLED `refinery check` and `refinery run` on the template's config, which loads the
# template's plugin from the template's own build folder.
cmake_minimum_required(VERSION 3.25)
foreach(var BUILD_DIR WORK_DIR GENERATOR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "install_test.cmake: -D${var}=... is required")
  endif()
endforeach()

function(step name)
  cmake_parse_arguments(ARG "" "WORKING_DIRECTORY;OUTPUT" "COMMAND" ${ARGN})
  message(STATUS "[${name}] ${ARG_COMMAND}")
  if(NOT ARG_WORKING_DIRECTORY)
    set(ARG_WORKING_DIRECTORY "${WORK_DIR}")
  endif()
  # REFINERY_PLUGIN_PATH would add plugin folders behind the test's back.
  execute_process(COMMAND "${CMAKE_COMMAND}" -E env --unset=REFINERY_PLUGIN_PATH ${ARG_COMMAND}
    WORKING_DIRECTORY "${ARG_WORKING_DIRECTORY}"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "[${name}] failed (exit ${rc}):\n${out}\n${err}")
  endif()
  if(ARG_OUTPUT)
    set(${ARG_OUTPUT} "${out}" PARENT_SCOPE)
  endif()
endfunction()

# What a user does with an installed template: copy share/refinery/<template> to
# WORK_DIR/<dest>, build it against the prefix and run its tests, which must all pass. Sets
# <dest>_build to its build folder.
function(build_user_copy name template dest)
  file(COPY "${prefix}/share/refinery/${template}/" DESTINATION "${WORK_DIR}/${dest}")
  set(build "${WORK_DIR}/${dest}/build")
  step(configure_${name} COMMAND "${CMAKE_COMMAND}" -S "${WORK_DIR}/${dest}" -B "${build}"
    -G "${GENERATOR}" -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}"
    ${TEMPLATE_CMAKE_ARGS})
  step(build_${name} COMMAND "${CMAKE_COMMAND}" --build "${build}")
  step(tests_${name} COMMAND "${CMAKE_CTEST_COMMAND}" --test-dir "${build}" --output-on-failure
    OUTPUT ctest_out)
  if(NOT ctest_out MATCHES "100% tests passed")
    message(FATAL_ERROR "the ${template}'s tests:\n${ctest_out}")
  endif()
  set(${dest}_build "${build}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")

# 1. Install, then move the prefix elsewhere: everything below uses the moved copy, so it
# also shows that nothing in the package depends on where it was installed.
step(install COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${WORK_DIR}/staging")
file(RENAME "${WORK_DIR}/staging" "${prefix}")
foreach(f bin/refinery lib/cmake/Refinery/RefineryConfig.cmake
          lib/cmake/Refinery/RefineryConfigVersion.cmake lib/cmake/Refinery/RefineryTargets.cmake
          lib/cmake/Refinery/RefineryPlugin.cmake lib/cmake/Refinery/plugin_abi.cpp
          include/refinery/version.h include/refinery/plugin_loader.h
          include/refinery/sdk/register.h include/refinery/sdk/conformance/sampler.h
          lib/refinery/plugins/librefinery_bullet_collision.so
          lib/refinery/plugins/librefinery_baseline_samplers.so
          share/refinery/examples/models/pr2_lite/pr2_lite.urdf
          share/refinery/sdk-template/CMakeLists.txt
          share/refinery/sdk-domain-template/CMakeLists.txt
          include/refinery/sdk/conformance/domain.h include/refinery/domain.h
          lib/refinery/plugins/librefinery_pick_place.so lib/refinery/plugins/librefinery_stack.so
          share/refinery/defaults.yaml)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
file(GLOB core_libs "${prefix}/lib/librefinery_core.so*")
if(NOT core_libs)
  message(FATAL_ERROR "not installed: lib/librefinery_core.so")
endif()

# 2. Relocatable: no installed file (text or binary: RPATHs, compiled-in strings) names the
# build tree (nor the folder it was installed to, which lies inside the build tree).
string(REGEX REPLACE "([][+.*()^$?|\\])" "\\\\\\1" build_dir_regex "${BUILD_DIR}")
file(GLOB_RECURSE installed LIST_DIRECTORIES false "${prefix}/*")
foreach(f IN LISTS installed)
  file(STRINGS "${f}" hits REGEX "${build_dir_regex}")
  if(hits)
    message(FATAL_ERROR "${f} names the build tree ${BUILD_DIR}:\n${hits}")
  endif()
endforeach()

# 3. The installed CLI finds its own library and plugins (the prefix is not the configured
# CMAKE_INSTALL_PREFIX, so this also shows the prefix can be anywhere).
step(plugins COMMAND "${prefix}/bin/refinery" plugins --json OUTPUT plugins_json)
string(JSON n LENGTH "${plugins_json}")
if(n LESS 5)
  message(FATAL_ERROR "the installed refinery lists ${n} plugins:\n${plugins_json}")
endif()
math(EXPR last "${n} - 1")
foreach(i RANGE ${last})
  string(JSON library GET "${plugins_json}" ${i} library)
  cmake_path(IS_PREFIX prefix "${library}" NORMALIZE inside)
  if(NOT inside)
    message(FATAL_ERROR "the installed refinery loaded ${library}, outside ${prefix}")
  endif()
endforeach()

# 4. A user copies the installed template, builds it against the prefix and runs its
# tests (the SDK's sampler conformance suite on the plugin).
build_user_copy(template sdk-template ring_plugin)
set(tbuild "${ring_plugin_build}")
if(NOT EXISTS "${tbuild}/librefinery_ring.so")
  message(FATAL_ERROR "the template did not build ${tbuild}/librefinery_ring.so")
endif()
# Hidden visibility: the library exports its ABI symbol and registrations, not its classes.
find_program(NM nm)
if(NM)
  step(exports COMMAND "${NM}" -D -C --defined-only "${tbuild}/librefinery_ring.so" OUTPUT exports)
  if(NOT exports MATCHES "refinery_plugin_abi_version"
     OR NOT exports MATCHES "refinery_plugin_RingSamplerFactory"
     OR exports MATCHES "ring_sampler::")
    message(FATAL_ERROR "librefinery_ring.so exports the wrong symbols:\n${exports}")
  endif()
endif()

# 4b. The same plugin built out of tree for another plugin ABI: the installed loader
# refuses it, naming both versions. The same project compiles every installed header.
set(other_src "${WORK_DIR}/other_abi")
file(MAKE_DIRECTORY "${other_src}")
file(WRITE "${other_src}/CMakeLists.txt" "cmake_minimum_required(VERSION 3.25)
project(other_abi LANGUAGES CXX)
find_package(Refinery REQUIRED)
math(EXPR other_abi \"\${Refinery_PLUGIN_ABI_VERSION} + 1\")
refinery_add_plugin(ring_other_abi SOURCES \"${WORK_DIR}/ring_plugin/ring_sampler.cpp\"
  ABI_VERSION \${other_abi})
file(WRITE \"\${CMAKE_BINARY_DIR}/abi.txt\" \"\${Refinery_PLUGIN_ABI_VERSION};\${other_abi}\")
# Every installed header compiles on its own usage requirements (refinery::sdk, GoogleTest
# for the conformance suites): no public header needs a file that is not installed.
find_package(GTest REQUIRED)
add_library(all_headers OBJECT all_headers.cpp)
target_link_libraries(all_headers PRIVATE refinery::sdk GTest::gtest)
")
file(GLOB_RECURSE headers RELATIVE "${prefix}/include" "${prefix}/include/refinery/*.h")
list(LENGTH headers header_count)
if(header_count LESS 30)
  message(FATAL_ERROR "only ${header_count} headers installed: ${headers}")
endif()
set(includes "")
foreach(h IN LISTS headers)
  string(APPEND includes "#include <${h}>\n")
endforeach()
file(WRITE "${other_src}/all_headers.cpp" "${includes}")
set(obuild "${other_src}/build")
step(configure_other_abi COMMAND "${CMAKE_COMMAND}" -S "${other_src}" -B "${obuild}"
  -G "${GENERATOR}" -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}"
  ${TEMPLATE_CMAKE_ARGS})
step(build_other_abi COMMAND "${CMAKE_COMMAND}" --build "${obuild}")
file(READ "${obuild}/abi.txt" abis)
list(GET abis 0 abi_ours)
list(GET abis 1 abi_other)
step(plugins_other_abi COMMAND "${prefix}/bin/refinery" plugins --verbose --path "${obuild}"
  OUTPUT verbose_out)
string(REGEX MATCH "[^\n]*librefinery_ring_other_abi\\.so[^\n]*" refused_line "${verbose_out}")
if(NOT refused_line MATCHES "refused" OR NOT refused_line MATCHES "ABI version ${abi_other}"
   OR NOT refused_line MATCHES "ABI version ${abi_ours}")
  message(FATAL_ERROR "the plugin built for ABI ${abi_other} is not refused naming ABI "
                      "${abi_ours} and ${abi_other}:\n${verbose_out}")
endif()
message(STATUS "${refused_line}")

# 5. The installed CLI runs scenario 1 with the template's plugin, from its build folder.
step(plugins_ring COMMAND "${prefix}/bin/refinery" plugins --path "${tbuild}" --json
  OUTPUT ring_json)
string(JSON n LENGTH "${ring_json}")
math(EXPR last "${n} - 1")
set(ring_library "")
foreach(i RANGE ${last})
  string(JSON name GET "${ring_json}" ${i} name)
  if(name STREQUAL "ring")
    string(JSON ring_library GET "${ring_json}" ${i} library)
  endif()
endforeach()
if(NOT ring_library STREQUAL "${tbuild}/librefinery_ring.so")
  message(FATAL_ERROR "the installed refinery does not find ring in ${tbuild}:\n${ring_json}")
endif()
# check creates every plugin the config names (ring only exists in the template's build).
set(config "${tbuild}/scenario1_ring.yaml")
step(check COMMAND "${prefix}/bin/refinery" check "${config}")
step(run COMMAND "${prefix}/bin/refinery" run "${config}" --json "${WORK_DIR}/run.json"
  OUTPUT run_out)
message(STATUS "${run_out}")
file(READ "${WORK_DIR}/run.json" run_json)
string(JSON solved GET "${run_json}" solved)
if(NOT solved)
  message(FATAL_ERROR "scenario 1 with the ring sampler was not solved:\n${run_out}")
endif()
message(STATUS "installed, built the template against ${prefix}, and solved scenario 1 with it")

# 6. The domain template, the same way: copied, built against the prefix, its conformance
# suite run, and the installed CLI solving its problem with the domain from its build folder.
build_user_copy(domain sdk-domain-template visit_domain)
set(dbuild "${visit_domain_build}")
step(plugins_visit COMMAND "${prefix}/bin/refinery" plugins --path "${dbuild}" OUTPUT visit_plugins)
if(NOT visit_plugins MATCHES "domain +visit")
  message(FATAL_ERROR "the installed refinery does not list the visit domain:\n${visit_plugins}")
endif()
step(run_visit COMMAND "${prefix}/bin/refinery" run "${dbuild}/visit.yaml" --validate-with fcl
  --json "${WORK_DIR}/visit.json" OUTPUT visit_out)
message(STATUS "${visit_out}")
file(READ "${WORK_DIR}/visit.json" visit_json)
string(JSON visit_solved GET "${visit_json}" solved)
string(JSON visit_validated GET "${visit_json}" validated)
if(NOT visit_solved OR NOT visit_validated)
  message(FATAL_ERROR "the visit domain's problem was not solved and validated:\n${visit_out}")
endif()
message(STATUS "built the domain template against ${prefix}; it passes the conformance suite")
