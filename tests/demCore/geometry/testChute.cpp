// The inclined chute (geometry.type = "chute", issue 14's calibration of the
// high-I branch): the rough bed periodic in x and y, the tilted gravity of
// the run (vertical while the packing settles), the keys' errors, and three
// small chutes against what mechanics fixes without any constitutive law:
// - on a frictionless smooth floor the whole packing accelerates exactly
//   as a block, <v_x>(t) = g sin(theta) t (the floor can push only along z,
//   the pair forces cancel in pairs, the periodic images included);
// - on the rough bed at theta = 25 deg it accelerates, but slower than a
//   block on a frictionless floor (the bed holds back);
// - on the rough bed at theta = 3 deg (tan theta = 0.05, below the static
//   friction of these grains) the settled layer stays where it is.
#include "demcore/core/Error.hpp"
#include "demcore/geometry/PeriodicBox.hpp"
#include "demcore/geometry/RoughBed.hpp"
#include "demcore/io/Config.hpp"
#include "demcore/sim/Preparation.hpp"
#include "demcore/sim/Setup.hpp"
#include "../testSupport.hpp"
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>
#include <string>

using namespace demcore;
using demcore::test::configError;

namespace
{
// 12 mm x 12 mm periodic, 9 mm deep (about 150 grains)
std::string smallChute(double thetaDeg, const std::string& walls = "rough", double wallFriction = 0.01)
{
    return "[geometry]\ntype = \"chute\"\nboxLengthX = 0.012\nboxLengthY = 0.012\nfillHeight = 0.009\n"
           "walls = \"" + walls + "\"\nwallFriction = " + std::to_string(wallFriction) + "\n"
           "inclination = " + std::to_string(thetaDeg) + "\n"
           "[preparation]\nsettleMaxTime = 0.5\nsettleEnergyRatio = 1e-3\n"
           "[run]\nduration = 0.2\nsnapshotInterval = 0.1\nthreads = 1\n";
}

void quiet(const std::string&) {}

struct Motion
{
    double meanVx = 0.0;   //!< mass-weighted mean v_x of the free grains [m/s]
    double maxShift = 0.0; //!< largest displacement of a free grain, unwrapped [m]
    double shift95 = 0.0;  //!< the 95th percentile of the displacements [m]
    std::size_t free = 0;
    bool inside = true;    //!< every free grain within [0, Lx) x [0, Ly), z > 0 (to the
                           //!< skin: System wraps at each rebuild of the neighbour list)
};

// run the prepared packing for `time` seconds
Motion flow(const Parameters& p, double time)
{
    PreparationReport r;
    ParticleSet s = preparePacking(p, r, quiet);
    System sys = makeSystem(s, p, false);
    sys.initialise();
    const auto steps = std::int64_t(std::llround(time/sys.settings().dt));
    std::vector<Vec3> x0 = sys.particles().x, unwrapped = x0;
    std::vector<Vec3> last = x0;
    for (std::int64_t k = 0; k < steps; ++k)
    {
        sys.step();
        for (std::size_t i = 0; i < sys.particles().size(); ++i)
        {
            Vec3 dx = sys.particles().x[i] - last[i];
            dx.x -= p.boxLengthX*std::round(dx.x/p.boxLengthX);
            dx.y -= p.boxLengthY*std::round(dx.y/p.boxLengthY);
            unwrapped[i] = unwrapped[i] + dx;
            last[i] = sys.particles().x[i];
        }
    }
    Motion m;
    double mass = 0.0;
    const ParticleSet& q = sys.particles();
    const double slack = p.skin*p.meanDiameter;
    std::vector<double> shifts;
    for (std::size_t i = 0; i < q.size(); ++i)
    {
        if (q.kind[i] != Free) continue;
        ++m.free;
        mass += q.mass[i];
        m.meanVx += q.mass[i]*q.v[i].x;
        shifts.push_back(norm(unwrapped[i] - x0[i]));
        m.maxShift = std::max(m.maxShift, shifts.back());
        m.inside = m.inside && q.x[i].x >= -slack && q.x[i].x < p.boxLengthX + slack
                && q.x[i].y >= -slack && q.x[i].y < p.boxLengthY + slack && q.x[i].z > 0.0;
    }
    std::sort(shifts.begin(), shifts.end());
    m.shift95 = shifts[std::size_t(0.95*double(shifts.size() - 1))];
    m.meanVx /= mass;
    return m;
}
} // namespace

TEST(Chute, RoughBedIsPeriodicInXAndY)
{
    const double L = 0.012, W = 0.012, dmin = 1.4667e-3, dmax = 2.9333e-3;
    const auto bed = roughBed(L, W, true, dmin, dmax, 0.5, 3);
    ASSERT_GT(bed.size(), 10u);
    double area = 0.0;
    bool nearX0 = false;
    for (std::size_t i = 0; i < bed.size(); ++i)
    {
        const auto& b = bed[i];
        EXPECT_DOUBLE_EQ(b.x.z, b.radius);
        EXPECT_GE(b.x.x, 0.0);
        EXPECT_LT(b.x.x, L);
        nearX0 = nearX0 || b.x.x < b.radius; // no wall at x = 0: a sphere may cross it
        area += M_PI*b.radius*b.radius;
        for (std::size_t j = 0; j < i; ++j)
        {
            double dx = b.x.x - bed[j].x.x, dy = b.x.y - bed[j].x.y;
            dx -= L*std::round(dx/L); // the periodic copies count, in x as in y
            dy -= W*std::round(dy/W);
            const double sum = b.radius + bed[j].radius;
            EXPECT_GE(dx*dx + dy*dy, sum*sum*(1 - 1e-12)) << "spheres " << i << " and " << j;
        }
    }
    EXPECT_GE(area/(L*W), 0.5);
    EXPECT_LT((area - M_PI*bed.back().radius*bed.back().radius)/(L*W), 0.5);
    // over several seeds some sphere straddles x = 0 (bounded beds never do)
    for (std::uint64_t seed = 4; seed < 12 && !nearX0; ++seed)
        for (const auto& b : roughBed(L, W, true, dmin, dmax, 0.5, seed)) nearX0 = nearX0 || b.x.x < b.radius;
    EXPECT_TRUE(nearX0);
}

