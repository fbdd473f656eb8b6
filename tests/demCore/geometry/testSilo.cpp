// The slot silo (geometry.type = "silo", issue 14): the slotted floor's
// contacts (the sheet and the slot's two edges, by hand), the closed outlet
// of the filling, the rough floor without spheres over the slot, the
// parking of discharged particles, the volume and bounds, the keys' errors,
// and a small silo that empties through its slot in the program's run.
#include "demcore/core/Error.hpp"
#include "demcore/geometry/SlotSilo.hpp"
#include "demcore/Run.hpp"
#include "demcore/io/Config.hpp"
#include "demcore/io/Hdf5.hpp"
#include "demcore/sim/Preparation.hpp"
#include "demcore/sim/Setup.hpp"
#include "../testSupport.hpp"
#include <gtest/gtest.h>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <utility>
#include <vector>

using namespace demcore;
using demcore::test::configError;
using demcore::test::mentionsAll;

namespace
{
// W_s = 30 mm, D = 10 mm (edges at x = 10 and 20 mm), fill 20 mm
const char* smallSilo =
    "[geometry]\ntype = \"silo\"\nsiloWidth = 0.03\noutletWidth = 0.01\n"
    "slabDepth = 0.01\nfillHeight = 0.02\n"
    "[preparation]\nsettleMaxTime = 0.5\nsettleEnergyRatio = 1e-3\n"
    "[run]\nduration = 0.4\nsnapshotInterval = 0.1\nthreads = 1\n";

const double dmax = 2.9333e-3;

void quiet(const std::string&) {}
} // namespace

TEST(SlotSilo, SlottedFloorTouchesTheSheetAndTheSlotEdges)
{
    // W_s = 60 mm, D = 14 mm: the slot 23 mm < x < 37 mm
    const SlotSilo s(0.06, 0.01, 0.014, true, 0.0066, dmax);
    ASSERT_EQ(s.walls().size(), 3u);
    const Wall& floor = s.walls()[0];
    EXPECT_EQ(floor.name(), "slotFloor");
    Vec3 n;
    // over the sheet: the plane's distance and normal, either side
    EXPECT_NEAR(floor.distance({0.010, 0.004, 0.001}, n), 0.001, 1e-15);
    EXPECT_DOUBLE_EQ(n.z, 1.0);
    EXPECT_NEAR(floor.distance({0.045, 0.004, -0.002}, n), 0.002, 1e-15);
    EXPECT_DOUBLE_EQ(n.z, -1.0);
    // exactly above an edge: the plane's (continuous)
    EXPECT_NEAR(floor.distance({0.023, 0.0, 0.0015}, n), 0.0015, 1e-15);
    EXPECT_NEAR(n.z, 1.0, 1e-15);
    // over the slot, 2 mm right of the left edge, 1 mm up: from the edge
    // line (x = 23 mm, z = 0): sqrt(2^2 + 1^2) mm, normal (2, 0, 1)/sqrt(5)
    EXPECT_NEAR(floor.distance({0.025, 0.007, 0.001}, n), std::sqrt(5.0)*1e-3, 1e-15);
    EXPECT_NEAR(n.x, 2.0/std::sqrt(5.0), 1e-12);
    EXPECT_NEAR(n.y, 0.0, 1e-15);
    EXPECT_NEAR(n.z, 1.0/std::sqrt(5.0), 1e-12);
    // 1 mm left of the right edge (x = 37 mm), 0.5 mm below: (-1, 0, -0.5)/1.118
    EXPECT_NEAR(floor.distance({0.036, 0.002, -0.0005}, n), std::sqrt(1.25)*1e-3, 1e-15);
    EXPECT_NEAR(n.x, -1.0/std::sqrt(1.25), 1e-12);
    EXPECT_NEAR(n.z, -0.5/std::sqrt(1.25), 1e-12);
    // at the slot's middle, the floor is half the slot away
    EXPECT_NEAR(floor.distance({0.030, 0.002, 0.0}, n), 0.007, 1e-15);
    EXPECT_NEAR(std::fabs(n.x), 1.0, 1e-15);
    // side walls x = 0 and x = W_s
    EXPECT_NEAR(s.walls()[1].distance({0.003, 0.0, 0.01}, n), 0.003, 1e-15);
    EXPECT_DOUBLE_EQ(n.x, 1.0);
    EXPECT_NEAR(s.walls()[2].distance({0.057, 0.0, 0.01}, n), 0.003, 1e-15);
    EXPECT_DOUBLE_EQ(n.x, -1.0);
    // the closed silo (the filling) has the whole plane z = 0
    const SlotSilo closed(0.06, 0.01, 0.014, false, 0.0066, dmax);
    EXPECT_EQ(closed.walls()[0].type(), Wall::BottomPlane);
    EXPECT_NEAR(closed.walls()[0].distance({0.030, 0.0, 0.001}, n), 0.001, 1e-15);
    EXPECT_DOUBLE_EQ(n.z, 1.0);
    const Parameters p = parseConfig(smallSilo, "small.toml");
    EXPECT_EQ(makeDomain(p, true)->walls()[0].type(), Wall::BottomPlane);
    EXPECT_EQ(makeDomain(p, false)->walls()[0].type(), Wall::SlotFloor);
    EXPECT_NE(makeDomain(p, false)->describe().find("outlet 0.01 m at x = 0.015 m open"), std::string::npos)
        << makeDomain(p, false)->describe();
}

