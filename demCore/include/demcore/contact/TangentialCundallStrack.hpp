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

    //- Rotate a spring back into the tangent plane of n, keeping its length.
    //  The length is restored exactly (one sqrt and one division) when the
    //  projection shortened it by more than 1e-10 relative; below that
    //  (a step's rotation of a contact is ~1e-6 rad) the plain projection's
    //  loss, second order in the rotation, is left: at most 1e-10 per step.
    static void project(Vec3& spring, const Vec3& n)
    {
        // branch-free (selects, not jumps): the engine's kernel runs it in SIMD lanes
        const double d = dot(spring, n);
        const double s2 = norm2(spring);
        const double p2 = s2 - d*d; // |spring|^2 after the projection
        const double scale = (d*d > 2e-10*s2 && p2 > 0.0) ? std::sqrt(s2/p2) : 1.0;
        spring = scale*(spring - d*n);
    }

    //- Update the spring and return f_t on i [N]
    Vec3 force(const ContactKinematics& c, double normalForce, Vec3& spring) const
    {
        project(spring, c.n);
        spring += c.dt*c.vt;
        const Vec3 trial = -kt_*spring - gammat_*c.vt;
        const double fmax = mu_*(normalForce > 0.0 ? normalForce : 0.0);
        const double ft2 = norm2(trial);
        const bool sliding = ft2 > fmax*fmax; // then ft2 > 0
        const Vec3 ft = (sliding ? fmax/std::sqrt(ft2) : 1.0)*trial;
        const Vec3 slid = negInvKt_*(ft + gammat_*c.vt); // 0 when k_t = 0
        spring = Vec3{sliding ? slid.x : spring.x, sliding ? slid.y : spring.y, sliding ? slid.z : spring.z};
        return ft;
    }

    std::string describe() const;

private:
    double kt_, gammat_, mu_;
    double negInvKt_; //!< -1/k_t (0 when k_t = 0)
};

} // namespace demcore