TEST(Chute, GravityTiltsOnlyForTheRun)
{
    const Parameters p = parseConfig(smallChute(20.0), "chute.toml");
    PreparationReport r;
    const ParticleSet s = preparePacking(p, r, quiet);
    EXPECT_GT(r.fixedAtRest, 5u); // the bed
    const double g = 9.81, t = 20.0*M_PI/180.0;
    const System settle = makeSystem(s, p, true), run = makeSystem(s, p, false);
    EXPECT_DOUBLE_EQ(settle.settings().gravity.x, 0.0);
    EXPECT_DOUBLE_EQ(settle.settings().gravity.z, -g);
    EXPECT_NEAR(run.settings().gravity.x, g*std::sin(t), 1e-12);  // 3.3552 m/s^2 downslope
    EXPECT_NEAR(run.settings().gravity.z, -g*std::cos(t), 1e-12); // -9.2184 m/s^2
    EXPECT_DOUBLE_EQ(run.settings().gravity.y, 0.0);
    // periodic in x and y, floor at z = 0
    EXPECT_EQ(makeDomain(p, false)->images().size(), 9u);
    EXPECT_EQ(makeDomain(p, false)->walls().size(), 1u);
    // the run's log names the tilt and the gravity vector
    Parameters shortRun = p;
    shortRun.duration = 0.01;
    std::ostringstream log;
    ASSERT_TRUE(test::runQuietly(shortRun, std::string(DEMCORE_TEST_TMP) + "/chuteLog", log).completed);
    EXPECT_NE(log.str().find("a chute: gravity tilted by 20 deg, g = (3.3552"), std::string::npos)
        << log.str();
}

TEST(Chute, BadKeysAreNamedWithValueAndLimit)
{
    std::string e = configError("[geometry]\ntype = \"collapse\"\ninclination = 10\n");
    EXPECT_NE(e.find("bad.toml"), std::string::npos) << e;
    EXPECT_NE(e.find("geometry.inclination"), std::string::npos) << e;
    EXPECT_NE(e.find("must be 0 unless geometry.type = \"chute\""), std::string::npos) << e;
    e = configError("[geometry]\ntype = \"chute\"\ninclination = 50\n");
    EXPECT_NE(e.find("geometry.inclination"), std::string::npos) << e;
    EXPECT_NE(e.find("[0, 45)"), std::string::npos) << e;
    e = configError("[geometry]\ntype = \"chute\"\nfillHeight = 0.005\n");
    EXPECT_NE(e.find("geometry.fillHeight"), std::string::npos) << e;
    EXPECT_NE(e.find("must exceed 3 mean diameters"), std::string::npos) << e;
    EXPECT_EQ(configError("[geometry]\ntype = \"chute\"\ninclination = 12\n"), "(accepted)");
}

TEST(Chute, OnAFrictionlessFloorThePackingAcceleratesAsABlock)
{
    const Parameters p = parseConfig(smallChute(20.0, "smooth", 0.0), "chute.toml");
    const double t = 0.1;
    const Motion m = flow(p, t);
    ASSERT_GT(m.free, 100u);
    EXPECT_TRUE(m.inside); // wrapped back through x = Lx
    // g sin(20 deg) t = 0.33552 m/s; the steps are rounded to dt (below 1e-4)
    EXPECT_NEAR(m.meanVx, 9.81*std::sin(20.0*M_PI/180.0)*t, 1e-4*0.3355);
    EXPECT_GT(m.maxShift, p.boxLengthX); // grains went round the period
}

TEST(Chute, OnTheRoughBedTheFlowStartsOnlyAboveTheFrictionAngle)
{
    const double t = 0.1, block = 9.81*std::sin(25.0*M_PI/180.0)*t; // 0.4146 m/s
    const Motion steep = flow(parseConfig(smallChute(25.0), "chute.toml"), t);
    EXPECT_GT(steep.meanVx, 0.1*block); // it flows ...
    EXPECT_LT(steep.meanVx, 0.9*block); // ... held back by the bed
    EXPECT_TRUE(steep.inside);
    // 3 deg: after 0.1 s 95 % of the grains moved by less than a tenth of
    // a diameter (a block on a frictionless floor would have gone
    // g sin(3 deg) t^2/2 = 2.6 mm; a loose grain on the top may roll)
    const Motion gentle = flow(parseConfig(smallChute(3.0), "chute.toml"), t);
    std::cout << "chute 3 deg: 95 % of the shifts < " << gentle.shift95 << " m, max " << gentle.maxShift
              << " m, <v_x> " << gentle.meanVx << " m/s; 25 deg: <v_x> " << steep.meanVx << " m/s\n";
    EXPECT_LT(gentle.shift95, 0.22e-3);
    EXPECT_LT(std::fabs(gentle.meanVx), 0.01*9.81*std::sin(3.0*M_PI/180.0)*t);
}
