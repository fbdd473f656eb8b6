#include "demcore/contact/ContactLaw.hpp"
#include "demcore/core/Error.hpp"

namespace demcore
{

ContactLaw::ContactLaw(Parts parts) : p_(std::move(parts))
{
    if ((p_.rolling || p_.torsion) && !p_.tangential)
        throw SetupError("contact law: rolling or torsion resistance needs a tangential "
                         "(sliding friction) part; set contact.friction > 0 or switch them off");
    if (p_.bridge && !(p_.bridge->ruptureDistance() > 0.0))
        throw SetupError("contact law: the liquid bridge has no positive rupture distance");
}

std::string ContactLaw::describe() const
{
    std::string s = p_.normal.describe();
    s += "; " + (p_.tangential ? p_.tangential->describe() : std::string("tangential: none"));
    if (p_.rolling) s += "; " + p_.rolling->describe();
    if (p_.torsion) s += "; " + p_.torsion->describe();
    s += "; " + (p_.bridge ? p_.bridge->describe() : std::string("adhesion: none"));
    return s;
}

} // namespace demcore
