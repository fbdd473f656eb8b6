#include "demcore/contact/TangentialCundallStrack.hpp"
#include "demcore/core/Error.hpp"
#include <sstream>

namespace demcore
{

TangentialCundallStrack::TangentialCundallStrack(double stiffness, double dissipation, double friction)
    : kt_(stiffness), gammat_(dissipation), mu_(friction)
{
    if (!(kt_ >= 0.0) || !(gammat_ >= 0.0) || !(mu_ >= 0.0))
        throw SetupError("tangential contact: stiffness, dissipation and friction must be >= 0");
    negInvKt_ = kt_ > 0.0 ? -1.0/kt_ : 0.0;
}

std::string TangentialCundallStrack::describe() const
{
    std::ostringstream os;
    os << "tangential: Cundall-Strack k_t = " << kt_ << " N/m, gamma_t = " << gammat_
       << " kg/s, mu_p = " << mu_;
    return os.str();
}

} // namespace demcore
