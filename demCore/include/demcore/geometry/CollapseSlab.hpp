#pragma once
// CollapseSlab: the quasi-2-D slab of a granular column collapse (issue 14):
// 0 <= x <= L (smooth back wall at x = 0, smooth end wall at x = L),
// periodic in y with period W (a few particle diameters: the slab depth),
// z >= 0 (smooth floor at z = 0, free top). A rough bed of fixed particles
// lies on the floor (roughBed). While the column is filled and settled a
// gate, a smooth plane at x = L0, holds it in 0 <= x <= L0; the run starts
// without the gate (it is removed at t = 0, the start of the run).
// Images: translations by +-W along y.
#include "demcore/geometry/Domain.hpp"
#include "demcore/geometry/RoughBed.hpp"
#include <cstdint>

namespace demcore
{

class CollapseSlab : public Domain
{
public:
    //- Slab length L, depth (y period) W [m]; gate at x = L0 when withGate
    CollapseSlab(double length, double depth, double columnLength, bool withGate);

    double length() const { return L_; }
    double depth() const { return W_; }
    double columnLength() const { return L0_; }
    bool gate() const { return gate_; }

    Image wrap(Vec3& x) const override;
    void ghostImages(const Vec3& x, double range, std::vector<int>& out) const override;
    void checkRange(double range) const override;
    //- Volume behind the gate (the column) up to height h, or of the slab
    double volume(double h) const override;
    //- Inside the column behind the gate (the whole slab without it), at
    //  least margin from the walls, the floor and the periodic faces
    bool insideWithMargin(const Vec3& x, double margin) const override;
    void bounds(double h, Vec3& lo, Vec3& hi) const override;
    std::string describe() const override;

    //- One sphere of the bed
    using BedSphere = demcore::BedSphere;
    //- The rough bed (RoughBed.hpp) on the floor 0 <= x <= L, 0 <= y < W:
    //  bounded in x by the back and end walls, periodic in y
    std::vector<BedSphere> roughBed(double dMin, double dMax, double coverage,
                                    std::uint64_t seed, long attempts = 20000) const
    {
        return demcore::roughBed(L_, W_, false, dMin, dMax, coverage, seed, attempts);
    }
    //- The fixed spheres the preparation lays on the floor: roughBed here;
    //  a geometry with openings in its floor leaves them free (SlotSilo)
    virtual std::vector<BedSphere> roughFloor(double dMin, double dMax, double coverage,
                                              std::uint64_t seed) const
    {
        return roughBed(dMin, dMax, coverage, seed);
    }

private:
    double L_, W_, L0_;
    bool gate_;
};

} // namespace demcore
