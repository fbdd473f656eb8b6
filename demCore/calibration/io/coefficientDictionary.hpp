// demCore calibration: the OpenFOAM coefficient dictionary
// `granularCoefficients`, the seam demCore -> OpenFOAM (common brief): a
// FoamFile header (class dictionary, object granularCoefficients) and the ten
// keys of rheologyCore's coefficientKeys() table at top level, one
// `key value;` line each, with standard errors, point counts and provenance
// (DEM inputs, demCore version) as // comments. A case includes it inside
// generalizedMuICoeffs with #include "granularCoefficients".
#pragma once

#include "fit/rheologyFit.hpp"

#include <string>

namespace demcore
{
namespace calibration
{

//- The dictionary text
std::string coefficientDictionary
(
    const FitReport& report,
    const std::string& objectName = "granularCoefficients"
);

//- Write it to a file (throws naming the file)
void writeCoefficientDictionary
(
    const FitReport& report,
    const std::string& path
);

} // namespace calibration
} // namespace demcore
