#pragma once
// TorsionResistance: torsion spring, dashpot and Coulomb limit about the
// normal (Luding 2008, Eq. 17-19), off by default (the paper has none).
//     v_o = R' ((omega_i - omega_j) . n),  xi_o += v_o dt (a length along n),
//     f_o = -k_o xi_o - gamma_o v_o,  |f_o| <= mu_o f_n,
//     torque on i: R' f_o n, on j: its negative.
#include "demcore/contact/ContactKinematics.hpp"
#include <cmath>
#include <string>

namespace demcore
{

class TorsionResistance
{
public:
    TorsionResistance(double stiffness, double dissipation, double friction);

    //- Update the spring; return the torque on i [N m]
    Vec3 torque(const ContactKinematics& c, double normalForce, double& spring) const
    {
        const double vo = c.rRoll*dot(c.omegaRel, c.n);
        spring += c.dt*vo;
        double fo = -ko_*spring - gammao_*vo;
        const double fmax = mu_*(normalForce > 0.0 ? normalForce : 0.0);
        if (std::fabs(fo) > fmax)
        {
            fo = std::copysign(fmax, fo);
            spring = ko_ > 0.0 ? -(fo + gammao_*vo)/ko_ : 0.0;
        }
        return (c.rRoll*fo)*c.n;
    }

    std::string describe() const;

private:
    double ko_, gammao_, mu_;
};

} // namespace demcore
