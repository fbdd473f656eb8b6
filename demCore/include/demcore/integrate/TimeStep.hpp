#pragma once
// Time step of the velocity-Verlet integration.
// Default: dt = fraction * t_c with t_c = pi / sqrt(k/m - (gamma/2m)^2) the
// contact duration of the LIGHTEST pair (the two lightest particles,
// m = m_min/2; a particle-wall pair has m = m_min and lasts longer).
// Paper: fraction = 1/50. An explicit override is accepted only up to
// dt_max = min(t_c, t_t)/10, where t_t = pi/omega_t is the period scale of
// the stiffest tangential mode of a solid sphere with rotation,
// omega_t^2 = k_t/m (1 + m R^2/I) = 3.5 k_t/m: beyond about t_c/3 velocity
// Verlet is unstable for the stiffest mode, and below 10 steps per contact
// the collision (restitution, duration) is resolved to worse than ~1%.
#include "demcore/contact/ContactLaw.hpp"
#include <string>

namespace demcore
{

struct TimeStepChoice
{
    double dt = 0.0;        //!< the step [s]
    double contactTime = 0; //!< t_c of the lightest pair [s]
    double limit = 0.0;     //!< largest accepted step [s]
};

//- fraction: of t_c (used when override <= 0); override: the user's step.
//  Throws SetupError with the reason when the override is too large.
TimeStepChoice chooseTimeStep(const ContactLaw& law, double lightestMass,
                              double fraction, double override);

} // namespace demcore
