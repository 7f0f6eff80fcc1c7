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
