#pragma once
// ResistanceTorque<Mode>: the rolling and the torsion resistance of a contact
// (Luding 2008, Eq. 14-19), one spring, dashpot and Coulomb limit written
// once; Mode says what turns (a vector spring across n, or a scalar one
// about n). Both are off by default (the paper has none).
//     rolling (Eq. 14-16):  v_r = R' (omega_i - omega_j) x n,
//                           xi_r <- project(xi_r) + v_r dt,
//                           f_r = -k_r xi_r - gamma_r v_r, |f_r| <= mu_r f_n,
//                           torque on i: R' n x f_r
//     torsion (Eq. 17-19):  v_o = R' ((omega_i - omega_j) . n),
//                           xi_o += v_o dt (a length along n),
//                           f_o = -k_o xi_o - gamma_o v_o, |f_o| <= mu_o f_n,
//                           torque on i: R' f_o n
// with R' = R_i R_j/(R_i + R_j); the torque on j is the negative. On a slip
// the force is cut to the Coulomb limit and the spring reset to the value
// that gives it, xi = -(f + gamma v)/k (xi = 0 for k = 0). The power f . v is
// <= 0 for the dashpot: the torque opposes the relative rotation.
// Each Mode keeps the arithmetic of its former class (RollingResistance,
// TorsionResistance) operation for operation, so trajectories stay bit for bit.
#include "demcore/contact/ContactKinematics.hpp"
#include "demcore/contact/TangentialCundallStrack.hpp"
#include <cmath>
#include <string>

namespace demcore
{

//- Rolling: a vector spring across the normal
struct RollingMode
{
    using Spring = Vec3;
    static constexpr const char* name = "rolling";
    static constexpr const char* symbol = "r";
    static void project(Vec3& spring, const Vec3& n) { TangentialCundallStrack::project(spring, n); }
    static Vec3 velocity(const ContactKinematics& c) { return c.rRoll*cross(c.omegaRel, c.n); }
    //- Cut f to fmax; true when it was above
    static bool limit(Vec3& f, double fmax)
    {
        const double f2 = norm2(f);
        if (!(f2 > fmax*fmax)) return false;
        f *= (f2 > 0.0 ? fmax/std::sqrt(f2) : 0.0);
        return true;
    }
    static Vec3 springAt(const Vec3& f, const Vec3& v, double k, double gamma)
    {
        return k > 0.0 ? (-1.0/k)*(f + gamma*v) : Vec3{};
    }
    static Vec3 torque(const ContactKinematics& c, const Vec3& f) { return c.rRoll*cross(c.n, f); }
};

//- Torsion: a scalar spring about the normal
struct TorsionMode
{
    using Spring = double;
    static constexpr const char* name = "torsion";
    static constexpr const char* symbol = "o";
    static void project(double&, const Vec3&) {}
    static double velocity(const ContactKinematics& c) { return c.rRoll*dot(c.omegaRel, c.n); }
    static bool limit(double& f, double fmax)
    {
        if (!(std::fabs(f) > fmax)) return false;
        f = std::copysign(fmax, f);
        return true;
    }
    static double springAt(double f, double v, double k, double gamma)
    {
        return k > 0.0 ? -(f + gamma*v)/k : 0.0;
    }
    static Vec3 torque(const ContactKinematics& c, double f) { return (c.rRoll*f)*c.n; }
};

template<class Mode>
class ResistanceTorque
{
public:
    using Spring = typename Mode::Spring;

    //- stiffness, dissipation >= 0 and friction > 0, else SetupError
    ResistanceTorque(double stiffness, double dissipation, double friction);

    //- Update the spring; return the torque on i [N m]
    Vec3 torque(const ContactKinematics& c, double normalForce, Spring& spring) const
    {
        Mode::project(spring, c.n);
        const Spring v = Mode::velocity(c);
        spring += c.dt*v;
        Spring f = -k_*spring - gamma_*v;
        const double fmax = mu_*(normalForce > 0.0 ? normalForce : 0.0);
        if (Mode::limit(f, fmax)) spring = Mode::springAt(f, v, k_, gamma_);
        return Mode::torque(c, f);
    }

    std::string describe() const;

private:
    double k_, gamma_, mu_;
};

using RollingResistance = ResistanceTorque<RollingMode>;
using TorsionResistance = ResistanceTorque<TorsionMode>;

extern template class ResistanceTorque<RollingMode>;
extern template class ResistanceTorque<TorsionMode>;

} // namespace demcore
