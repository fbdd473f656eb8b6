// The SIMD pair kernel (evaluatePairs) against a plain per-pair evaluation
// written out here: j through its image with Image::apply/rotate, the
// kinematics by the formulas of ContactKinematics.hpp, the scalar pipeline
// ContactLaw::evaluate, the out-of-reach and bridge-less cases cleared.
// Random pairs (touching, bridged apart, out of reach) across rotating and
// translating images, an odd count (the vector loop's remainder included);
// also with rolling and torsion resistance (the kernel's branchy instance).
#include "demcore/geometry/Image.hpp"
#include "demcore/sim/PairKernel.hpp"
#include "testSupport.hpp"
#include <gtest/gtest.h>
#include <random>

using namespace demcore;

namespace
{
struct Case
{
    std::vector<Image> images;
    ParticleSet p;
    PairTable pairs;
};

Case randomCase(bool rotating, bool rolling, std::size_t nPairs, std::uint64_t seed)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Case c;
    c.images.push_back(Image{});
    if (rotating)
    {
        c.images.push_back(Image::rotation(M_PI/6.0));
        c.images.push_back(Image::rotation(-M_PI/6.0));
    }
    else
    {
        c.images.push_back(Image::translation({0.02, 0.0, 0.0}));
        c.images.push_back(Image::translation({0.0, -0.02, 0.0}));
    }
    std::vector<PairTable::Pair> list;
    for (std::size_t k = 0; k < nPairs; ++k)
    {
        const double Ri = 0.5e-3*(1.47 + 1.4*u(rng)), Rj = 0.5e-3*(1.47 + 1.4*u(rng));
        const Vec3 xi{0.03 + 0.01*u(rng), 0.01*u(rng), 0.01*u(rng)};
        const int m = int(k % 3);
        // j's image at a random direction and gap in [-0.1, 0.8] mm
        Vec3 dir{u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5};
        dir *= 1.0/norm(dir);
        const double gap = -0.1e-3 + 0.9e-3*u(rng);
        const Vec3 xjImage = xi + (Ri + Rj + gap)*dir;
        // the stored position: back through the image
        const Image& im = c.images[m];
        const Vec3 xj = im.rotateBack(xjImage - im.t);
        const std::size_t i = c.p.size();
        c.p.add(xi, Ri, 2000.0);
        c.p.add(xj, Rj, 2000.0);
        for (std::size_t a : {i, i + 1})
        {
            c.p.v[a] = {0.1*(u(rng) - 0.5), 0.1*(u(rng) - 0.5), 0.1*(u(rng) - 0.5)};
            c.p.w[a] = {50.0*(u(rng) - 0.5), 50.0*(u(rng) - 0.5), 50.0*(u(rng) - 0.5)};
        }
        PairTable::Pair q{std::int32_t(i), std::int32_t(i + 1), m, ContactHistory{}};
        q.h.slide = {1e-5*(u(rng) - 0.5), 1e-5*(u(rng) - 0.5), 1e-5*(u(rng) - 0.5)};
        if (rolling) // (a law without rolling and torsion never sets those springs)
        {
            q.h.roll = {1e-5*(u(rng) - 0.5), 1e-5*(u(rng) - 0.5), 1e-5*(u(rng) - 0.5)};
            q.h.twist = 1e-5*(u(rng) - 0.5);
        }
        q.h.bridge = u(rng) < 0.5 ? 1 : 0;
        list.push_back(q);
    }
    c.pairs.assign(list);
    return c;
}

void expectNear(const Vec3& a, const Vec3& b, double scale, const char* what, std::size_t k)
{
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(a[d], b[d], 1e-12*scale) << what << " of pair " << k;
}

ContactLaw rollingLaw(bool bridge)
{
    ContactLaw::Parts parts;
    parts.normal = NormalSpringDashpot(120.0, 0.5e-3);
    parts.tangential = TangentialCundallStrack(120.0, 0.5e-3, 0.3);
    parts.rolling = RollingResistance(60.0, 0.2e-3, 0.1);
    parts.torsion = TorsionResistance(30.0, 0.1e-3, 0.05);
    if (bridge) parts.bridge = WillettBridge(0.2, 20.0*M_PI/180.0, 75e-12);
    return ContactLaw(parts);
}

