// demCore calibration: the tables of `demCore bandfit`.
//
// In: a velocity profile table, CSV with a header naming at least the
// columns r, z, omega (OpenFOAM's shearBandProfile writes one; any other
// columns are read and ignored), every cell a finite number; CRLF line ends
// (a table saved on Windows) are accepted.
// Out: the erf fit per height, z,A,B,Rc,W,seA,seB,seRc,seW,nPoints, and the
// width law in <stem>_width.csv beside it,
// fillHeight,Wtop,seWtop,beta,seBeta,nPoints,fitted (precision 10).
#pragma once

#include "fit/shearBandFit.hpp"

#include <string>
#include <vector>

namespace demcore
{
namespace calibration
{

//- The columns r, z, omega of a profile table, row by row
struct ProfileTable
{
    std::vector<double> r, z, omega;
};

//- Read a profile table; throws naming the file, and for a bad cell the
//  line, the column and the value
ProfileTable readProfileTable(const std::string& path);

//- The rows of a as CSV at path, and the width law in <stem>_width.csv
void writeBandfitCsv(const ShearBandAnalysis& a, const std::string& path);

} // namespace calibration
} // namespace demcore
