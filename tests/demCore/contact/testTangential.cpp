// A sphere sliding on a plane (Coulomb friction mu_p, no spin at t = 0):
// while sliding, dv/dt = -mu_p g and d(omega R)/dt = 5/2 mu_p g (solid
// sphere), so rolling starts at t* = 2 v0 / (7 mu_p g) with v* = 5/7 v0 and
// the sphere then rolls at constant speed. The tangential force never
// exceeds mu_p f_n.
#include "testSupport.hpp"
#include <gtest/gtest.h>
#include <cmath>

using namespace demcore;

TEST(Tangential, SlidingSphereDeceleratesAndStartsRolling)
{
    const double R = 1.1e-3, rho = 2000.0, g = 9.81, mu = 0.2, k = 120.0;
    const double m = rho*4.0/3.0*M_PI*R*R*R;
    ParticleSet p;
    // resting at the static overlap m g / k: no bounce
    p.add({0.01, 0.01, R - m*g/k}, R, rho);
    const double v0 = 0.05;
    p.v[0] = {v0, 0, 0};
    const ContactLaw law = test::makeLaw(k, 0.5e-3, mu, k, 0.5e-3);
    const double dt = 2e-6;
    System sys = test::makeBoxSystem(p, {0.2, 0.02, 0.02}, true, law, dt, {0, 0, -g});
    sys.initialise();

    const double tStar = 2.0*v0/(7.0*mu*g);
    double maxRatio = 0.0;
    bool checkedHalf = false;
    while (sys.time() < 2.0*tStar)
    {
        sys.step();
        const auto& wf = sys.wallForces();
        ASSERT_EQ(wf.size(), 1u);
        const Vec3 f = wf[0].f;
        const double fn = f.z;
        const double ft = std::hypot(f.x, f.y);
        if (fn > 0.0) maxRatio = std::max(maxRatio, ft/(mu*fn));
        if (!checkedHalf && sys.time() >= 0.5*tStar)
        {
            checkedHalf = true;
            const double t = sys.time();
            EXPECT_NEAR(sys.particles().v[0].x, v0 - mu*g*t, 0.01*v0);
            EXPECT_NEAR(sys.particles().w[0].y*R, 2.5*mu*g*t, 0.01*v0);
        }
    }
    EXPECT_TRUE(checkedHalf);
    EXPECT_LE(maxRatio, 1.0 + 1e-9);
    // rolling: v = 5/7 v0 and v = omega R (omega about +y for motion along +x)
    EXPECT_NEAR(sys.particles().v[0].x, 5.0/7.0*v0, 0.01*v0);
    EXPECT_NEAR(sys.particles().w[0].y*R, sys.particles().v[0].x, 0.01*v0);
}

TEST(Tangential, SpringIsProjectedOntoTheRotatedTangentPlane)
{
    // a spring along x, contact normal turned from z to x: the spring keeps
    // its length and lies in the new tangent plane
    Vec3 s{1e-6, 0, 0};
    const double a = 0.3;
    const Vec3 n{std::sin(a), 0.0, std::cos(a)};
    TangentialCundallStrack::project(s, n);
    EXPECT_NEAR(norm(s), 1e-6, 1e-18);
    EXPECT_NEAR(dot(s, n), 0.0, 1e-20);
    EXPECT_NEAR(s.x, 1e-6*std::cos(a), 1e-18);
    EXPECT_NEAR(s.z, -1e-6*std::sin(a), 1e-18);
}

TEST(Tangential, StickingContactActsAsSpring)
{
    // below the Coulomb limit: f_t = -k_t xi - gamma_t v_t after one step
    const TangentialCundallStrack t(120.0, 0.5e-3, 0.5);
    ContactKinematics c;
    c.n = {0, 0, 1};
    c.vt = {0.01, 0, 0};
    c.dt = 1e-5;
    Vec3 spring;
    const Vec3 f = t.force(c, 1.0, spring);
    EXPECT_NEAR(spring.x, 1e-7, 1e-20);
    EXPECT_NEAR(f.x, -120.0*1e-7 - 0.5e-3*0.01, 1e-15);
}