TEST(SlotSilo, EdgeContactForceByHand)
{
    // one free sphere (r = 1 mm) at rest over the slot, 0.5 mm right of the
    // left edge (x = 10 mm) and 0.5 mm up, no gravity: the linear spring
    // k delta along the edge's normal, k = 120 N/m, delta = r - 0.5 sqrt(2) mm
    Parameters p = parseConfig(std::string(smallSilo) + "[physics]\ngravity = 0\n", "small.toml");
    ParticleSet s;
    s.add({0.0105, 0.005, 0.0005}, 0.001, p.density);
    System sys = makeSystem(s, p, false);
    sys.initialise();
    const double delta = 1e-3 - std::sqrt(0.5)*1e-3;
    const Vec3 f = sys.particles().f[0];
    EXPECT_NEAR(f.x, p.normalStiffness*delta*std::sqrt(0.5), 1e-12);
    EXPECT_NEAR(f.y, 0.0, 1e-15);
    EXPECT_NEAR(f.z, p.normalStiffness*delta*std::sqrt(0.5), 1e-12);
    EXPECT_EQ(sys.contacts(), 1u);
    // the same sphere over the closed floor: the plane's k (r - z) along z
    System still = makeSystem(s, p, true);
    still.initialise();
    EXPECT_NEAR(still.particles().f[0].x, 0.0, 1e-15);
    EXPECT_NEAR(still.particles().f[0].z, p.normalStiffness*0.5e-3, 1e-12);
}

TEST(SlotSilo, VolumeBoundsAndInsertion)
{
    const SlotSilo s(0.06, 0.01, 0.014, false, 0.0066, dmax);
    EXPECT_DOUBLE_EQ(s.volume(0.08), 0.06*0.01*0.08);
    Vec3 lo, hi;
    s.bounds(0.08, lo, hi);
    EXPECT_DOUBLE_EQ(lo.x, 0.0);
    EXPECT_DOUBLE_EQ(hi.x, 0.06);
    EXPECT_DOUBLE_EQ(hi.y, 0.01);
    EXPECT_DOUBLE_EQ(hi.z, 0.08);
    EXPECT_TRUE(s.insideWithMargin({0.03, 0.005, 0.002}, 0.0015)); // over the (closed) slot
    EXPECT_FALSE(s.insideWithMargin({0.059, 0.005, 0.01}, 0.0015));
    EXPECT_TRUE(s.overOutlet(0.0231));
    EXPECT_FALSE(s.overOutlet(0.0229));
    EXPECT_THROW(s.checkRange(0.006), SetupError);
}

