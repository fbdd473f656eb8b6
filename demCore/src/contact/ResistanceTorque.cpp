#include "demcore/contact/ResistanceTorque.hpp"
#include "demcore/core/Error.hpp"
#include <sstream>

namespace demcore
{

template<class Mode>
ResistanceTorque<Mode>::ResistanceTorque(double stiffness, double dissipation, double friction)
    : k_(stiffness), gamma_(dissipation), mu_(friction)
{
    if (!(k_ >= 0.0) || !(gamma_ >= 0.0) || !(mu_ > 0.0))
        throw SetupError(std::string(Mode::name)
                         + " resistance: stiffness, dissipation >= 0 and friction > 0 required");
}

template<class Mode>
std::string ResistanceTorque<Mode>::describe() const
{
    std::ostringstream os;
    os << Mode::name << ": k_" << Mode::symbol << " = " << k_ << " N/m, gamma_" << Mode::symbol
       << " = " << gamma_ << " kg/s, mu_" << Mode::symbol << " = " << mu_;
    return os.str();
}

template class ResistanceTorque<RollingMode>;
template class ResistanceTorque<TorsionMode>;

} // namespace demcore
