#include "demcore/contact/RollingResistance.hpp"
#include "demcore/core/Error.hpp"
#include <sstream>

namespace demcore
{

RollingResistance::RollingResistance(double stiffness, double dissipation, double friction)
    : kr_(stiffness), gammar_(dissipation), mu_(friction)
{
    if (!(kr_ >= 0.0) || !(gammar_ >= 0.0) || !(mu_ > 0.0))
        throw SetupError("rolling resistance: stiffness, dissipation >= 0 and friction > 0 required");
}

std::string RollingResistance::describe() const
{
    std::ostringstream os;
    os << "rolling: k_r = " << kr_ << " N/m, gamma_r = " << gammar_ << " kg/s, mu_r = " << mu_;
    return os.str();
}

} // namespace demcore
