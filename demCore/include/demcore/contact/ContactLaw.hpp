#pragma once
// ContactLaw: the composer of the contact pipeline. It owns one part of each
// kind (normal always; tangential, rolling, torsion, adhesion optional),
// checks at construction that they fit together, and evaluates them in a
// fixed order for one pair:
//   1. adhesion state (bridge formed on contact, ruptured beyond s_c),
//   2. if touching: normal f_n, tangential f_t (Coulomb with f_n), rolling
//      and torsion torques (Coulomb with f_n),
//      else: all springs are cleared (a new contact starts unloaded),
//   3. force on i = (f_n - F_cap) n + f_t.
// Compatibility rules (SetupError otherwise): rolling or torsion need the
// tangential part (a rolling resistance without sliding friction would let
// the sphere slide freely while resisting rolling, which no model here is
// calibrated for); a bridge needs a positive rupture distance.
#include "demcore/contact/ContactKinematics.hpp"
#include "demcore/contact/NormalSpringDashpot.hpp"
#include "demcore/contact/ResistanceTorque.hpp"
#include "demcore/contact/TangentialCundallStrack.hpp"
#include "demcore/contact/WillettBridge.hpp"
#include <optional>
#include <string>

namespace demcore
{

class ContactLaw
{
public:
    struct Parts
    {
        NormalSpringDashpot normal{120.0, 0.5e-3};
        std::optional<TangentialCundallStrack> tangential;
        std::optional<RollingResistance> rolling;
        std::optional<TorsionResistance> torsion;
        std::optional<WillettBridge> bridge;
    };

    explicit ContactLaw(Parts parts);

    const Parts& parts() const { return p_; }
    //- Largest surface separation at which the law can still act [m]
    double interactionRange() const { return p_.bridge ? p_.bridge->ruptureDistance() : 0.0; }
    bool adhesive() const { return p_.bridge.has_value(); }

    //- Which optional parts are present (selects the kernel instance)
    bool hasTangential() const { return p_.tangential.has_value(); }
    bool hasRollingOrTorsion() const { return p_.rolling || p_.torsion; }

    //- Evaluate the pipeline for one pair (updates its history)
    ContactForce evaluate(const ContactKinematics& c, ContactHistory& h) const
    {
        if (p_.bridge)
        {
            if (hasRollingOrTorsion()) return evaluateAs<true, true, true>(c, h);
            return p_.tangential ? evaluateAs<true, false, true>(c, h) : evaluateAs<false, false, true>(c, h);
        }
        if (hasRollingOrTorsion()) return evaluateAs<true, true, false>(c, h);
        return p_.tangential ? evaluateAs<true, false, false>(c, h) : evaluateAs<false, false, false>(c, h);
    }

    //- The same with the optional parts fixed at compile time (the engine's
    //  kernels; the flags must match the parts: see evaluate()).
    //  c.rBridge is read only with Bridge, c.rRoll only with RollTorsion.
    template<bool Tangential, bool RollTorsion, bool Bridge>
    [[gnu::always_inline]] inline ContactForce evaluateAs(const ContactKinematics& c, ContactHistory& h) const
    {
        // Without rolling/torsion the pipeline is branch-free (both sides of
        // "touching" are computed and selected), so the engine evaluates it
        // in SIMD lanes; the result is that of the branches written above.
        ContactForce out;
        double fcap = 0.0;
        if constexpr (Bridge)
        {
            out.bridge = p_.bridge->update(h.bridge, c.overlap);
            const double willett = p_.bridge->force(-c.overlap, c.rBridge); // evaluated always: no branch
            fcap = out.bridge ? willett : 0.0;
        }
        const bool touching = c.overlap > 0.0;
        out.interacting = touching || out.bridge;
        const double fn = p_.normal.force(c);
        const double fnet = touching ? fn - fcap : -fcap; // -fcap = 0 without a bridge
        out.force = fnet*c.n;
        if constexpr (Tangential)
        {
            Vec3 spring = h.slide;
            const Vec3 ft = p_.tangential->force(c, fn, spring);
            h.slide = Vec3{touching ? spring.x : 0.0, touching ? spring.y : 0.0, touching ? spring.z : 0.0};
            const Vec3 ftOn{touching ? ft.x : 0.0, touching ? ft.y : 0.0, touching ? ft.z : 0.0};
            out.force += ftOn;
            const Vec3 nxft = cross(c.n, ftOn);
            out.torqueI = -c.leverI*nxft;
            out.torqueJ = -c.leverJ*nxft;
        }
        if constexpr (RollTorsion)
        {
            if (touching)
            {
                if (p_.rolling)
                {
                    const Vec3 m = p_.rolling->torque(c, fn, h.roll);
                    out.torqueI += m;
                    out.torqueJ -= m;
                }
                if (p_.torsion)
                {
                    const Vec3 m = p_.torsion->torque(c, fn, h.twist);
                    out.torqueI += m;
                    out.torqueJ -= m;
                }
            }
            else { h.roll = Vec3{}; h.twist = 0.0; }
        }
        return out;
    }

    std::string describe() const;

private:
    Parts p_;
};

} // namespace demcore
