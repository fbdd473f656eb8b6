#include "demcore/geometry/PeriodicBox.hpp"
#include "demcore/core/Error.hpp"
#include <cmath>
#include <sstream>

namespace demcore
{

PeriodicBox::PeriodicBox(const Vec3& length, bool bottomWall)
    : L_(length), periodic_{true, true, !bottomWall}
{
    shifts_.push_back({});
    for (int a = -1; a <= 1; ++a)
        for (int b = -1; b <= 1; ++b)
            for (int c = -1; c <= 1; ++c)
            {
                if (a == 0 && b == 0 && c == 0) continue;
                if (c != 0 && !periodic_[2]) continue;
                shifts_.push_back({double(a), double(b), double(c)});
                images_.push_back(Image::translation({a*L_.x, b*L_.y, c*L_.z}));
            }
    if (bottomWall) walls_.emplace_back("bottom", Wall::BottomPlane, 0.0);
}

Image PeriodicBox::wrap(Vec3& x) const
{
    Vec3 shift;
    for (int d = 0; d < 3; ++d)
    {
        if (!periodic_[d]) continue;
        const double l = L_[d];
        const double k = std::floor(x[d]/l);
        if (k != 0.0)
        {
            x[d] -= k*l;
            if (x[d] >= l) x[d] -= l; // round-off at the upper face
            if (x[d] < 0.0) x[d] = 0.0;
            shift[d] = -k*l;
        }
    }
    return Image::translation(shift);
}

void PeriodicBox::ghostImages(const Vec3& x, double range, std::vector<int>& out) const
{
    for (std::size_t m = 1; m < images_.size(); ++m)
    {
        bool near = true;
        for (int d = 0; d < 3 && near; ++d)
        {
            if (shifts_[m][d] == 0.0) continue;
            const double y = x[d] + shifts_[m][d]*L_[d];
            near = (y > -range && y < L_[d] + range);
        }
        if (near) out.push_back(int(m));
    }
}

void PeriodicBox::checkRange(double range) const
{
    for (int d = 0; d < 3; ++d)
        if (periodic_[d] && !(L_[d] > 2.0*range))
        {
            std::ostringstream os;
            os << "periodic box: length " << L_[d] << " m along axis " << d
               << " must exceed twice the neighbour range " << 2.0*range << " m";
            throw SetupError(os.str());
        }
}

bool PeriodicBox::insideWithMargin(const Vec3& x, double margin) const
{
    if (!periodic_[2] && x.z < margin) return false;
    return x.x >= 0 && x.x < L_.x && x.y >= 0 && x.y < L_.y && x.z >= 0
        && (periodic_[2] ? x.z < L_.z : true);
}

void PeriodicBox::bounds(double h, Vec3& lo, Vec3& hi) const
{
    lo = {0, 0, 0};
    hi = {L_.x, L_.y, periodic_[2] ? L_.z : h};
}

std::string PeriodicBox::describe() const
{
    std::ostringstream os;
    os << "periodic box " << L_.x << " x " << L_.y << " x " << L_.z << " m, "
       << (periodic_[2] ? "periodic in z" : "bottom wall at z = 0, free top");
    return os.str();
}

} // namespace demcore
