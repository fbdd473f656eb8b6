// OpenMP: a dense frictional wet bed in the periodic wedge and in a box gives
// the same state bit for bit with 1 and 2 threads (pair forces are gathered
// per particle in a fixed order; the neighbour list is built in order).
#include "demcore/geometry/PeriodicBox.hpp"
#include "demcore/geometry/SplitBottomWedge.hpp"
#include "testSupport.hpp"
#include <gtest/gtest.h>
#include <cmath>
#include <memory>
#include <random>
#include <omp.h>

using namespace demcore;

namespace
{
ParticleSet wedgeBed(std::size_t n)
{
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    ParticleSet p;
    const double a = 2.95e-3, alpha = M_PI/6.0;
    for (double z = a/2; p.size() < n; z += a)
        for (double r = 0.0147 + a/2; r < 0.04 - a/2; r += a)
            for (double phi = 0.5*a/r; phi < alpha - 0.5*a/r; phi += a/r)
                if (p.size() < n)
                {
                    p.add({r*std::cos(phi), r*std::sin(phi), z}, 0.5e-3*(1.467 + 1.4*u(rng)), 2000.0,
                          z < a ? (r > 0.03 ? FixedMoving : FixedAtRest) : Free);
                    p.v.back() = {0.05*(u(rng) - 0.5), 0.05*(u(rng) - 0.5), -0.1*u(rng)};
                }
    return p;
}

ContactLaw wetLaw() { return test::makeWetLaw(0.3, 0.2); }

ParticleSet runWedge(int threads, std::size_t particles = 600)
{
    System::Settings s;
    s.dt = 7e-6;
    s.skin = 0.2e-3;
    s.threads = threads;
    s.rotationRate = 2.0*M_PI;
    System sys(wedgeBed(particles), std::make_shared<SplitBottomWedge>(0.0147, 0.04, 0.03, M_PI/6.0, 2.0*M_PI),
               wetLaw(), wetLaw(), s);
    sys.initialise();
    for (int k = 0; k < 1500; ++k) sys.step();
    EXPECT_GT(sys.contacts(), 20u);
    EXPECT_GT(sys.neighbours().builds(), 3u);
    return sys.particles();
}
void expectSameState(const ParticleSet& a, const ParticleSet& b)
{
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
        for (int d = 0; d < 3; ++d)
        {
            ASSERT_EQ(a.x[i][d], b.x[i][d]) << i;
            ASSERT_EQ(a.v[i][d], b.v[i][d]) << i;
            ASSERT_EQ(a.w[i][d], b.w[i][d]) << i;
        }
}
} // namespace

TEST(Threads, WedgeRunIsIdenticalForOneAndTwoThreads)
{
    const ParticleSet a = runWedge(1), b = runWedge(2);
    expectSameState(a, b);
}

TEST(Threads, ThreeAndFourThreadsGiveTheOneThreadState)
{
    // 1,800 particles: 8 blocks of 256, so 3 and 4 ranges of 2-3 blocks;
    // a range's j sides then come from several earlier ranges (the wedge's
    // periodic faces join the first particles with the last ones), each
    // added in order once the one before has added its own
    const ParticleSet a = runWedge(1, 1800);
    expectSameState(a, runWedge(3, 1800));
    expectSameState(a, runWedge(4, 1800));
}

TEST(Threads, ASmallerTeamThanAskedForRunsEveryRangeAndGivesTheSameState)
{
    // OpenMP may give a parallel region fewer threads than asked for (here:
    // regions nested in an active one get a team of one). The engine then
    // runs each thread's range in turn; the state must equal the 1-thread run.
    const ParticleSet a = runWedge(1);
    ParticleSet b;
    int nestedTeam = 0;
    omp_set_max_active_levels(1);
    #pragma omp parallel num_threads(2)
    {
        #pragma omp single
        {
            #pragma omp parallel num_threads(3)
            {
                #pragma omp master
                nestedTeam = omp_get_num_threads();
            }
            b = runWedge(3);
        }
    }
    ASSERT_EQ(nestedTeam, 1);
    expectSameState(a, b);
}

