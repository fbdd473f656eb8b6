// demCore calibration: cg.h5 (layout in demCore/docs/cg-layout.md) and the
// per-cell CSV table of coarse-graining.
#pragma once

#include "cg/coarseGraining.hpp"

#include <string>

namespace demcore
{
namespace calibration
{

void writeCgH5(const CgResult& res, const std::string& path);
void writeCgCsv(const CgResult& res, const std::string& path);

//- Read a cg.h5 back (fields, derived values, flags, material, inputs);
//  throws naming the file and what is missing
CgResult readCgH5(const std::string& path);

//- The cg stage of one run (demCore cg, and a campaign's step 3): check
//  that cg applies (checkCoarseGrainingApplies, wedgeDeg NaN: not given),
//  coarse-grain the snapshot file snapshots, write outH5 (and with csv the
//  table beside it, .csv instead of .h5); the result carries its
//  decorrelation time
CgResult coarseGrainRun
(
    const std::string& snapshots,
    const CgSettings& settings,
    const std::string& outH5,
    bool csv,
    double wedgeDeg = notSet
);

//- The calibration code's version (written into every output)
const char* calibrationVersion();

} // namespace calibration
} // namespace demcore
