// The column-collapse slab (geometry.type = "collapse", issue 14): periodic
// in y only, its walls (back wall, end wall, floor, the gate while the
// column settles), the rough bed of fixed spheres, the configuration keys'
// errors, and a small collapse: filled behind the gate, the gate gone in
// the run, the material spreading beyond L0.
#include "demcore/core/Error.hpp"
#include "demcore/geometry/CollapseSlab.hpp"
#include "demcore/Run.hpp"
#include "demcore/io/Config.hpp"
#include "demcore/sim/Preparation.hpp"
#include "demcore/sim/Setup.hpp"
#include "../testSupport.hpp"
#include <gtest/gtest.h>
#include <cmath>
#include <filesystem>
#include <sstream>

using namespace demcore;
using demcore::test::configError;

namespace
{
const char* smallCollapse =
    "[geometry]\ntype = \"collapse\"\ncolumnLength = 0.015\nslabLength = 0.06\n"
    "slabDepth = 0.01\nfillHeight = 0.014\n"
    "[preparation]\nsettleMaxTime = 0.5\nsettleEnergyRatio = 1e-3\n"
    "[run]\nduration = 0.25\nsnapshotInterval = 0.05\nthreads = 1\n";

void quiet(const std::string&) {}
} // namespace

TEST(CollapseSlab, PeriodicInYOnly)
{
    const CollapseSlab s(0.5, 0.01, 0.08, false);
    ASSERT_EQ(s.images().size(), 3u);
    Vec3 x{0.3, 0.0125, 0.02};
    const Image m = s.wrap(x);
    EXPECT_NEAR(x.y, 0.0025, 1e-15);
    EXPECT_DOUBLE_EQ(m.t.y, -0.01);
    EXPECT_DOUBLE_EQ(x.x, 0.3); // x and z are never wrapped: walls there
    Vec3 below{0.1, -0.002, 0.01};
    s.wrap(below);
    EXPECT_NEAR(below.y, 0.008, 1e-15);
    std::vector<int> ghosts;
    s.ghostImages({0.1, 0.001, 0.01}, 0.003, ghosts);
    ASSERT_EQ(ghosts.size(), 1u);
    // the ghost of a point near y = 0 is its copy beyond y = W
    EXPECT_NEAR(s.images()[std::size_t(ghosts[0])].apply({0.1, 0.001, 0.01}).y, 0.011, 1e-15);
    ghosts.clear();
    s.ghostImages({0.1, 0.005, 0.01}, 0.003, ghosts);
    EXPECT_TRUE(ghosts.empty());
    EXPECT_THROW(s.checkRange(0.006), SetupError);
    EXPECT_NO_THROW(s.checkRange(0.0049));
}

TEST(CollapseSlab, TheGateStandsOnlyWhileTheColumnSettles)
{
    const CollapseSlab closed(0.5, 0.01, 0.08, true), open(0.5, 0.01, 0.08, false);
    ASSERT_EQ(closed.walls().size(), 4u);
    ASSERT_EQ(open.walls().size(), 3u);
    Vec3 n;
    // back wall x = 0 (normal +x), end wall x = 0.5 (normal -x), gate x = L0
    EXPECT_DOUBLE_EQ(open.walls()[1].distance({0.003, 0.0, 0.01}, n), 0.003);
    EXPECT_DOUBLE_EQ(n.x, 1.0);
    EXPECT_NEAR(open.walls()[2].distance({0.497, 0.0, 0.01}, n), 0.003, 1e-15);
    EXPECT_DOUBLE_EQ(n.x, -1.0);
    EXPECT_EQ(closed.walls()[3].name(), "gate");
    EXPECT_NEAR(closed.walls()[3].distance({0.077, 0.0, 0.01}, n), 0.003, 1e-15);
    EXPECT_DOUBLE_EQ(n.x, -1.0);
    // the preparation's domain has the gate, the run's not
    const Parameters p = parseConfig(smallCollapse, "small.toml");
    EXPECT_EQ(makeDomain(p, true)->walls().size(), 4u);
    EXPECT_EQ(makeDomain(p, false)->walls().size(), 3u);
    // insertion only behind the gate
    EXPECT_TRUE(closed.insideWithMargin({0.07, 0.005, 0.01}, 0.001));
    EXPECT_FALSE(closed.insideWithMargin({0.0795, 0.005, 0.01}, 0.001));
    EXPECT_TRUE(open.insideWithMargin({0.0795, 0.005, 0.01}, 0.001));
    EXPECT_DOUBLE_EQ(closed.volume(0.04), 0.08*0.01*0.04);
}

