#pragma once
// SplitBottomWedge: a wedge 0 <= phi < alpha of the split-bottom ring shear
// cell (paper Sec. 2), R_i <= r <= R_o, z >= 0, free top, with rotational
// periodicity: a particle leaving through one face re-enters through the
// other with position, velocity and angular velocity rotated by -+alpha;
// contacts act across the faces through the rotated images.
// Smooth backing walls: inner cylinder R_i (at rest), outer cylinder R_o
// (rotating with Omega), bottom z = 0 (rotating with Omega where r > R_s).
// alpha must divide 360 degrees; alpha = 360 degrees is the full ring (no
// periodic faces).
#include "demcore/geometry/Domain.hpp"

namespace demcore
{

class SplitBottomWedge : public Domain
{
public:
    //- Radii [m], wedge angle [rad], rotation rate Omega [rad/s]
    SplitBottomWedge(double innerRadius, double outerRadius, double splitRadius,
                     double wedgeAngle, double rotationRate);

    double innerRadius() const { return Ri_; }
    double outerRadius() const { return Ro_; }
    double splitRadius() const { return Rs_; }
    double wedgeAngle() const { return alpha_; }
    double rotationRate() const { return omega_; }
    bool fullRing() const { return full_; }

    Image wrap(Vec3& x) const override;
    void ghostImages(const Vec3& x, double range, std::vector<int>& out) const override;
    void checkRange(double range) const override;
    double volume(double h) const override;
    bool insideWithMargin(const Vec3& x, double margin) const override;
    void bounds(double h, Vec3& lo, Vec3& hi) const override;
    std::string describe() const override;

    //- Distance of x from the half-plane phi = angle (containing the z axis)
    static double distanceToFace(const Vec3& x, double angle);

private:
    double Ri_, Ro_, Rs_, alpha_, omega_;
    bool full_;
};

} // namespace demcore
