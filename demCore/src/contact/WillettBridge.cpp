#include "demcore/contact/WillettBridge.hpp"
#include "demcore/core/Error.hpp"
#include "rheologyCore.H"
#include <sstream>

namespace demcore
{

WillettBridge::WillettBridge(double surfaceTension, double contactAngle, double volume)
    : sigma_(surfaceTension), theta_(contactAngle), volume_(volume)
{
    if (!(sigma_ >= 0.0)) throw SetupError("liquid bridge: surface tension must be >= 0");
    if (!(theta_ >= 0.0 && theta_ < 0.5*M_PI))
        throw SetupError("liquid bridge: contact angle must be in [0, 90) degrees");
    if (!(volume_ > 0.0)) throw SetupError("liquid bridge: volume must be > 0");
    rupture_ = (1.0 + 0.5*theta_)*std::cbrt(volume_);
    invVolume_ = 1.0/volume_;
    // The core owns f_c_max = 2 pi R sigma cos(theta): per unit radius here
    fmaxPerRadius_ = granular::rheology::maximumCapillaryForce(sigma_, theta_, 1.0);
}

std::string WillettBridge::describe() const
{
    std::ostringstream os;
    os << "adhesion: Willett liquid bridge sigma = " << sigma_ << " N/m, theta = "
       << theta_*180.0/M_PI << " deg, V_b = " << volume_ << " m^3, rupture distance "
       << rupture_ << " m";
    return os.str();
}

} // namespace demcore