TEST(CollapseSlab, RoughBedCoversHalfTheFloorWithoutOverlaps)
{
    const double L = 0.2, W = 0.01, dmin = 1.4667e-3, dmax = 2.9333e-3;
    const CollapseSlab s(L, W, 0.05, false);
    const auto bed = s.roughBed(dmin, dmax, 0.5, 7);
    ASSERT_GT(bed.size(), 100u);
    double area = 0.0;
    for (std::size_t i = 0; i < bed.size(); ++i)
    {
        const auto& b = bed[i];
        EXPECT_GE(2.0*b.radius, dmin*(1 - 1e-12));
        EXPECT_LE(2.0*b.radius, dmax*(1 + 1e-12));
        EXPECT_DOUBLE_EQ(b.x.z, b.radius);       // resting on the floor
        EXPECT_GE(b.x.x, b.radius);              // off the back and end walls
        EXPECT_LE(b.x.x, L - b.radius);
        EXPECT_GE(b.x.y, 0.0);
        EXPECT_LT(b.x.y, W);
        area += M_PI*b.radius*b.radius;
        for (std::size_t j = 0; j < i; ++j)
        {
            double dy = b.x.y - bed[j].x.y;
            dy -= W*std::round(dy/W);            // the periodic copy counts
            const double dx = b.x.x - bed[j].x.x, sum = b.radius + bed[j].radius;
            EXPECT_GE(dx*dx + dy*dy, sum*sum*(1 - 1e-12)) << "spheres " << i << " and " << j;
        }
    }
    // the placement stops at the first sphere that reaches 0.5 of L W
    const double last = M_PI*bed.back().radius*bed.back().radius;
    EXPECT_GE(area/(L*W), 0.5);
    EXPECT_LT((area - last)/(L*W), 0.5);
    // the same seed, the same bed; another seed, another
    EXPECT_DOUBLE_EQ(s.roughBed(dmin, dmax, 0.5, 7)[10].x.x, bed[10].x.x);
    EXPECT_NE(s.roughBed(dmin, dmax, 0.5, 8)[10].x.x, bed[10].x.x);
}

TEST(CollapseSlab, BadKeysAreNamedWithValueAndLimit)
{
    const std::string base = "[geometry]\ntype = \"collapse\"\n";
    std::string e = configError(base + "columnLength = 0.5\nslabLength = 0.4\n");
    EXPECT_NE(e.find("bad.toml"), std::string::npos) << e;
    EXPECT_NE(e.find("geometry.slabLength"), std::string::npos) << e;
    EXPECT_NE(e.find("0.4"), std::string::npos) << e;
    EXPECT_NE(e.find("must exceed geometry.columnLength + 4 d_max"), std::string::npos) << e;
    e = configError(base + "slabDepth = 0.005\n");
    EXPECT_NE(e.find("geometry.slabDepth"), std::string::npos) << e;
    EXPECT_NE(e.find("must exceed 3 d_max"), std::string::npos) << e;
    e = configError(base + "columnLength = 0.005\n");
    EXPECT_NE(e.find("geometry.columnLength"), std::string::npos) << e;
    e = configError(base + "columnLength = -1\n");
    EXPECT_NE(e.find("geometry.columnLength"), std::string::npos) << e;
    EXPECT_NE(e.find("must be in (0, inf) m"), std::string::npos) << e;
    e = configError("[geometry]\ntype = \"colapse\"\n");
    EXPECT_NE(e.find("one of splitBottom|periodicBox|collapse"), std::string::npos) << e;
    EXPECT_EQ(configError(base), "(accepted)");
}

TEST(CollapseSlab, ColumnFilledBehindTheGateSpreadsOnceItIsGone)
{
    const Parameters p = parseConfig(smallCollapse, "small.toml");
    PreparationReport r;
    const ParticleSet s = preparePacking(p, r, quiet);
    std::size_t bed = 0, column = 0;
    double solid = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i)
    {
        if (s.kind[i] == FixedAtRest)
        {
            ++bed;
            EXPECT_DOUBLE_EQ(s.x[i].z, s.radius[i]); // the bed as placed
            continue;
        }
        ASSERT_EQ(int(s.kind[i]), 0);
        ++column;
        // behind the gate (k = 120 N/m: overlaps of a few um under 14 mm of grains)
        EXPECT_LE(s.x[i].x + s.radius[i], p.columnLength + 1e-4) << "particle " << i;
        EXPECT_GE(s.x[i].x - s.radius[i], -1e-4);
        EXPECT_LE(s.x[i].z + s.radius[i], p.fillHeight + 1e-4);
        solid += 4.0/3.0*M_PI*std::pow(s.radius[i], 3);
    }
    EXPECT_EQ(r.fixedAtRest, bed);
    EXPECT_GT(bed, 30u);
    // the column above the bed is a random packing: about 0.5 .. 0.64 of the
    // volume L0 W (H0 - about one bed diameter)
    const double phi = solid/(p.columnLength*p.slabDepth*(p.fillHeight - p.meanDiameter));
    EXPECT_GT(phi, 0.45);
    EXPECT_LT(phi, 0.66);
    EXPECT_GT(column, 40u);

    // without the gate the column falls: after 0.2 s grains lie beyond
    // L0 + 2 d (free fall over one d takes 0.02 s), none left the slab
    // through its walls at x = 0 and x = slabLength or through the floor
    {
        System sys = makeSystem(s, p, false);
        sys.initialise();
        const auto steps = std::int64_t(0.2/sys.settings().dt);
        for (std::int64_t k = 0; k < steps; ++k) sys.step();
        double front = 0.0;
        for (std::size_t i = 0; i < sys.particles().size(); ++i)
        {
            if (sys.particles().kind[i] != Free) continue;
            const Vec3& x = sys.particles().x[i];
            front = std::max(front, x.x);
            EXPECT_GT(x.x, 0.0);
            EXPECT_LT(x.x, p.slabLength);
            EXPECT_GT(x.z, 0.0); // (upwards a grain may bounce: e is about 0.9)
        }
        EXPECT_GT(front, p.columnLength + 2.0*p.meanDiameter);
    }
    // the same through the program's run (snapshots of the three walls)
    std::ostringstream log;
    const RunSummary sum = test::runQuietly(p, std::string(DEMCORE_TEST_TMP) + "/collapseRun", log);
    ASSERT_TRUE(sum.completed);
    EXPECT_EQ(sum.particles, s.size());
    EXPECT_NE(log.str().find("gate removed"), std::string::npos) << log.str();
}
