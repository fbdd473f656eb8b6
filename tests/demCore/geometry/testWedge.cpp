// Rotational periodicity of the split-bottom wedge.
//  - a particle crossing a face keeps its speed and its angular momentum
//    about the cell axis (it re-enters through the other face, rotated);
//  - a contact across a face gives the same force and torques (rotated) as
//    the same pair placed inside the wedge.
#include "demcore/geometry/SplitBottomWedge.hpp"
#include "testSupport.hpp"
#include <gtest/gtest.h>
#include <cmath>
#include <memory>

using namespace demcore;

namespace
{
const double alpha = 30.0*M_PI/180.0;

ContactLaw frictionalLaw() { return test::makeWetLaw(0.3, 0.1); }

System makeWedgeSystem(ParticleSet p, double omega = 0.0)
{
    System::Settings s;
    s.gravity = {};
    s.dt = 5e-6;
    s.skin = 0.2e-3;
    s.rotationRate = omega;
    const ContactLaw law = frictionalLaw();
    return System(std::move(p),
                  std::make_shared<SplitBottomWedge>(0.0147, 0.11, 0.085, alpha, omega), law, law, s);
}

Vec3 atAngle(double r, double phi, double z) { return {r*std::cos(phi), r*std::sin(phi), z}; }

double angularMomentumZ(const ParticleSet& p, std::size_t i)
{
    return p.mass[i]*(p.x[i].x*p.v[i].y - p.x[i].y*p.v[i].x);
}
} // namespace

TEST(Wedge, ParticleCrossingAFaceKeepsSpeedAndAngularMomentum)
{
    ParticleSet p;
    p.add(atAngle(0.05, alpha - 0.002, 0.01), 1.1e-3, 2000.0);
    // moving through the face phi = alpha, with a radial part and a spin
    p.v[0] = {-0.08, 0.3, 0.01};
    p.w[0] = {1.0, 2.0, 3.0};
    System sys = makeWedgeSystem(p);
    sys.initialise();
    const double speed0 = norm(p.v[0]), spin0 = norm(p.w[0]);
    const double L0 = angularMomentumZ(sys.particles(), 0);
    const double wz0 = p.w[0].z, z0 = p.v[0].z;
    bool crossed = false;
    for (int s = 0; s < 400; ++s)
    {
        sys.step();
        const Vec3& x = sys.particles().x[0];
        double phi = std::atan2(x.y, x.x);
        EXPECT_GE(phi, -0.01);
        EXPECT_LT(phi, alpha + 0.01);
        if (phi < 0.5*alpha) crossed = true;
    }
    ASSERT_TRUE(crossed) << "the particle should have re-entered through phi = 0";
    const ParticleSet& q = sys.particles();
    EXPECT_NEAR(norm(q.v[0]), speed0, 1e-12*speed0);
    EXPECT_NEAR(norm(q.w[0]), spin0, 1e-12*spin0);
    EXPECT_NEAR(angularMomentumZ(q, 0), L0, 1e-12*std::fabs(L0));
    EXPECT_NEAR(q.w[0].z, wz0, 1e-12);
    EXPECT_NEAR(q.v[0].z, z0, 1e-12);
}

TEST(Wedge, ContactAcrossAFaceEqualsTheSamePairInside)
{
    // pair A straddles the face phi = 0: particle 0 just above phi = 0,
    // particle 1 just below phi = alpha (its image sits below phi = 0);
    // pair B is the same configuration rotated by alpha/2, inside.
    const double r = 0.06, z = 0.02, R = 1.1e-3;
    const double dphi = (2.0*R - 1e-4)/r;  // overlapping by about 0.1 mm
    auto build = [&](double phi0, double phi1)
    {
        ParticleSet p;
        p.add(atAngle(r, phi0, z), R, 2000.0);
        p.add(atAngle(r + 1e-4, phi1, z + 1e-4), R, 2000.0);
        p.v[0] = {0.01, -0.02, 0.003};
        p.v[1] = {-0.015, 0.01, 0.0};
        p.w[0] = {5.0, -3.0, 2.0};
        p.w[1] = {-1.0, 4.0, 6.0};
        return p;
    };
    const double a0 = 0.5*dphi;
    ParticleSet pa = build(a0, alpha - 0.5*dphi);
    // B: rotate A's state by alpha/2 (particle 1 taken through the face)
    const Image rotB = Image::rotation(0.5*alpha), back = Image::rotation(-alpha);
    ParticleSet pb = pa;
    pb.x[0] = rotB.apply(pa.x[0]);
    pb.v[0] = rotB.rotate(pa.v[0]);
    pb.w[0] = rotB.rotate(pa.w[0]);
    pb.x[1] = rotB.apply(back.apply(pa.x[1]));
    pb.v[1] = rotB.rotate(back.rotate(pa.v[1]));
    pb.w[1] = rotB.rotate(back.rotate(pa.w[1]));
    System A = makeWedgeSystem(pa), B = makeWedgeSystem(pb);
    A.initialise();
    B.initialise();
    for (int s = 0; s < 50; ++s) { A.step(); B.step(); }
    ASSERT_GT(A.contacts(), 0u);
    EXPECT_EQ(A.contacts(), B.contacts());
    // forces: A's rotated by alpha/2 equal B's (particle 1 also by -alpha)
    for (int i = 0; i < 2; ++i)
    {
        const Image m = i == 0 ? rotB : Image::rotation(-0.5*alpha);
        const Vec3 fa = m.rotate(A.particles().f[i]), ta = m.rotate(A.particles().t[i]);
        const Vec3 fb = B.particles().f[i], tb = B.particles().t[i];
        const double scale = norm(fb) + 1e-30, tscale = norm(tb) + 1e-30;
        EXPECT_GT(norm(fb), 0.0);
        for (int a = 0; a < 3; ++a)
        {
            EXPECT_NEAR(fa[a], fb[a], 1e-8*scale) << "particle " << i << " axis " << a;
            EXPECT_NEAR(ta[a], tb[a], 1e-8*tscale) << "particle " << i << " axis " << a;
        }
    }
}
