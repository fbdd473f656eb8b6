// The composer rejects parts that do not fit together.
#include "demcore/contact/ContactLaw.hpp"
#include "demcore/core/Error.hpp"
#include <gtest/gtest.h>

using namespace demcore;

TEST(Composer, RollingWithoutSlidingFrictionIsRejected)
{
    ContactLaw::Parts parts;
    parts.rolling = RollingResistance(10.0, 1e-4, 0.1);
    EXPECT_THROW(ContactLaw{parts}, SetupError);
    parts.rolling.reset();
    parts.torsion = TorsionResistance(10.0, 1e-4, 0.1);
    EXPECT_THROW(ContactLaw{parts}, SetupError);
    parts.tangential = TangentialCundallStrack(120.0, 0.5e-3, 0.01);
    EXPECT_NO_THROW(ContactLaw{parts});
}

TEST(Composer, BadPartsAreRejected)
{
    EXPECT_THROW(NormalSpringDashpot(-1.0, 0.0), SetupError);
    EXPECT_THROW(WillettBridge(0.1, 2.0, 75e-12), SetupError); // theta > 90 deg
    EXPECT_THROW(WillettBridge(0.1, 0.3, 0.0), SetupError);
}

TEST(Composer, RollingResistanceOpposesRelativeRotation)
{
    // pure damping: the torque on i is antiparallel to omega_i - omega_j
    const RollingResistance r(0.0, 1e-3, 1.0);
    ContactKinematics c;
    c.n = {1, 0, 0};
    c.omegaRel = {0, 0, 10.0};
    c.rRoll = 1e-3;
    c.dt = 1e-6;
    Vec3 spring;
    const Vec3 m = r.torque(c, 1.0, spring);
    EXPECT_NEAR(m.z, -1e-3*1e-3*1e-3*10.0, 1e-15);
}
