#include "demcore/integrate/TimeStep.hpp"
#include "demcore/core/Error.hpp"
#include <algorithm>
#include <cmath>
#include <sstream>

namespace demcore
{

TimeStepChoice chooseTimeStep(const ContactLaw& law, double lightestMass,
                              double fraction, double override)
{
    TimeStepChoice c;
    const double mred = 0.5*lightestMass;
    c.contactTime = law.parts().normal.contactDuration(mred);
    double tt = 1e300;
    if (law.parts().tangential && law.parts().tangential->stiffness() > 0.0)
        tt = M_PI/std::sqrt(3.5*law.parts().tangential->stiffness()/mred);
    c.limit = 0.1*std::min(c.contactTime, tt);
    if (override > 0.0)
    {
        if (override > c.limit)
        {
            std::ostringstream os;
            os.precision(4);
            os << "run.timeStep = " << override << " s is too large: the lightest pair (m_red = "
               << mred << " kg) has contact duration t_c = " << c.contactTime
               << " s and the stiffest tangential mode t_t = " << tt
               << " s; velocity Verlet needs dt <= min(t_c, t_t)/10 = " << c.limit
               << " s to resolve a contact (and is unstable beyond about t_c/3)";
            throw SetupError(os.str());
        }
        c.dt = override;
    }
    else
        c.dt = fraction*c.contactTime;
    return c;
}

} // namespace demcore
