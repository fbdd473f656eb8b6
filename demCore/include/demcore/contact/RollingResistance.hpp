#pragma once
// RollingResistance: rolling spring, dashpot and Coulomb limit (Luding 2008,
// Eq. 14-16), off by default (the paper has none).
//     v_r = R' (omega_i - omega_j) x n,  xi_r <- project(xi_r) + v_r dt,
//     f_r = -k_r xi_r - gamma_r v_r,  |f_r| <= mu_r f_n,
//     torque on i: R' n x f_r, on j: its negative;   R' = R_i R_j/(R_i+R_j).
// The power f_r . v_r is <= 0 for the dashpot: the torque opposes relative rolling.
#include "demcore/contact/ContactKinematics.hpp"
#include "demcore/contact/TangentialCundallStrack.hpp"
#include <string>

namespace demcore
{

class RollingResistance
{
public:
    RollingResistance(double stiffness, double dissipation, double friction);

    //- Update the spring; return the torque on i [N m]
    Vec3 torque(const ContactKinematics& c, double normalForce, Vec3& spring) const
    {
        TangentialCundallStrack::project(spring, c.n);
        const Vec3 vr = c.rRoll*cross(c.omegaRel, c.n);
        spring += c.dt*vr;
        Vec3 fr = -kr_*spring - gammar_*vr;
        const double fmax = mu_*(normalForce > 0.0 ? normalForce : 0.0);
        const double f2 = norm2(fr);
        if (f2 > fmax*fmax)
        {
            fr *= (f2 > 0.0 ? fmax/std::sqrt(f2) : 0.0);
            spring = kr_ > 0.0 ? (-1.0/kr_)*(fr + gammar_*vr) : Vec3{};
        }
        return c.rRoll*cross(c.n, fr);
    }

    std::string describe() const;

private:
    double kr_, gammar_, mu_;
};

} // namespace demcore