TEST(SlotSilo, RoughFloorLeavesTheSlotFree)
{
    const double dmin = 1.4667e-3;
    const SlotSilo s(0.06, 0.01, 0.014, true, 0.0066, dmax);
    const auto bed = s.roughFloor(dmin, dmax, 0.5, 7);
    const auto all = s.roughBed(dmin, dmax, 0.5, 7);
    std::size_t left = 0, right = 0, dropped = 0;
    for (const auto& b : all)
        dropped += std::fabs(b.x.x - 0.03) < 0.007 + b.radius;
    double area = 0.0;
    for (const auto& b : bed)
    {
        // no sphere reaches over the slot 23 .. 37 mm
        EXPECT_TRUE(b.x.x + b.radius <= 0.023 + 1e-15 || b.x.x - b.radius >= 0.037 - 1e-15) << b.x.x;
        EXPECT_DOUBLE_EQ(b.x.z, b.radius);
        left += b.x.x < 0.03;
        right += b.x.x > 0.03;
        area += M_PI*b.radius*b.radius;
    }
    EXPECT_EQ(bed.size() + dropped, all.size());
    EXPECT_GT(dropped, 5u);
    EXPECT_GT(left, 10u);
    EXPECT_GT(right, 10u);
    // the floor outside the slot (46 mm of 60, less a sphere's reach at
    // each edge) stays about half covered
    EXPECT_GT(area/(0.046*0.01), 0.40);
    EXPECT_LT(area/(0.046*0.01), 0.55);
}

TEST(SlotSilo, DischargedParticlesAreParkedFarBelow)
{
    const double removal = 0.0066;
    const SlotSilo s(0.06, 0.01, 0.014, true, removal, dmax);
    ParticleSet p;
    p.add({0.030, 0.005, -removal - 1e-4}, 0.001, 2000.0); // below the line: parked
    p.add({0.030, 0.002, -removal + 1e-4}, 0.001, 2000.0); // above it: kept
    p.add({0.010, 0.005, 0.02}, 0.001, 2000.0);            // in the silo
    p.add({0.011, 0.003, 0.001}, 0.001, 2000.0, FixedAtRest); // a bed sphere
    p.v[0] = {0.1, 0.0, -1.0};
    EXPECT_EQ(s.parkDischarged(p), 1u);
    EXPECT_EQ(int(p.kind[0]), int(FixedAtRest));
    EXPECT_DOUBLE_EQ(p.invMass[0], 0.0);
    EXPECT_DOUBLE_EQ(p.v[0].z, 0.0);
    // the first site: (a/2, a/2, parkTop) with a = 1.05 d_max, parkTop =
    // -(removal + 5 cm + 10 a)
    const double a = 1.05*dmax;
    EXPECT_NEAR(p.x[0].x, 0.5*a, 1e-15);
    EXPECT_NEAR(p.x[0].y, 0.5*a, 1e-15);
    EXPECT_NEAR(p.x[0].z, -(removal + 0.05 + 10.0*a), 1e-15);
    EXPECT_EQ(int(p.kind[1]), int(Free));
    EXPECT_EQ(int(p.kind[2]), int(Free));
    EXPECT_DOUBLE_EQ(p.x[3].z, 0.001); // the bed stays
    EXPECT_EQ(s.parkDischarged(p), 0u);
    // the next one takes the next site: the sites already taken are counted
    p.x[1].z = -removal - 1e-3;
    EXPECT_EQ(s.parkDischarged(p), 1u);
    EXPECT_NEAR(p.x[1].x, 1.5*a, 1e-15);
    EXPECT_NEAR(p.x[1].z, p.x[0].z, 1e-15);
    // the sites: 19 per row (60 mm / 3.08 mm), 3 rows per layer (10 mm),
    // all a apart, inside the slab's y period, below parkTop
    const std::size_t nx = std::size_t(0.06/a), ny = std::size_t(0.01/a);
    ASSERT_EQ(nx, 19u);
    ASSERT_EQ(ny, 3u);
    EXPECT_NEAR(s.parkingSite(nx).y, 1.5*a, 1e-15);
    EXPECT_NEAR(s.parkingSite(nx*ny).z, s.parkTop() - a, 1e-15);
    for (std::size_t k = 0; k < 200; ++k)
    {
        const Vec3 x = s.parkingSite(k);
        EXPECT_LT(x.y, 0.01);
        EXPECT_LT(x.x, 0.06);
        EXPECT_LE(x.z, s.parkTop());
        for (std::size_t j = 0; j < k; ++j) EXPECT_GE(norm2(x - s.parkingSite(j)), a*a*(1 - 1e-12));
    }
}

