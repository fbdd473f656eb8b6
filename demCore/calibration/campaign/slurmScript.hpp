// demCore calibration: a campaign as Slurm jobs
// (demCore calibrate CAMPAIGN --emit slurm DIR).
//
// After calibrate has written every run's configuration (as for --dry-run),
// the emitter writes into DIR
//   packing.sbatch  the shared packing (demCore prepare), when the campaign
//                   shares one; does nothing when it exists;
//   runs.sbatch     a job array, task K = run K of the campaign (0 .. N-1),
//                   --cpus-per-task = threadsPerRun; each task is resumable:
//                   a finished run is skipped, an interrupted one resumes
//                   from its checkpoint (the engine's own resume);
//   fit.sbatch      `demCore calibrate CAMPAIGN -o OUTPUT`: every run is
//                   found finished, so it coarse-grains, fits and writes
//                   OUTPUT/fit/granularCoefficients;
//   submit.sh       sbatch of the three, each --dependency=afterok: on the
//                   one before (extra arguments go to every sbatch);
//   logs/           the jobs' output files;
// and prints what it wrote and the one command to submit. Every path in the
// scripts is absolute (the demCore executable, the campaign file, configs,
// run folders), so they run from any folder on any node of a shared
// file system.
#pragma once

#include "campaign/campaign.hpp"

#include <string>

namespace demcore
{
namespace calibration
{

//- The kinds --emit knows
constexpr const char* emitKindsAllowed = "slurm";

//- Check --emit's KIND and DIR before anything is written: DIR is created
//  when missing and must take a file; throws naming the option, the value
//  and what is allowed
void checkEmitTarget(const std::string& kind, const std::string& dir);

//- The scripts' text (the unit test reads it)
struct SlurmScripts
{
    std::string packing;     //!< empty when the campaign shares no packing
    std::string runs;
    std::string fit;
    std::string submit;
};

//- The scripts for campaign c (configurations in c.runs[k].config), to live
//  in the absolute folder dir; o.demCore the engine's executable (made
//  absolute, searched on PATH when it has no '/'), o.jobs > 0 or c.jobs > 0
//  throttles the array to that many tasks at a time, o.noPlots is passed on
SlurmScripts slurmScripts
(
    const Campaign& c,
    const CalibrateOptions& o,
    const std::string& dir
);

//- Write the scripts of o.emitKind into o.emitDir, print what was written
//  and the submit command; returns 0
int emitScripts(const Campaign& c, const CalibrateOptions& o);

} // namespace calibration
} // namespace demcore
