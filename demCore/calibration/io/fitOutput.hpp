// demCore calibration: fit.h5 (layout in demCore/docs/cg-layout.md, section
// "fit.h5") and the CSV tables of demCore fit. The model curves for the
// plots are sampled here from the core's functions, so the plotting script
// draws them without any formula of its own.
#pragma once

#include "cg/coarseGraining.hpp"
#include "fit/rheologyFit.hpp"

#include <ostream>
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

//- coefficients.csv, fixedPoints.csv, points.csv, runs.csv, shearBand.csv
//  in folder
void writeFitCsv(const FitReport& report, const std::string& folder);

//- The PNG plots (share/demCore/scripts/plotCalibration.py with the Python
//  of plotPython(), installLayout.hpp);
//  false (and a warning on stderr) when they could not be drawn
bool drawPlots(const std::string& fitH5, const std::string& folder);

//- The coefficients (value, standard error, points, stage, paper value),
//  the stages' messages, the notes and one line per run: name, sigma, Bo_g,
//  the paper's Bo_g (Eq. (Bol)) and alpha - 1 of the power law
void printFitSummary
(
    std::ostream& os,
    const FitReport& report,
    const std::vector<std::string>& runNames
);

//- The bootstrap's correlation matrix of the fitted coefficients: a header
//  row of the keys, then one row per key, values with 2 decimals, columns of
//  9 characters, every line starting with indent (the summary's "    ", the
//  dictionary's comment "//   ")
void printCorrelationMatrix
(
    std::ostream& os,
    const BootstrapSummary& bootstrap,
    const std::string& indent
);

//- (value - paper) / sqrt(error^2 + paper error^2) of coefficient k (the
//  key table's order); NaN when not fitted
double paperDeviation(const FitReport& report, std::size_t k);

//- The paper's Eq. (Bol) Bo_g for a surface tension of Eq. (Surf), or -1
double paperGlobalBondNumber(double surfaceTension);

} // namespace calibration
} // namespace demcore