TEST(SlotSilo, BadKeysAreNamedWithValueAndLimit)
{
    const std::string base = "[geometry]\ntype = \"silo\"\n";
    // each: the configuration's lines after the type, and what the message names
    const std::vector<std::pair<std::string, std::initializer_list<const char*>>> cases{
        {"outletWidth = 0.06\n",
         {"bad.toml", "geometry.outletWidth", "0.06", "must be <= geometry.siloWidth - 2 d_max"}},
        {"outletWidth = 0.005\n", {"geometry.outletWidth", "0.005", "must be >= 2 d_max = 0.005866"}},
        {"siloWidth = 0.02\noutletWidth = 0.01\n", {"geometry.siloWidth", "0.02", "must exceed 8 d_max"}},
        {"slabDepth = 0.005\n", {"geometry.slabDepth", "must exceed 3 d_max"}},
        {"fillHeight = 0.005\n", {"geometry.fillHeight", "must exceed 3 mean diameters"}},
        {"removalDepth = 0.1\n", {"geometry.removalDepth", "must be in [0.5, 100] mean diameters"}},
        {"outletWidth = -1\n", {"geometry.outletWidth", "must be in (0, inf) m"}},
    };
    for (const auto& [lines, parts] : cases)
    {
        const std::string e = configError(base + lines);
        EXPECT_TRUE(mentionsAll(e, parts)) << lines << " -> " << e;
    }
    const std::string e = configError("[geometry]\ntype = \"sillo\"\n");
    EXPECT_TRUE(mentionsAll(e, {"geometry.type", "one of splitBottom|periodicBox|collapse|silo"})) << e;
    EXPECT_EQ(configError(base), "(accepted)");
}

