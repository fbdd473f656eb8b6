// demCore calibration, coarse-graining step 1 of 4: the time window.
//
// The snapshots a coarse-graining averages over: those with
// tStart <= t <= tEnd (with steadyStart, tStart is raised to the run's
// detected steady state, steadyState.hpp), every stride-th of them.
#pragma once

#include "cg/coarseGraining.hpp"

#include <string>
#include <vector>

namespace demcore
{
namespace calibration
{

struct CgWindow
{
    std::vector<SnapshotEntry> snapshots;   //!< in time order, not empty
    std::string steadyStateMessage;         //!< the detection's line, or ""
};

//- The window of settings in file; throws naming the file when the steady
//  state is asked for and not found, or when no snapshot falls in it
CgWindow selectWindow(const SnapshotFile& file, const CgSettings& settings);

} // namespace calibration
} // namespace demcore
