# The applications: `refinery_app` (lib/: the bench harness, the pictures and the browser
# replay, the run function the CLI and Python share, the progress bar and the JSON of a run)
# and the `refinery` executable (cli/: one cmd_<name>.cpp per subcommand). They use
# refinery::core and load the plugins like any other program; core does not know them.
add_subdirectory(lib)
add_subdirectory(cli)
