// demCoreCalibrate: the calibration subcommands of demCore (cg, fit,
// calibrate) as a program of their own, for builds and tests without the
// engine's executable.
#include "calibrationCommands.hpp"

#include <exception>
#include <iostream>

int main(int argc, char** argv)
{
    CLI::App app
    {
        "demCore calibration: coarse-graining, rheology fit, campaigns"
    };
    app.require_subcommand(1);
    demcore::addCalibrationCommands(app);
    try
    {
        app.parse(argc, argv);
    }
    catch (const CLI::ParseError& e)
    {
        return app.exit(e);
    }
    catch (const std::exception& e)
    {
        std::cerr << "demCoreCalibrate: error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
