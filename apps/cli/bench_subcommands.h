#pragma once
// `refinery bench merge` and `refinery bench compare`: subcommands of `bench`, each in its
// own file, added to the bench app by cmd_bench.cpp (which runs whichever was parsed).

#include <ctime>
#include <string>

#include "command.h"

namespace refinery::app {

Command addBenchMergeCommand(CLI::App& bench);
Command addBenchCompareCommand(CLI::App& bench);

/// This machine's name and the time now (UTC), for the headers of OMPL benchmark logs.
std::string benchHostname();
std::string benchDateNow();

}  // namespace refinery::app