TEST(SlotSilo, SmallSiloFilledOverTheClosedOutletEmptiesThroughIt)
{
    const Parameters p = parseConfig(smallSilo, "small.toml");
    PreparationReport r;
    const ParticleSet s = preparePacking(p, r, quiet);
    std::size_t bed = 0, fill = 0, overSlot = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
    {
        if (s.kind[i] == FixedAtRest)
        {
            ++bed;
            EXPECT_FALSE(std::fabs(s.x[i].x - 0.015) < 0.005 + s.radius[i]) << "bed sphere over the slot";
            continue;
        }
        ++fill;
        // settled on the closed floor, over the slot too
        EXPECT_GT(s.x[i].z, s.radius[i] - 1e-4);
        overSlot += std::fabs(s.x[i].x - 0.015) < 0.005 && s.x[i].z < 1.5*p.meanDiameter;
    }
    EXPECT_GT(bed, 10u);
    EXPECT_GT(fill, 150u);
    EXPECT_GT(overSlot, 3u); // grains rest on the closed outlet
    // the run: the slot opens at t = 0; within 0.4 s grains fall through it
    // (free fall to the removal line, 3 d below, takes 0.04 s) and are parked
    const std::string dir = std::string(DEMCORE_TEST_TMP) + "/siloRun";
    std::ostringstream log;
    const RunSummary sum = test::runQuietly(p, dir, log);
    ASSERT_TRUE(sum.completed);
    EXPECT_NE(log.str().find("open"), std::string::npos) << log.str();
    h5::Handle f = h5::openFile(dir + "/snapshots.h5", false);
    h5::Handle snaps = h5::openGroup(f, "snapshots");
    const auto names = h5::children(snaps);
    ASSERT_EQ(names.size(), 5u); // t = 0, 0.1, ..., 0.4
    std::vector<Vec3> x0, x1;
    h5::read(h5::openGroup(snaps, names.front()), "position", x0);
    h5::read(h5::openGroup(snaps, names.back()), "position", x1);
    ASSERT_EQ(x1.size(), s.size());
    const SlotSilo& silo = dynamic_cast<const SlotSilo&>(*makeDomain(p, false));
    std::size_t inside0 = 0, inside1 = 0, parked = 0, between = 0;
    for (std::size_t i = 0; i < x1.size(); ++i)
    {
        if (s.kind[i] != Free) continue;
        inside0 += x0[i].z > 0.0;
        inside1 += x1[i].z > 0.0;
        parked += x1[i].z <= silo.parkTop() + 1e-12;
        // none out through the side walls; below the floor only in the
        // slot's width (falling) or parked
        EXPECT_GT(x1[i].x, 0.0);
        EXPECT_LT(x1[i].x, 0.03);
        if (x1[i].z < 0.0 && x1[i].z > silo.parkTop() + 1e-12)
        {
            ++between;
            EXPECT_GT(x1[i].z, -silo.removalDepth() - 0.01); // parked within a few mm of the line
        }
    }
    EXPECT_EQ(inside0, fill);
    EXPECT_GT(parked, 20u);
    EXPECT_EQ(inside1 + parked + between, fill);
}

TEST(SlotSilo, KilledAndResumedRunParksAsTheUninterruptedOne)
{
    // stopped at 0.13 s (no final checkpoint), resumed from the checkpoint
    // at 0.1 s: grains were parked before it and are parked after it; the
    // end state equals the uninterrupted run's bit for bit (the next site
    // is counted from the parked particles, parking on the global steps)
    Parameters p = parseConfig(smallSilo, "small.toml");
    p.duration = 0.2;
    p.checkpointInterval = 0.1;
    const std::string base = std::string(DEMCORE_TEST_TMP) + "/siloResume";
    std::ostringstream log;
    const RunSummary a = test::runQuietly(p, base + "/a", log);
    ASSERT_TRUE(a.completed);
    p.packing = base + "/a/packing.h5";
    std::filesystem::remove_all(base + "/b");
    RunOptions o;
    o.out = &log;
    o.progress = -1;
    RunOptions kill = o;
    kill.stopAfterSteps = std::int64_t(0.13/timeStepFor(p).dt);
    ASSERT_FALSE(runParameters(p, base + "/b", kill).completed);
    const RunSummary b = runParameters(p, base + "/b", o);
    ASSERT_TRUE(b.resumed);
    ASSERT_TRUE(b.completed);
    auto state = [](const std::string& dir, std::vector<Vec3>& x, std::vector<std::int8_t>& kind)
    {
        h5::Handle f = h5::openFile(dir + "/checkpoint.h5", false);
        h5::Handle g = h5::openGroup(f, "particles");
        h5::read(g, "position", x);
        h5::read(g, "kind", kind);
    };
    std::vector<Vec3> xa, xb;
    std::vector<std::int8_t> ka, kb;
    state(base + "/a", xa, ka);
    state(base + "/b", xb, kb);
    ASSERT_EQ(xa.size(), xb.size());
    const SlotSilo& silo = dynamic_cast<const SlotSilo&>(*makeDomain(p, false));
    std::size_t parked = 0;
    for (std::size_t i = 0; i < xa.size(); ++i)
    {
        EXPECT_EQ(int(ka[i]), int(kb[i])) << "particle " << i;
        for (int d = 0; d < 3; ++d) EXPECT_EQ(xa[i][d], xb[i][d]) << "particle " << i;
        parked += xa[i].z <= silo.parkTop() + 1e-12;
    }
    EXPECT_GT(parked, 10u);
}
