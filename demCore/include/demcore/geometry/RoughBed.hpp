#pragma once
// RoughBed: one layer of fixed spheres resting on a flat floor z = 0 of
// length L (x) and depth W (y, always periodic), placed by random sequential
// adsorption: uniform random (x, y), kept when it overlaps no sphere placed
// before, until the spheres' discs cover the area fraction `coverage` of the
// floor or `attempts` tries in a row fail. Diameters are uniform in
// [dMin, dMax]. Along x the floor is bounded by walls (0 <= x - r,
// x + r <= L: the collapse slab, the silo) or periodic (the chute; the
// periodic copies then count as neighbours).
// CHOICE: coverage 0.5 of one layer (the jamming limit of random sequential
// adsorption of equal discs is 0.547): a floor bumped on the scale of d, as
// the fixed-grain beds of Lagree et al. (2011) and MercuryDPM's rough walls,
// with the smooth floor showing through its gaps (geometry.wallFriction).
#include "demcore/core/Vec3.hpp"
#include <cstdint>
#include <vector>

namespace demcore
{

//- One sphere of a rough bed
struct BedSphere
{
    Vec3 x;
    double radius;
};

std::vector<BedSphere> roughBed(double length, double depth, bool periodicX, double dMin, double dMax,
                                double coverage, std::uint64_t seed, long attempts = 20000);

} // namespace demcore
