// The cell/Verlet neighbour search equals a brute-force search over all
// pairs and all periodic images, on random dense packings in a periodic box
// and in the periodic wedge, for 1 and 2 threads.
#include "demcore/geometry/PeriodicBox.hpp"
#include "demcore/geometry/SplitBottomWedge.hpp"
#include "demcore/neighbours/NeighbourList.hpp"
#include <gtest/gtest.h>
#include <cmath>
#include <random>
#include <set>
#include <tuple>

using namespace demcore;

namespace
{
using Triplet = std::tuple<int, int, int>;

std::set<Triplet> bruteForce(const ParticleSet& p, const Domain& d, double extra)
{
    std::set<Triplet> s;
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = i + 1; j < p.size(); ++j)
        {
            if (p.kind[i] != Free && p.kind[j] != Free) continue;
            for (std::size_t m = 0; m < d.images().size(); ++m)
            {
                const double rc = p.radius[i] + p.radius[j] + extra;
                if (norm2(p.x[i] - d.images()[m].apply(p.x[j])) < rc*rc)
                    s.insert({int(i), int(j), int(m)});
            }
        }
    return s;
}

std::set<Triplet> listed(const NeighbourList& l)
{
    std::set<Triplet> s;
    for (std::size_t k = 0; k < l.pairs().size(); ++k)
        s.insert({int(l.pairs().i[k]), int(l.pairs().j[k]), int(l.pairs().image[k])});
    return s;
}

void compare(const ParticleSet& p, const Domain& d, double extra)
{
    const auto brute = bruteForce(p, d, extra);
    ASSERT_GT(brute.size(), 3*p.size()); // dense: several neighbours each
    std::size_t across = 0;
    for (const auto& t : brute) across += std::get<2>(t) != 0;
    EXPECT_GT(across, 20u);              // and many across periodic faces
    NeighbourList l1, l2;
    l1.build(p, d, extra, 1);
    l2.build(p, d, extra, 2);
    EXPECT_EQ(listed(l1), brute);
    ASSERT_EQ(l1.pairs().size(), l2.pairs().size());
    for (std::size_t k = 0; k < l1.pairs().size(); ++k)
    {
        EXPECT_EQ(l1.pairs().i[k], l2.pairs().i[k]);
        EXPECT_EQ(l1.pairs().j[k], l2.pairs().j[k]);
    }
    // every pair listed once (no duplicate through two images)
    EXPECT_EQ(listed(l1).size(), l1.pairs().size());
}
} // namespace

TEST(Neighbours, PeriodicBoxEqualsBruteForce)
{
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const Vec3 L{0.02, 0.015, 0.012};
    PeriodicBox box(L, false);
    ParticleSet p;
    for (int k = 0; k < 1500; ++k)
        p.add({L.x*u(rng), L.y*u(rng), L.z*u(rng)}, 0.5e-3*(1.467 + 1.467*u(rng)), 2000.0);
    compare(p, box, 0.5e-3);
}

TEST(Neighbours, BoxWithBottomWallAndFixedParticles)
{
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const Vec3 L{0.015, 0.015, 1.0};
    PeriodicBox box(L, true);
    ParticleSet p;
    for (int k = 0; k < 1200; ++k)
        p.add({L.x*u(rng), L.y*u(rng), 0.012*u(rng)}, 0.5e-3*(1.467 + 1.467*u(rng)), 2000.0,
              k % 5 == 0 ? FixedAtRest : Free);
    compare(p, box, 0.3e-3);
    NeighbourList l;
    l.build(p, box, 0.3e-3, 2);
    std::size_t nearWall = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
        nearWall += p.kind[i] == Free && p.x[i].z - p.radius[i] < 0.3e-3;
    EXPECT_EQ(l.wallPairs().size(), nearWall);
}

TEST(Neighbours, PeriodicWedgeEqualsBruteForce)
{
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double alpha = 30.0*M_PI/180.0;
    SplitBottomWedge wedge(0.0147, 0.045, 0.03, alpha, 0.0);
    ParticleSet p;
    while (p.size() < 2000)
    {
        const double r = std::sqrt(0.0147*0.0147 + u(rng)*(0.045*0.045 - 0.0147*0.0147));
        const double phi = alpha*u(rng);
        p.add({r*std::cos(phi), r*std::sin(phi), 0.01*u(rng)}, 0.5e-3*(1.467 + 1.467*u(rng)), 2000.0);
    }
    compare(p, wedge, 0.5e-3);
}

// Beyond the skin a pair is listed only while its history holds a bridge
// (up to the bridged range): two spheres of radius 1 mm, gap 0.3 mm, skin
// 0.1 mm, bridged range 0.5 mm.
TEST(Neighbours, PairBeyondTheSkinIsListedOnlyWithABridge)
{
    PeriodicBox box({0.02, 0.02, 0.02}, false);
    ParticleSet p;
    p.add({0.010, 0.010, 0.010}, 1e-3, 2000.0);
    p.add({0.0123, 0.010, 0.010}, 1e-3, 2000.0); // gap 0.3 mm
    NeighbourList l;
    l.build(p, box, 0.1e-3, 1, 0.5e-3);
    EXPECT_EQ(l.pairs().size(), 0u); // no bridge: beyond the skin, not listed
    NeighbourList::Pair q{0, 1, 0, ContactHistory{}};
    q.h.bridge = 1;
    l.restore({q}, {}, p.size());
    l.build(p, box, 0.1e-3, 1, 0.5e-3);
    ASSERT_EQ(l.pairs().size(), 1u); // bridged: kept, with its history
    EXPECT_EQ(l.pairs().bridge[0], 1);
    p.x[1].x = 0.0126; // gap 0.6 mm: beyond the bridged range
    l.build(p, box, 0.1e-3, 1, 0.5e-3);
    EXPECT_EQ(l.pairs().size(), 0u);
    p.x[1].x = 0.01205; // gap 0.05 mm: within the skin, listed without a bridge
    l.build(p, box, 0.1e-3, 1, 0.5e-3);
    ASSERT_EQ(l.pairs().size(), 1u);
    EXPECT_EQ(l.pairs().bridge[0], 0);
}
