// Preparation of the cell: fill height, rough wall layers (which particles
// are fixed and which turn with Omega), the smooth-wall option, and reuse of
// a saved packing (refused, naming the key, when it was made otherwise).
#include "demcore/core/Error.hpp"
#include "demcore/io/Hdf5.hpp"
#include "demcore/Run.hpp"
#include "demcore/sim/Preparation.hpp"
#include <gtest/gtest.h>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <tuple>

using namespace demcore;
namespace fs = std::filesystem;

namespace
{
Parameters smallCell(const std::string& walls)
{
    std::ostringstream os;
    os << "[geometry]\ninnerRadius = 0.0147\nsplitRadius = 0.024\nouterRadius = 0.032\n"
       << "fillHeight = 0.009\nwalls = \"" << walls << "\"\n"
       << "[preparation]\nsettleMaxTime = 0.3\nsettleEnergyRatio = 1e-3\n"
       << "[run]\nduration = 0.005\nsnapshotInterval = 0.005\n";
    return parseConfig(os.str(), "small.toml");
}

void quiet(const std::string&) {}
} // namespace

TEST(Preparation, RoughWallsAreTheSettledLayersAndTheFillHeightHolds)
{
    const Parameters p = smallCell("rough");
    PreparationReport r;
    const ParticleSet s = preparePacking(p, r, quiet);
    ASSERT_GT(s.size(), 100u);
    const double t = p.meanDiameter; // one mean diameter
    double solid = 0.0, top = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i)
    {
        const double rr = std::hypot(s.x[i].x, s.x[i].y);
        const bool layer = rr < p.innerRadius + t || rr > p.outerRadius - t || s.x[i].z < t;
        const int expected = layer ? (rr > p.splitRadius ? 2 : 1) : 0;
        EXPECT_EQ(int(s.kind[i]), expected) << "particle " << i << " at r = " << rr << ", z = " << s.x[i].z;
        solid += 4.0/3.0*M_PI*std::pow(s.radius[i], 3);
        top = std::max(top, s.x[i].z + s.radius[i]);
        EXPECT_GE(rr - s.radius[i], p.innerRadius - 1e-4);
        EXPECT_LE(rr + s.radius[i], p.outerRadius + 1e-4);
    }
    EXPECT_LE(top, p.fillHeight + 1e-4);  // trimmed to the fill height (settling may move 0.1 mm)
    EXPECT_GT(top, p.fillHeight - p.maxDiameter());
    // a random packing of spheres in a small container: packing fraction 0.5 .. 0.64
    const double phi = solid/(0.5*M_PI/6.0*(p.outerRadius*p.outerRadius - p.innerRadius*p.innerRadius)*p.fillHeight);
    EXPECT_GT(phi, 0.5);
    EXPECT_LT(phi, 0.64);
    EXPECT_GT(r.fixedAtRest, 0u);
    EXPECT_GT(r.fixedMoving, 0u);
    // numbered in layers of half the largest diameter: (z, y, x) cells ascending
    const double h = 0.5*p.maxDiameter();
    auto cell = [&](std::size_t i)
    { return std::make_tuple(std::floor(s.x[i].z/h), std::floor(s.x[i].y/h), std::floor(s.x[i].x/h)); };
    for (std::size_t i = 1; i < s.size(); ++i) ASSERT_LE(cell(i - 1), cell(i)) << "particle " << i;
}

TEST(Preparation, SortInLayersRenumbersByCellAndKeepsEachParticleWhole)
{
    // by hand, cells of h = 1: A (1,0,0), B (0,0,0), C (0,0,1), D (0,0,0) as
    // (z, y, x): B, D (a tie: present order), C, A
    ParticleSet s;
    s.add({0.5, 0.0, 1.2}, 0.1, 1000.0);              // A
    s.add({0.1, 0.1, 0.2}, 0.2, 1000.0, FixedAtRest); // B
    s.add({1.5, 0.3, 0.3}, 0.3, 1000.0);              // C
    s.add({0.2, 0.9, 0.4}, 0.4, 1000.0);              // D
    for (std::size_t i = 0; i < s.size(); ++i) s.v[i] = {double(i), 0.0, 0.0};
    const double massA = s.mass[0], invMassD = s.invMass[3];
    s.sortInLayers(1.0);
    ASSERT_EQ(s.size(), 4u);
    EXPECT_DOUBLE_EQ(s.radius[0], 0.2);
    EXPECT_DOUBLE_EQ(s.radius[1], 0.4);
    EXPECT_DOUBLE_EQ(s.radius[2], 0.3);
    EXPECT_DOUBLE_EQ(s.radius[3], 0.1);
    EXPECT_EQ(s.kind[0], FixedAtRest);
    EXPECT_EQ(s.invMass[0], 0.0);
    EXPECT_EQ(s.invMass[1], invMassD);
    EXPECT_EQ(s.mass[3], massA);
    EXPECT_EQ(s.x[3].z, 1.2);
    EXPECT_EQ(s.v[1].x, 3.0); // D's velocity came with it
    EXPECT_EQ(s.v[0].x, 1.0); // and B's
    EXPECT_EQ(s.v[2].x, 2.0); // and C's
}

TEST(Preparation, SmoothWallsHaveNoFixedParticlesAndWallContacts)
{
    const std::string dir = std::string(DEMCORE_TEST_TMP) + "/smooth";
    fs::remove_all(dir);
    std::ostringstream log;
    RunOptions o;
    o.out = &log;
    o.progress = 0;
    const RunSummary s = runParameters(smallCell("smooth"), dir, o);
    ASSERT_TRUE(s.completed);
    h5::Handle f = h5::openFile(dir + "/snapshots.h5", false);
    std::vector<std::int8_t> kind;
    h5::read(f, "particles/kind", kind);
    for (auto k : kind) EXPECT_EQ(k, 0);
    std::vector<std::int32_t> cj;
    h5::read(f, "snapshots/00000001/contact_j", cj);
    std::size_t walls = 0;
    for (auto j : cj) walls += j < 0;
    EXPECT_GT(walls, 10u); // particles rest on the bottom and lean on the cylinders
}

TEST(Preparation, SavedPackingIsReusedOnlyWithTheSameKeys)
{
    const std::string dir = std::string(DEMCORE_TEST_TMP) + "/packing";
    fs::create_directories(dir);
    Parameters p = smallCell("rough");
    PreparationReport r;
    const ParticleSet s = preparePacking(p, r, quiet);
    savePacking(dir + "/p.h5", s, p);
    const ParticleSet back = loadPacking(dir + "/p.h5", p);
    ASSERT_EQ(back.size(), s.size());
    for (std::size_t i = 0; i < s.size(); ++i)
    {
        EXPECT_EQ(back.x[i].z, s.x[i].z);
        EXPECT_EQ(back.kind[i], s.kind[i]);
    }
    // the liquid does not change the packing: a wet run may reuse it
    p.adhesion = "willett";
    p.surfaceTension = 0.2;
    EXPECT_NO_THROW(loadPacking(dir + "/p.h5", p));
    // another fill height does
    p.fillHeight = 0.012;
    try
    {
        loadPacking(dir + "/p.h5", p);
        FAIL() << "a packing of another fill height was accepted";
    }
    catch (const ConfigError& e)
    {
        EXPECT_EQ(e.key(), "preparation.packing");
        EXPECT_NE(std::string(e.what()).find("geometry.fillHeight"), std::string::npos) << e.what();
    }
}
