# `external`: runs a PDDL planner executable (any that writes an IPC plan) and checks its
# plan with the core validator.
refinery_add_plugin(external_task SOURCES external_planner.cpp command_template.cpp child_process.cpp)
