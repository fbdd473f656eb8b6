// demCore calibration, coarse-graining step 2 of 4: the (r, z) grid.
//
// nr x nz cells of equal size over [rLo, rHi] x [zLo, zHi], centres at
// rLo + (ir + 1/2) dr, zLo + (iz + 1/2) dz, cell index iz nr + ir. Where the
// settings give no range it is the extent of the free particles of the
// window's first snapshot (r - R .. r + R, z - R .. z + R + max R: room for
// the surface), r not below 0.
#pragma once

#include "cg/coarseGraining.hpp"

#include <cstddef>

namespace demcore
{
namespace calibration
{

//- The cells whose centre lies within a cut-off of a point (inclusive
//  index ranges; empty when ir0 > ir1)
struct CellRange
{
    std::size_t ir0, ir1, iz0, iz1;
    bool empty() const { return ir0 > ir1 || iz0 > iz1; }
};

class CgGrid
{
public:
    double rLo = 0, zLo = 0, dr = 0, dz = 0;
    std::size_t nr = 0, nz = 0;

    double r(std::size_t ir) const { return rLo + (ir + 0.5)*dr; }
    double z(std::size_t iz) const { return zLo + (iz + 0.5)*dz; }
    std::size_t cells() const { return nr*nz; }
    std::size_t index(std::size_t iz, std::size_t ir) const { return iz*nr + ir; }

    //- The cells with centres within c of (rs, zs)
    CellRange around(double rs, double zs, double c) const;
};

//- The grid of the settings, its range completed from the free particles
//  of the snapshot first; throws naming the file for an empty range
CgGrid gridOverParticles
(
    const SnapshotFile& file,
    const Snapshot& first,
    const CgSettings& settings
);

} // namespace calibration
} // namespace demcore
