#include "demcore/geometry/SplitBottomWedge.hpp"
#include "demcore/core/Error.hpp"
#include <algorithm>
#include <cmath>
#include <sstream>

namespace demcore
{

SplitBottomWedge::SplitBottomWedge(double innerRadius, double outerRadius, double splitRadius,
                                   double wedgeAngle, double rotationRate)
    : Ri_(innerRadius), Ro_(outerRadius), Rs_(splitRadius), alpha_(wedgeAngle),
      omega_(rotationRate), full_(std::fabs(wedgeAngle - 2.0*M_PI) < 1e-12)
{
    if (!(Ri_ >= 0.0 && Ri_ < Rs_ && Rs_ < Ro_))
        throw SetupError("split-bottom wedge: need 0 <= R_i < R_s < R_o");
    if (!full_)
    {
        images_.push_back(Image::rotation(alpha_));   // 1: copy beyond phi = alpha
        images_.push_back(Image::rotation(-alpha_));  // 2: copy below phi = 0
    }
    walls_.emplace_back("innerCylinder", Wall::InnerCylinder, Ri_, 0.0);
    walls_.emplace_back("outerCylinder", Wall::OuterCylinder, Ro_, omega_);
    walls_.emplace_back("bottom", Wall::BottomPlane, 0.0, omega_, Rs_);
}

double SplitBottomWedge::distanceToFace(const Vec3& x, double angle)
{
    // rotate by -angle: the face becomes the half-plane y = 0, x >= 0
    const double c = std::cos(angle), s = std::sin(angle);
    const double xr = c*x.x + s*x.y, yr = -s*x.x + c*x.y;
    return xr >= 0.0 ? std::fabs(yr) : std::sqrt(xr*xr + yr*yr);
}

Image SplitBottomWedge::wrap(Vec3& x) const
{
    if (full_) return Image{};
    double phi = std::atan2(x.y, x.x);
    if (phi < 0.0) phi += 2.0*M_PI;
    if (phi < alpha_) return Image{};
    const double k = std::floor(phi/alpha_);
    const Image m = Image::rotation(-k*alpha_);
    x = m.apply(x);
    return m;
}

void SplitBottomWedge::ghostImages(const Vec3& x, double range, std::vector<int>& out) const
{
    if (full_) return;
    if (distanceToFace(x, 0.0) < range) out.push_back(1);
    if (distanceToFace(x, alpha_) < range) out.push_back(2);
}

void SplitBottomWedge::checkRange(double range) const
{
    if (full_) return;
    // the narrowest place is the inner cylinder: its arc must hold two ranges
    const double width = 2.0*Ri_*std::sin(0.5*std::min(alpha_, M_PI));
    if (!(width > 2.0*range))
    {
        std::ostringstream os;
        os << "split-bottom wedge: the wedge is " << width << " m wide at the inner radius, "
           << "less than twice the neighbour range " << 2.0*range
           << " m; use a larger wedge angle or inner radius";
        throw SetupError(os.str());
    }
}

double SplitBottomWedge::volume(double h) const
{
    return 0.5*alpha_*(Ro_*Ro_ - Ri_*Ri_)*h;
}

bool SplitBottomWedge::insideWithMargin(const Vec3& x, double margin) const
{
    const double r = std::sqrt(x.x*x.x + x.y*x.y);
    if (r < Ri_ + margin || r > Ro_ - margin || x.z < margin) return false;
    if (full_) return true;
    double phi = std::atan2(x.y, x.x);
    if (phi < 0.0) phi += 2.0*M_PI;
    return phi < alpha_ && distanceToFace(x, 0.0) >= margin && distanceToFace(x, alpha_) >= margin;
}

void SplitBottomWedge::bounds(double h, Vec3& lo, Vec3& hi) const
{
    if (full_ || alpha_ > 0.5*M_PI)
    {
        lo = {-Ro_, -Ro_, 0.0};
        hi = {Ro_, Ro_, h};
        return;
    }
    // 0 <= alpha <= 90 deg: x is smallest at r = R_i, phi = alpha
    lo = {Ri_*std::cos(alpha_), 0.0, 0.0};
    hi = {Ro_, Ro_*std::sin(alpha_), h};
}

std::string SplitBottomWedge::describe() const
{
    std::ostringstream os;
    os << "split-bottom wedge R_i = " << Ri_ << " m, R_s = " << Rs_ << " m, R_o = " << Ro_
       << " m, angle " << alpha_*180.0/M_PI << " deg, Omega = " << omega_ << " rad/s";
    return os.str();
}

} // namespace demcore
