#pragma once
// `refinery bench merge`, `bench compare` and `bench motion`: subcommands of `bench`, each in its
// own file, added to the bench app by cmd_bench.cpp (which runs whichever was parsed).

#include <ctime>
#include <string>

#include "command.h"

namespace refinery::app {

Command addBenchMergeCommand(CLI::App& bench);
Command addBenchCompareCommand(CLI::App& bench);
Command addBenchMotionCommand(CLI::App& bench);  // cmd_bench_motion.cpp

/// This machine's name and the time now (UTC), for the headers of OMPL benchmark logs.
std::string benchHostname();
std::string benchDateNow();

}  // namespace refinery::app
