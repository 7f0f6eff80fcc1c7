# Finds every third-party library Refinery builds against. The Debian 12 packages that
# provide them are listed in cmake/debian-packages.txt (the README's install step reads it).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem system)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(Threads REQUIRED)
# JSON output of the CLI (plugins --json, plan --json, run --json, runs.jsonl).
find_package(nlohmann_json 3.10 REQUIRED)
# Robot models: URDF (urdfdom, with console_bridge for its messages), SRDF (tinyxml2),
# collision meshes (assimp: STL, DAE, OBJ).
find_package(urdfdom REQUIRED)
find_package(console_bridge REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(assimp REQUIRED)


# Collision plugins. Bullet: Debian ships a double-precision build next to the float one;
# its BulletConfig-float64.cmake gives include and library folders RELATIVE to
# BULLET_ROOT_DIR, so they are made absolute here and wrapped in one imported target.
# Double precision matches FCL and Eigen (Pose is double) and keeps thin gaps exact.
find_package(Bullet REQUIRED CONFIG CONFIGS BulletConfig-float64.cmake)
if(NOT TARGET refinery::bullet)
  add_library(refinery::bullet INTERFACE IMPORTED)
  set(_refinery_bullet_libs "")
  foreach(_lib IN ITEMS BulletCollision-float64 LinearMath-float64)
    find_library(_refinery_bullet_${_lib} NAMES ${_lib} REQUIRED
                 HINTS "${BULLET_ROOT_DIR}/${BULLET_LIBRARY_DIRS}")
    list(APPEND _refinery_bullet_libs "${_refinery_bullet_${_lib}}")
  endforeach()
  set_target_properties(refinery::bullet PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIRS}"
    INTERFACE_COMPILE_DEFINITIONS "BT_USE_DOUBLE_PRECISION"
    INTERFACE_LINK_LIBRARIES "${_refinery_bullet_libs}")
endif()
# FCL 0.7 (target `fcl`, pulls in libccd and octomap).
find_package(fcl 0.6 REQUIRED)

# Motion planning plugin: OMPL 1.5 (Debian's libompl-dev). Its config sets variables, not
# targets, and its OMPL_LIBRARIES drags in ODE and Boost; libompl.so already links those
# itself, so only the library and its include folder are wrapped in an imported target.
find_package(ompl 1.5 REQUIRED)
if(NOT TARGET refinery::ompl)
  add_library(refinery::ompl INTERFACE IMPORTED)
  list(GET OMPL_LIBRARIES 0 _refinery_ompl_library)
  set_target_properties(refinery::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${_refinery_ompl_library};Boost::system")
endif()
