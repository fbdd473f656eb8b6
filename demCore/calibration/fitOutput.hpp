// demCore calibration: fit.h5 (layout in demCore/docs/cg-layout.md, section
// "fit.h5") and the CSV tables of demCore fit. The model curves for the
// plots are sampled here from the core's functions, so the plotting script
// draws them without any formula of its own.
#pragma once

#include "coarseGraining.hpp"
#include "rheologyFit.hpp"

#include <string>
#include <vector>

namespace demcore
{
namespace calibration
{

void writeFitH5
(
    const FitReport& report,
    const std::vector<CgResult>& runs,
    const std::string& path
);

//- coefficients.csv, points.csv, runs.csv, shearBand.csv in folder
void writeFitCsv(const FitReport& report, const std::string& folder);

} // namespace calibration
} // namespace demcore
