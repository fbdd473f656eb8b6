// demCore calibration: the command-line subcommands cg, fit and calibrate.
// The demCore executable calls addCalibrationCommands(app) when built with
// DEMCORE_WITH_CALIBRATION; demCoreCalibrate is the same set on its own.
#pragma once

#include <CLI/CLI.hpp>

namespace demcore
{

//- Add the subcommands "cg", "fit", "calibrate" and "bandfit" to app
void addCalibrationCommands(CLI::App& app);

} // namespace demcore
