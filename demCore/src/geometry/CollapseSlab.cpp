#include "demcore/geometry/CollapseSlab.hpp"
#include "demcore/core/Error.hpp"
#include <cmath>
#include <sstream>

namespace demcore
{

CollapseSlab::CollapseSlab(double length, double depth, double columnLength, bool withGate)
    : L_(length), W_(depth), L0_(columnLength), gate_(withGate)
{
    if (!(L_ > 0.0 && W_ > 0.0 && L0_ > 0.0 && L0_ < L_))
        throw SetupError("collapse slab: need 0 < column length < slab length and a depth > 0");
    images_.push_back(Image::translation({0.0, W_, 0.0}));  // 1: copy beyond y = W
    images_.push_back(Image::translation({0.0, -W_, 0.0})); // 2: copy below y = 0
    walls_.emplace_back("bottom", Wall::BottomPlane, 0.0);
    walls_.emplace_back("backWall", Wall::PlaneLowX, 0.0);
    walls_.emplace_back("endWall", Wall::PlaneHighX, L_);
    if (gate_) walls_.emplace_back("gate", Wall::PlaneHighX, L0_);
}

Image CollapseSlab::wrap(Vec3& x) const
{
    const double k = std::floor(x.y/W_);
    if (k == 0.0) return Image{};
    x.y -= k*W_;
    if (x.y >= W_) x.y -= W_; // round-off at the upper face
    if (x.y < 0.0) x.y = 0.0;
    return Image::translation({0.0, -k*W_, 0.0});
}

void CollapseSlab::ghostImages(const Vec3& x, double range, std::vector<int>& out) const
{
    // image m = 1 (+W) lies within range of the slab when x.y + W < W + range
    if (x.y < range) out.push_back(1);
    if (x.y > W_ - range) out.push_back(2);
}

void CollapseSlab::checkRange(double range) const
{
    if (!(W_ > 2.0*range))
    {
        std::ostringstream os;
        os << "collapse slab: the depth (y period) " << W_ << " m must exceed twice the neighbour range "
           << 2.0*range << " m (geometry.slabDepth)";
        throw SetupError(os.str());
    }
}

double CollapseSlab::volume(double h) const { return (gate_ ? L0_ : L_)*W_*h; }

bool CollapseSlab::insideWithMargin(const Vec3& x, double margin) const
{
    const double xEnd = gate_ ? L0_ : L_;
    return x.x >= margin && x.x <= xEnd - margin && x.y >= margin && x.y <= W_ - margin
        && x.z >= margin;
}

void CollapseSlab::bounds(double h, Vec3& lo, Vec3& hi) const
{
    lo = {0.0, 0.0, 0.0};
    hi = {gate_ ? L0_ : L_, W_, h};
}

std::string CollapseSlab::describe() const
{
    std::ostringstream os;
    os << "collapse slab " << L_ << " m long, " << W_ << " m deep (periodic in y), column "
       << L0_ << " m, gate " << (gate_ ? "closed" : "removed");
    return os.str();
}

} // namespace demcore
