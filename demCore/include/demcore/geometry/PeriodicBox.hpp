#pragma once
// PeriodicBox: [0, Lx) x [0, Ly) x [0, Lz), periodic in x and y, and in z
// unless a bottom wall (z = 0, fixed) closes it; the top is then free.
// Images: every combination of -1, 0, +1 box lengths in the periodic axes.
#include "demcore/geometry/Domain.hpp"

namespace demcore
{

class PeriodicBox : public Domain
{
public:
    PeriodicBox(const Vec3& length, bool bottomWall);

    const Vec3& length() const { return L_; }
    bool periodic(int axis) const { return periodic_[axis]; }

    Image wrap(Vec3& x) const override;
    void ghostImages(const Vec3& x, double range, std::vector<int>& out) const override;
    void checkRange(double range) const override;
    double volume(double h) const override { return L_.x*L_.y*h; }
    bool insideWithMargin(const Vec3& x, double margin) const override;
    void bounds(double h, Vec3& lo, Vec3& hi) const override;
    std::string describe() const override;

private:
    Vec3 L_;
    bool periodic_[3];
    std::vector<Vec3> shifts_; //!< shift of each image, in box lengths
};

} // namespace demcore
