#pragma once
// NormalSpringDashpot: linear elastic-dissipative normal force (paper Sec. 2,
// Table 1; Luding 2008):
//     f_n = k delta - gamma_o v_n        (on i, along n; v_n < 0 approaching)
// No clipping of the (small) attractive dashpot force at the end of a
// collision: this keeps the textbook solution of the damped oscillator,
//     omega_d = sqrt(k/m_red - (gamma/(2 m_red))^2),  t_c = pi/omega_d,
//     e = exp(-gamma/(2 m_red) t_c),
// which the time step and the tests rely on (physics.md section 5).
#include "demcore/contact/ContactKinematics.hpp"
#include <string>

namespace demcore
{

class NormalSpringDashpot
{
public:
    NormalSpringDashpot(double stiffness, double dissipation);

    double stiffness() const { return k_; }
    double dissipation() const { return gamma_; }

    //- f_n [N], repulsive positive
    double force(const ContactKinematics& c) const
    {
        return k_*c.overlap - gamma_*c.vn;
    }
    //- Elastic energy k delta^2 / 2 [J]
    double energy(double overlap) const { return 0.5*k_*overlap*overlap; }

    //- Contact duration of a pair of reduced mass meff [s]; throws
    //  SetupError when the pair is over-damped (no bounce)
    double contactDuration(double meff) const;

    std::string describe() const;

private:
    double k_, gamma_;
};

} // namespace demcore
