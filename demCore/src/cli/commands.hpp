#pragma once
#include <CLI/CLI.hpp>

namespace demcore::cli
{
//- demCore bench: particle-steps per second of a dense periodic bed
void addBenchCommand(CLI::App& app);
}
