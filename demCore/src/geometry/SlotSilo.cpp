#include "demcore/geometry/SlotSilo.hpp"
#include "demcore/core/Error.hpp"
#include <cmath>
#include <sstream>

namespace demcore
{

// (the collapse slab's column length is unused here: no gate; W_s/2 only
// satisfies its check)
SlotSilo::SlotSilo(double siloWidth, double depth, double outletWidth, bool open,
                   double removalDepth, double dMax)
    : CollapseSlab(siloWidth, depth, 0.5*siloWidth, false), D_(outletWidth), removal_(removalDepth),
      spacing_(1.05*dMax), open_(open)
{
    if (!(D_ > 0.0 && D_ < siloWidth))
        throw SetupError("slot silo: need 0 < outlet width < silo width");
    if (!(removal_ > 0.0 && dMax > 0.0))
        throw SetupError("slot silo: need a removal depth > 0 and d_max > 0");
    // walls: bottom, backWall (x = 0), endWall (x = W_s) from the slab; the
    // open silo's floor is the slotted sheet
    if (open_) walls_[0] = Wall::slotFloor("slotFloor", 0.0, outletCentre(), D_);
}

double SlotSilo::parkTop() const
{
    // far below the removal line: more than 10 d_max plus 5 cm between a
    // falling particle and the parked ones
    return -(removal_ + 0.05 + 10.0*spacing_);
}

Vec3 SlotSilo::parkingSite(std::size_t k) const
{
    const std::size_t nx = std::max<std::size_t>(1, std::size_t(siloWidth()/spacing_));
    const std::size_t ny = std::max<std::size_t>(1, std::size_t(depth()/spacing_));
    const std::size_t ix = k % nx, iy = (k/nx) % ny, iz = k/(nx*ny);
    return {(double(ix) + 0.5)*spacing_, (double(iy) + 0.5)*spacing_, parkTop() - double(iz)*spacing_};
}

std::size_t SlotSilo::parkDischarged(ParticleSet& s) const
{
    // the sites taken: every fixed particle below the removal line is parked
    // (the bed's lie above the floor)
    std::size_t taken = 0;
    const double line = -removal_;
    for (std::size_t i = 0; i < s.size(); ++i) taken += s.kind[i] != Free && s.x[i].z < line;
    std::size_t parked = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
    {
        if (s.kind[i] != Free || !(s.x[i].z < line)) continue;
        s.setKind(i, FixedAtRest);
        s.x[i] = parkingSite(taken++);
        s.v[i] = {};
        s.w[i] = {};
        s.f[i] = {};
        s.t[i] = {};
        ++parked;
    }
    return parked;
}

std::vector<CollapseSlab::BedSphere> SlotSilo::roughFloor(double dMin, double dMax, double coverage,
                                                          std::uint64_t seed) const
{
    std::vector<BedSphere> bed;
    for (const BedSphere& b : roughBed(dMin, dMax, coverage, seed))
        if (!(std::fabs(b.x.x - outletCentre()) < 0.5*D_ + b.radius)) bed.push_back(b);
    return bed;
}

std::string SlotSilo::describe() const
{
    std::ostringstream os;
    os << "slot silo " << siloWidth() << " m wide, " << depth() << " m deep (periodic in y), outlet "
       << D_ << " m at x = " << outletCentre() << " m " << (open_ ? "open" : "closed")
       << ", particles parked below z = " << -removal_ << " m";
    return os.str();
}

} // namespace demcore
