// Energy conservation: without damping and friction, velocity Verlet keeps
// kinetic + elastic energy constant; the drift over 10^4 steps of t_c/50
// must stay below 1e-4 of the total.
#include "testSupport.hpp"
#include <gtest/gtest.h>
#include <cmath>
#include <random>

using namespace demcore;

TEST(Energy, UndampedFrictionlessGasConservesEnergy)
{
    const double k = 120.0, rho = 2000.0;
    ParticleSet p;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    // 4 x 4 x 4 spheres, d between 1.467 and 2.933 mm, spacing 3.2 mm
    const double a = 3.2e-3;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            for (int l = 0; l < 4; ++l)
            {
                const double r = 0.5e-3*(2.2 + 0.733*u(rng));
                p.add({(i + 0.5)*a, (j + 0.5)*a, (l + 0.5)*a}, r, rho);
                p.v.back() = {0.05*u(rng), 0.05*u(rng), 0.05*u(rng)};
            }
    double mmin = 1e300;
    for (double m : p.mass) mmin = std::min(mmin, m);
    const double tc = M_PI/std::sqrt(k/(0.5*mmin));
    System sys = test::makeBoxSystem(p, {4*a, 4*a, 4*a}, false, test::makeLaw(k, 0.0), tc/50.0, {});
    sys.initialise();
    const double e0 = sys.kineticEnergy() + sys.elasticEnergy();
    std::size_t contacts = 0;
    for (int s = 0; s < 10000; ++s)
    {
        sys.step();
        contacts += sys.contacts();
    }
    const double e1 = sys.kineticEnergy() + sys.elasticEnergy();
    EXPECT_GT(contacts, 1000u); // the gas is dense enough to collide often
    EXPECT_LT(std::fabs(e1 - e0)/e0, 1e-4);
}
