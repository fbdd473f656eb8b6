#pragma once
// SlotSilo: the quasi-2-D flat-bottomed slot silo (issue 14, the spec shared
// with the continuum half, /work/prompts/silospec.md):
//   interior 0 <= x <= W_s (smooth side walls at x = 0 and x = W_s, their
//   friction geometry.wallFriction), periodic in y with period W (the slab
//   depth), floor z = 0 with the slot (the outlet) |x - W_s/2| < D/2, free
//   top. While the silo is filled and settles the outlet is closed (the
//   floor is the whole plane z = 0); from t = 0 (the run) the floor is the
//   sheet without the slot, whose two edges, the lines x = W_s/2 -+ D/2,
//   z = 0 along y, are contacts too (Wall::slotFloor: a particle over the
//   slot touches the nearer edge).
// The side walls and the periodicity are the collapse slab's (a slab of
// length W_s without a gate: wrap, ghosts, range check, volume, bounds
// inherited); the floor is replaced by the slotted one when open.
// Rough floor (geometry.walls = "rough"): the collapse's bed of fixed
// spheres (CollapseSlab::roughBed) less every sphere that reaches over the
// slot (|x - W_s/2| < D/2 + r), so the outlet is D wide between the bed's
// spheres as between the sheet's edges.
// Discharged particles: a free particle whose centre is more than
// removalDepth below the floor is parked (parkDischarged): frozen (kind
// FixedAtRest, no velocity) on a lattice of sites far below the floor
// (from parkTop() down), where it touches nothing that moves. CHOICE:
// parking, not removal, keeps the particle ids and arrays of the snapshots
// and checkpoints as they are; the sites are apart by more than d_max and
// fixed pairs are never listed, so the parked particles cost only their
// share of the neighbour search.
#include "demcore/geometry/CollapseSlab.hpp"
#include "demcore/particles/ParticleSet.hpp"
#include <cmath>
#include <vector>

namespace demcore
{

class SlotSilo : public CollapseSlab
{
public:
    //- Silo width W_s, slab depth W (y period), outlet width D [m]; open:
    //  the floor has the slot (the run), else it is closed (the filling);
    //  removalDepth [m]: parking below z = -removalDepth; dMax the largest
    //  diameter (the parking lattice's spacing)
    SlotSilo(double siloWidth, double depth, double outletWidth, bool open,
             double removalDepth, double dMax);

    double siloWidth() const { return length(); }
    double outletWidth() const { return D_; }
    double outletCentre() const { return 0.5*length(); }
    bool open() const { return open_; }
    double removalDepth() const { return removal_; }
    //- The highest parking site's z (the sites lie below it)
    double parkTop() const;
    //- Is x over the slot (|x - W_s/2| < D/2)?
    bool overOutlet(double x) const { return std::fabs(x - outletCentre()) < 0.5*D_; }

    //- The rough floor: CollapseSlab::roughBed less the spheres reaching
    //  over the slot
    std::vector<BedSphere> roughFloor(double dMin, double dMax, double coverage,
                                      std::uint64_t seed) const override;
    //- Park every free particle below z = -removalDepth (see the header's
    //  text); returns how many it parked now. The next free site is found
    //  from the particles already parked (a resumed run goes on as before).
    std::size_t parkDischarged(ParticleSet& s) const;
    //- The k-th parking site (k = 0, 1, ...)
    Vec3 parkingSite(std::size_t k) const;

    std::string describe() const override;

private:
    double D_, removal_, spacing_;
    bool open_;
};

} // namespace demcore
