// demCore calibration: cg.h5 (layout in demCore/docs/cg-layout.md) and the
// per-cell CSV table of coarse-graining.
#pragma once

#include "coarseGraining.hpp"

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

//- The calibration code's version (written into every output)
const char* calibrationVersion();

} // namespace calibration
} // namespace demcore
