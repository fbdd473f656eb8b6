// Checkpoint and resume: a run stopped after an arbitrary step (as if killed,
// no final checkpoint) and resumed from its last checkpoint ends in exactly
// the state of the uninterrupted run (bit for bit, same thread count), with
// the same snapshots. Wet, frictional, rotating cell: tangential springs,
// bridges and wraps through the periodic faces all cross the checkpoint.
#include "demcore/Run.hpp"
#include "demcore/io/Hdf5.hpp"
#include "demcore/io/SnapshotWriter.hpp"
#include <gtest/gtest.h>
#include <filesystem>
#include <sstream>

using namespace demcore;
namespace fs = std::filesystem;

namespace
{
Parameters tinyWetCell()
{
    Parameters p = parseConfig(
        "[run]\nduration = 0.03\nsnapshotInterval = 0.005\ncheckpointInterval = 0.01\n"
        "[geometry]\ninnerRadius = 0.0147\nsplitRadius = 0.024\nouterRadius = 0.032\nfillHeight = 0.008\n"
        "rotationRate = 2.0\n"
        "[contact]\nfriction = 0.3\nadhesion = \"willett\"\n[liquidBridge]\nsurfaceTension = 0.2\n"
        "[preparation]\nsettleMaxTime = 0.3\nsettleEnergyRatio = 1e-3\n", "tiny.toml");
    return p;
}

struct State { std::vector<Vec3> x, v, w; std::vector<double> slide; double time; };

State finalState(const std::string& dir)
{
    h5::Handle f = h5::openFile(dir + "/checkpoint.h5", false);
    h5::Handle g = h5::openGroup(f, "particles");
    State s;
    h5::read(g, "position", s.x);
    h5::read(g, "velocity", s.v);
    h5::read(g, "angularVelocity", s.w);
    h5::Handle pg = h5::openGroup(f, "pairs");
    std::vector<Vec3> slide;
    h5::read(pg, "slide", slide);
    for (const auto& q : slide) s.slide.push_back(norm(q));
    s.time = h5::readDouble(f, "time");
    return s;
}

std::vector<Vec3> lastSnapshotPositions(const std::string& dir, std::int64_t& count)
{
    h5::Handle f = h5::openFile(dir + "/snapshots.h5", false);
    h5::Handle s = h5::openGroup(f, "snapshots");
    const auto names = h5::children(s);
    count = std::int64_t(names.size());
    h5::Handle g = h5::openGroup(s, names.back());
    std::vector<Vec3> x;
    h5::read(g, "position", x);
    return x;
}
} // namespace

TEST(Checkpoint, KilledAndResumedRunEqualsUninterruptedRun)
{
    const std::string base = std::string(DEMCORE_TEST_TMP) + "/checkpoint";
    fs::remove_all(base);
    std::ostringstream quiet;
    RunOptions o;
    o.out = &quiet;
    o.progress = 0;
    Parameters p = tinyWetCell();
    const RunSummary a = runParameters(p, base + "/a", o);
    ASSERT_TRUE(a.completed);

    // the same run (same packing), stopped after a step between checkpoints
    p.packing = base + "/a/packing.h5";
    RunOptions kill = o;
    const std::int64_t stepsPerCheckpoint = std::int64_t(0.01/a.dt);
    kill.stopAfterSteps = stepsPerCheckpoint + stepsPerCheckpoint/3 + 17;
    const RunSummary b1 = runParameters(p, base + "/b", kill);
    ASSERT_FALSE(b1.completed);
    const RunSummary b2 = runParameters(p, base + "/b", o);
    ASSERT_TRUE(b2.resumed);
    ASSERT_TRUE(b2.completed);
    EXPECT_EQ(a.steps, b2.steps);

    const State sa = finalState(base + "/a"), sb = finalState(base + "/b");
    ASSERT_EQ(sa.x.size(), sb.x.size());
    EXPECT_EQ(sa.time, sb.time);
    for (std::size_t i = 0; i < sa.x.size(); ++i)
        for (int d = 0; d < 3; ++d)
        {
            ASSERT_EQ(sa.x[i][d], sb.x[i][d]) << "particle " << i;
            ASSERT_EQ(sa.v[i][d], sb.v[i][d]) << "particle " << i;
            ASSERT_EQ(sa.w[i][d], sb.w[i][d]) << "particle " << i;
        }
    EXPECT_EQ(sa.slide, sb.slide);
    double springs = 0.0;
    for (double s : sa.slide) springs += s;
    EXPECT_GT(springs, 0.0); // tangential springs were loaded at the checkpoint

    std::int64_t na = 0, nb = 0;
    const auto xa = lastSnapshotPositions(base + "/a", na), xb = lastSnapshotPositions(base + "/b", nb);
    EXPECT_EQ(na, nb);
    EXPECT_EQ(na, 7); // t = 0, 0.005, ..., 0.03
    for (std::size_t i = 0; i < xa.size(); ++i) ASSERT_EQ(xa[i].x, xb[i].x);
}

TEST(Checkpoint, ResumeWithAnotherConfigurationIsRefused)
{
    const std::string base = std::string(DEMCORE_TEST_TMP) + "/checkpointRefuse";
    fs::remove_all(base);
    std::ostringstream quiet;
    RunOptions o;
    o.out = &quiet;
    o.progress = 0;
    o.stopAfterSteps = 3000;
    Parameters p = tinyWetCell();
    p.checkpointInterval = 0.005;
    runParameters(p, base, o);
    ASSERT_TRUE(fs::exists(base + "/checkpoint.h5"));
    p.surfaceTension = 0.3;
    o.stopAfterSteps = -1;
    EXPECT_THROW(runParameters(p, base, o), std::runtime_error);
}
