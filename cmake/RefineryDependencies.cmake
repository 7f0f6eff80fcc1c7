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
