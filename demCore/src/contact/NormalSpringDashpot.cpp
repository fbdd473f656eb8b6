#include "demcore/contact/NormalSpringDashpot.hpp"
#include "demcore/core/Error.hpp"
#include <cmath>
#include <sstream>

namespace demcore
{

NormalSpringDashpot::NormalSpringDashpot(double stiffness, double dissipation)
    : k_(stiffness), gamma_(dissipation)
{
    if (!(k_ > 0.0))
        throw SetupError("normal contact: stiffness must be > 0, got " + std::to_string(k_));
    if (!(gamma_ >= 0.0))
        throw SetupError("normal contact: dissipation must be >= 0, got " + std::to_string(gamma_));
}

double NormalSpringDashpot::contactDuration(double meff) const
{
    const double a = gamma_/(2.0*meff);
    const double w2 = k_/meff - a*a;
    if (!(w2 > 0.0))
    {
        std::ostringstream os;
        os << "normal contact: pair of reduced mass " << meff
           << " kg is over-damped (gamma/(2 m) = " << a << " >= sqrt(k/m) = "
           << std::sqrt(k_/meff) << "): no contact duration";
        throw SetupError(os.str());
    }
    return M_PI/std::sqrt(w2);
}

std::string NormalSpringDashpot::describe() const
{
    std::ostringstream os;
    os << "normal: linear spring-dashpot k = " << k_ << " N/m, gamma_o = " << gamma_ << " kg/s";
    return os.str();
}

} // namespace demcore
