#pragma once
// TangentialCundallStrack: tangential spring, dashpot and Coulomb limit
// (Cundall & Strack 1979; Luding 2008 Eq. 11-13):
//     xi  <- project(xi) + v_t dt,   f_t = -k_t xi - gamma_t v_t,
//     |f_t| <= mu_p f_n  (sliding: f_t scaled to mu_p f_n and the spring
//                         reset to xi = -(f_t + gamma_t v_t)/k_t).
// project(xi): the spring is rotated back into the current tangent plane,
// keeping its length, as the contact rotates (xi - (xi.n)n, rescaled).
// Choice (paper silent): the Coulomb limit uses the elastic-dissipative
// normal force f_n only, max(f_n, 0); a liquid bridge does not raise it.
#include "demcore/contact/ContactKinematics.hpp"
#include <cmath>
#include <string>

namespace demcore
{

class TangentialCundallStrack
{
public:
    TangentialCundallStrack(double stiffness, double dissipation, double friction);

    double stiffness() const { return kt_; }
    double dissipation() const { return gammat_; }
    double friction() const { return mu_; }

    //- Rotate a spring back into the tangent plane of n, keeping its length
    static void project(Vec3& spring, const Vec3& n)
    {
        const double s2 = norm2(spring);
        if (s2 == 0.0) return;
        spring -= dot(spring, n)*n;
        const double p2 = norm2(spring);
        if (p2 > 0.0) spring *= std::sqrt(s2/p2);
    }

    //- Update the spring and return f_t on i [N]
    Vec3 force(const ContactKinematics& c, double normalForce, Vec3& spring) const
    {
        project(spring, c.n);
        spring += c.dt*c.vt;
        Vec3 ft = -kt_*spring - gammat_*c.vt;
        const double fmax = mu_*(normalForce > 0.0 ? normalForce : 0.0);
        const double ft2 = norm2(ft);
        if (ft2 > fmax*fmax)
        {
            ft *= (ft2 > 0.0 ? fmax/std::sqrt(ft2) : 0.0);
            if (kt_ > 0.0) spring = (-1.0/kt_)*(ft + gammat_*c.vt);
            else spring = Vec3{};
        }
        return ft;
    }

    std::string describe() const;

private:
    double kt_, gammat_, mu_;
};

} // namespace demcore
