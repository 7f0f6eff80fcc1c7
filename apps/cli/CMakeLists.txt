# The `refinery` executable. Each subcommand lives in its own cmd_<name>.cpp and registers
# itself (see command.h), so adding one touches no other file.
file(GLOB REFINERY_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(refinery ${REFINERY_CLI_SOURCES})
target_link_libraries(refinery PRIVATE refinery::core refinery_app CLI11::CLI11 fmt::fmt spdlog::spdlog
  nlohmann_json::nlohmann_json)
refinery_set_warnings(refinery)
# Installed as <prefix>/bin/refinery; it finds <prefix>/lib/librefinery_core.so through its
# RPATH relative to itself, so the prefix may be moved.
set_target_properties(refinery PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS refinery RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