template<bool Bridge, bool Rotating, bool RollTorsion = false>
void compareKernel(std::uint64_t seed)
{
    const ContactLaw law = RollTorsion ? rollingLaw(Bridge)
                         : Bridge ? test::makeWetLaw(0.3, 0.2) : test::makeLaw(120.0, 0.5e-3, 0.3, 120.0, 0.5e-3);
    Case c = randomCase(Rotating, RollTorsion, 1003, seed);
    const PairTable before = c.pairs;
    PairRecords rec;
    rec.reset(c.pairs.size());
    const ImageTable table(c.images);
    ASSERT_EQ(table.rotating, Rotating);
    const double dt = 7e-6;
    evaluatePairs<true, RollTorsion, Bridge, Rotating>(law, PairKernelInput{c.p.x.data(), c.p.v.data(), c.p.w.data(),
                                                 c.p.radius.data(), dt}, table, c.pairs, rec, 0, c.pairs.size());
    std::size_t touching = 0, bridgedApart = 0, cleared = 0;
    for (std::size_t k = 0; k < before.size(); ++k)
    {
        const PairTable::Pair q = before.getPair(k);
        const Image& im = c.images[q.image];
        const Vec3 xj = im.apply(c.p.x[q.j]), vj = im.rotate(c.p.v[q.j]), wj = im.rotate(c.p.w[q.j]);
        const double Ri = c.p.radius[q.i], Rj = c.p.radius[q.j];
        const Vec3 d = c.p.x[q.i] - xj;
        const double dist = norm(d);
        ContactKinematics ck;
        ck.n = (1.0/dist)*d;
        ck.overlap = Ri + Rj - dist;
        ck.leverI = Ri - 0.5*ck.overlap;
        ck.leverJ = Rj - 0.5*ck.overlap;
        ck.vRel = c.p.v[q.i] - vj - cross(ck.leverI*c.p.w[q.i] + ck.leverJ*wj, ck.n);
        ck.vn = dot(ck.vRel, ck.n);
        ck.vt = ck.vRel - ck.vn*ck.n;
        ck.dt = dt;
        ck.rBridge = 2.0*Ri*Rj/(Ri + Rj);
        ck.omegaRel = c.p.w[q.i] - wj;
        ck.rRoll = Ri*Rj/(Ri + Rj);
        ContactHistory h = q.h;
        ContactForce f;
        const bool acts = dist < Ri + Rj + law.interactionRange() && (!Bridge || q.h.bridge || ck.overlap >= 0.0);
        if (acts) f = law.evaluate(ck, h);
        else h = ContactHistory{};
        touching += ck.overlap > 0.0;
        bridgedApart += acts && ck.overlap < 0.0;
        cleared += !acts;
        const double fScale = 120.0*1e-3, tScale = fScale*2e-3;
        expectNear(rec.force(k), f.force, fScale, "force", k);
        expectNear(rec.torqueI(k), f.torqueI, tScale, "torque on i", k);
        // j's side in j's frame: -R^T f and R^T t_j
        expectNear(rec.forceOnJ(k), -1.0*im.rotateBack(f.force), fScale, "force on j", k);
        expectNear(rec.torqueOnJ(k), im.rotateBack(f.torqueJ), tScale, "torque on j", k);
        EXPECT_EQ(rec.flags[k], (f.interacting ? 1 : 0) | (f.bridge ? 2 : 0)) << k;
        expectNear(c.pairs.history(k).slide, h.slide, 1e-5, "spring", k);
        expectNear(c.pairs.history(k).roll, h.roll, 1e-5, "rolling spring", k);
        EXPECT_NEAR(c.pairs.twist[k], h.twist, 1e-17) << k;
        EXPECT_EQ(c.pairs.bridge[k], h.bridge) << k;
    }
    // every kind of pair occurred
    EXPECT_GT(touching, 50u);
    EXPECT_GT(cleared, 50u);
    if (Bridge) { EXPECT_GT(bridgedApart, 50u); }
}
} // namespace

TEST(PairKernel, DryTranslatedImagesEqualThePlainEvaluation) { compareKernel<false, false>(1); }
TEST(PairKernel, DryRotatedImagesEqualThePlainEvaluation) { compareKernel<false, true>(2); }
TEST(PairKernel, WetTranslatedImagesEqualThePlainEvaluation) { compareKernel<true, false>(3); }
TEST(PairKernel, WetRotatedImagesEqualThePlainEvaluation) { compareKernel<true, true>(4); }
TEST(PairKernel, RollingAndTorsionEqualThePlainEvaluation) { compareKernel<true, true, true>(5); }
