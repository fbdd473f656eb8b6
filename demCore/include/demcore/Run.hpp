#pragma once
// The public API of a run, used by `demCore run` and by the calibration
// campaign (`demCore calibrate`):
//   Parameters resolvedParameters(config)   the validated configuration
//   RunSummary runConfigFile(config, runDir) run to completion into runDir;
//                                            resumes from runDir/checkpoint.h5
// Run folder: config.toml (resolved), packing.h5 (unless a packing is
// reused), snapshots.h5 (docs/snapshot-layout.md), checkpoint.h5, log.txt,
// vtk/ (optional), and done (written when the run completed).
#include "demcore/io/Config.hpp"
#include <cstdint>
#include <iostream>
#include <string>

namespace demcore
{

struct RunOptions
{
    bool fresh = false;          //!< ignore an existing checkpoint (start over)
    int threads = 0;             //!< > 0: overrides run.threads
    std::int64_t stopAfterSteps = -1; //!< tests: stop after this many steps without a final checkpoint (as a kill)
    int progress = -1;           //!< -1: progress line when stdout is a terminal; 0: log lines; 1: progress line
    std::ostream* out = &std::cout;
};

struct RunSummary
{
    std::string runDir;
    double time = 0.0;           //!< simulated time reached [s]
    std::int64_t steps = 0;
    std::size_t particles = 0;
    std::int64_t snapshots = 0;  //!< snapshots in snapshots.h5
    double wallSeconds = 0.0;    //!< of this call (preparation included)
    double dt = 0.0;
    bool resumed = false;
    bool completed = false;      //!< reached run.duration
};

//- Read and validate a configuration file ("" = all defaults)
Parameters resolvedParameters(const std::string& configPath);
//- Run a configuration file into runDir (created if needed)
RunSummary runConfigFile(const std::string& configPath, const std::string& runDir,
                         const RunOptions& options = {});
//- Run resolved parameters (packing paths relative to baseDir)
RunSummary runParameters(const Parameters& p, const std::string& runDir, const RunOptions& options,
                         const std::string& baseDir = ".");

} // namespace demcore
