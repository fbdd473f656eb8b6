// Two-particle normal collision with the linear spring-dashpot against the
// analytic damped oscillator (physics.md section 5):
//   omega_d = sqrt(k/m - (gamma/2m)^2), t_c = pi/omega_d,
//   e = exp(-pi gamma/(2 m omega_d)),  m = reduced mass.
#include "testSupport.hpp"
#include <gtest/gtest.h>
#include <cmath>

using namespace demcore;

namespace
{

struct Collision { double duration, restitution; };

// Head-on collision of spheres of radii r1, r2 (density 2000) in a large
// periodic box without gravity; the step is t_c/2000 of the analytic value.
Collision collide(double r1, double r2, double k, double gamma, double tcExpected)
{
    ParticleSet p;
    const double v0 = 0.05;
    p.add({0.02, 0.02, 0.02}, r1, 2000.0);
    p.add({0.02 + r1 + r2 + 1e-5, 0.02, 0.02}, r2, 2000.0);
    p.v[0] = {v0, 0, 0};
    p.v[1] = {-v0, 0, 0};
    const double dt = tcExpected/2000.0;
    System sys = test::makeBoxSystem(p, {0.04, 0.04, 0.04}, false, test::makeLaw(k, gamma), dt, {});
    sys.initialise();
    double tStart = -1.0, tEnd = -1.0;
    for (int s = 0; s < 200000 && tEnd < 0.0; ++s)
    {
        const double before = sys.time();
        const double overlapBefore = r1 + r2 - norm(sys.particles().x[1] - sys.particles().x[0]);
        sys.step();
        const double overlap = r1 + r2 - norm(sys.particles().x[1] - sys.particles().x[0]);
        // interpolate the zero crossings of the overlap linearly
        if (tStart < 0.0 && overlapBefore <= 0.0 && overlap > 0.0)
            tStart = before + dt*(-overlapBefore)/(overlap - overlapBefore);
        if (tStart >= 0.0 && overlapBefore > 0.0 && overlap <= 0.0)
            tEnd = before + dt*overlapBefore/(overlapBefore - overlap);
    }
    const Vec3 vRel = sys.particles().v[1] - sys.particles().v[0];
    return {tEnd - tStart, vRel.x/(2.0*v0)};
}

void checkPair(double r1, double r2, double k, double gamma)
{
    const double rho = 2000.0;
    const double m1 = rho*4.0/3.0*M_PI*r1*r1*r1, m2 = rho*4.0/3.0*M_PI*r2*r2*r2;
    const double m = m1*m2/(m1 + m2);
    const double wd = std::sqrt(k/m - std::pow(gamma/(2.0*m), 2));
    const double tc = M_PI/wd;
    const double e = std::exp(-M_PI*gamma/(2.0*m*wd));
    const Collision c = collide(r1, r2, k, gamma, tc);
    EXPECT_NEAR(c.duration, tc, 2e-3*tc) << "r1 " << r1 << " r2 " << r2;
    EXPECT_NEAR(c.restitution, e, 2e-3) << "r1 " << r1 << " r2 " << r2;
}

} // namespace

TEST(NormalCollision, EqualSpheresPaperParameters)
{
    // d = 2.2 mm, k = 120 N/m, gamma_o = 0.5e-3 kg/s: e about 0.97
    checkPair(1.1e-3, 1.1e-3, 120.0, 0.5e-3);
}

TEST(NormalCollision, UnequalSpheresPaperParameters)
{
    // the extremes of the paper's distribution, d_max/d_min = 2
    checkPair(1.4667e-3, 0.7333e-3, 120.0, 0.5e-3);
}

TEST(NormalCollision, StronglyDampedUnequalSpheres)
{
    // a damping that gives e about 0.5 for the smaller pair
    checkPair(1.1e-3, 0.8e-3, 120.0, 1.0e-2);
}

TEST(NormalCollision, HandComputedPaperNumbers)
{
    // physics.md: the smallest pair (d = 1.467 mm) has t_c about 3.7e-4 s.
    // m = 2000 pi/6 d^3 = 3.305e-6 kg, m_red = 1.652e-6 kg,
    // omega_d = sqrt(120/1.652e-6 - (0.5e-3/3.305e-6)^2) = 8522 1/s
    const NormalSpringDashpot normal(120.0, 0.5e-3);
    const double mred = 0.5*2000.0*M_PI/6.0*std::pow(1.4667e-3, 3);
    EXPECT_NEAR(normal.contactDuration(mred), 3.686e-4, 0.01e-4);
}

#include "demcore/integrate/TimeStep.hpp"
#include "demcore/core/Error.hpp"

TEST(TimeStep, DefaultIsOneFiftiethOfLightestPairAndOverridesAreChecked)
{
    const ContactLaw law = test::makeLaw(120.0, 0.5e-3, 0.01, 120.0, 0.5e-3);
    const double m = 2000.0*M_PI/6.0*std::pow(1.4667e-3, 3);
    const TimeStepChoice c = chooseTimeStep(law, m, 1.0/50.0, 0.0);
    EXPECT_NEAR(c.dt, 3.6866e-4/50.0, 1e-9);   // about 7.4e-6 s (physics.md: about 7e-6 s)
    EXPECT_NO_THROW(chooseTimeStep(law, m, 0.02, 1e-5));
    EXPECT_THROW(chooseTimeStep(law, m, 0.02, 1e-4), SetupError);
}
