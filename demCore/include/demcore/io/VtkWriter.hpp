#pragma once
// VtkWriter: optional legacy-VTK files (ASCII polydata of the particle
// centres with radius, kind, velocity, angular velocity) for ParaView
// (Glyph filter with the radius as scale).
#include "demcore/sim/System.hpp"
#include <string>

namespace demcore
{

void writeVtk(const std::string& path, const System& sys);

} // namespace demcore
