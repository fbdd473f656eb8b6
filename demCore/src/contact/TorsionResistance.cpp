#include "demcore/contact/TorsionResistance.hpp"
#include "demcore/core/Error.hpp"
#include <sstream>

namespace demcore
{

TorsionResistance::TorsionResistance(double stiffness, double dissipation, double friction)
    : ko_(stiffness), gammao_(dissipation), mu_(friction)
{
    if (!(ko_ >= 0.0) || !(gammao_ >= 0.0) || !(mu_ > 0.0))
        throw SetupError("torsion resistance: stiffness, dissipation >= 0 and friction > 0 required");
}

std::string TorsionResistance::describe() const
{
    std::ostringstream os;
    os << "torsion: k_o = " << ko_ << " N/m, gamma_o = " << gammao_ << " kg/s, mu_o = " << mu_;
    return os.str();
}

} // namespace demcore
