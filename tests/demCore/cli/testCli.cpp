// The program end to end on a tiny split-bottom cell: `demCore run` prepares,
// shears and writes a run folder whose snapshots follow the layout
// (docs/snapshot-layout.md); a run killed with SIGKILL resumes and ends as
// the uninterrupted run; a bad configuration fails before the run.
#include "demcore/io/Hdf5.hpp"
#include <gtest/gtest.h>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <fcntl.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

using namespace demcore;
namespace fs = std::filesystem;

namespace
{
const std::string exe = DEMCORE_EXE;

std::string writeConfig(const std::string& dir, const std::string& name, double duration)
{
    fs::create_directories(dir);
    const std::string path = dir + "/" + name + ".toml";
    std::ofstream(path) << "[run]\nduration = " << duration << "\nsnapshotInterval = 0.01\ncheckpointInterval = 0.01\n"
                        << "threads = 2\n"
                        << "[geometry]\ninnerRadius = 0.0147\nsplitRadius = 0.024\nouterRadius = 0.032\n"
                        << "fillHeight = 0.008\nrotationRate = 1.0\n"
                        << "[contact]\nadhesion = \"willett\"\n[liquidBridge]\nsurfaceTension = 0.1\n"
                        << "[preparation]\nsettleMaxTime = 0.3\nsettleEnergyRatio = 1e-3\n";
    return path;
}

int runCommand(const std::string& cmd) { const int rc = std::system(cmd.c_str()); return WEXITSTATUS(rc); }

std::vector<Vec3> checkpointPositions(const std::string& dir)
{
    h5::Handle f = h5::openFile(dir + "/checkpoint.h5", false);
    h5::Handle g = h5::openGroup(f, "particles");
    std::vector<Vec3> x;
    h5::read(g, "position", x);
    return x;
}
} // namespace

TEST(Cli, RunsATinyCellEndToEnd)
{
    const std::string base = std::string(DEMCORE_TEST_TMP) + "/cli";
    fs::remove_all(base);
    const std::string cfg = writeConfig(base, "tiny", 0.04);
    ASSERT_EQ(runCommand(exe + " run " + cfg + " --dir " + base + "/run --log > " + base + "/out.txt 2>&1"), 0);
    for (const char* f : {"config.toml", "packing.h5", "snapshots.h5", "checkpoint.h5", "log.txt", "done"})
        EXPECT_TRUE(fs::exists(base + "/run/" + f)) << f;

    h5::Handle file = h5::openFile(base + "/run/snapshots.h5", false);
    EXPECT_EQ(h5::readString(file, "layout"), "demCore-snapshots");
    EXPECT_EQ(h5::readInt(file, "layoutVersion"), 1);
    h5::Handle par = h5::openGroup(file, "parameters");
    EXPECT_EQ(h5::readDouble(par, "geometry.outerRadius"), 0.032);
    EXPECT_NE(h5::readString(par, "config").find("[liquidBridge]"), std::string::npos);
    std::vector<std::int8_t> kind;
    std::vector<double> radius;
    h5::read(file, "particles/kind", kind);
    h5::read(file, "particles/radius", radius);
    const std::size_t n = kind.size();
    ASSERT_GT(n, 50u);

    h5::Handle snaps = h5::openGroup(file, "snapshots");
    const auto names = h5::children(snaps);
    ASSERT_EQ(names.size(), 5u); // t = 0, 0.01, ..., 0.04
    EXPECT_EQ(names.front(), "00000000");
    std::vector<Vec3> x0;
    h5::read(snaps, "00000000/position", x0);
    const double omega = 2.0*M_PI*1.0, alpha = M_PI/6.0;
    for (const auto& name : names)
    {
        h5::Handle g = h5::openGroup(snaps, name);
        const double t = h5::readDouble(g, "time");
        std::vector<Vec3> x, force, branch, point;
        std::vector<std::int32_t> ci, cj;
        std::vector<std::int8_t> bridge;
        h5::read(g, "position", x);
        h5::read(g, "contact_i", ci);
        h5::read(g, "contact_j", cj);
        h5::read(g, "contact_force", force);
        h5::read(g, "contact_branch", branch);
        h5::read(g, "contact_point", point);
        h5::read(g, "contact_bridge", bridge);
        ASSERT_EQ(x.size(), n);
        ASSERT_EQ(cj.size(), ci.size());
        ASSERT_EQ(force.size(), ci.size());
        ASSERT_EQ(point.size(), ci.size());
        ASSERT_EQ(bridge.size(), ci.size());
        EXPECT_GT(ci.size(), n/2) << name;
        for (std::size_t c = 0; c < ci.size(); ++c)
        {
            if (cj[c] >= 0)
            {
                EXPECT_LT(ci[c], cj[c]);
                EXPECT_FALSE(kind[ci[c]] != 0 && kind[cj[c]] != 0) << "pair of two fixed particles";
                // a record acts within overlap or bridge reach
                EXPECT_LT(norm(branch[c]), radius[ci[c]] + radius[cj[c]] + 5e-4);
            }
        }
        // the moving wall particles turned rigidly by Omega t
        for (std::size_t i = 0; i < n; ++i)
        {
            if (kind[i] != 2) continue;
            EXPECT_NEAR(std::hypot(x[i].x, x[i].y), std::hypot(x0[i].x, x0[i].y), 1e-12);
            EXPECT_EQ(x[i].z, x0[i].z);
            double d = std::atan2(x[i].y, x[i].x) - std::atan2(x0[i].y, x0[i].x) - omega*t;
            d = std::remainder(d, alpha);
            EXPECT_NEAR(d, 0.0, 1e-9) << "particle " << i << " at t = " << t;
        }
        for (std::size_t i = 0; i < n; ++i)
        {
            if (kind[i] == 1) { EXPECT_EQ(x[i].x, x0[i].x); }
        }
    }
}

TEST(Cli, KilledRunResumesToTheUninterruptedResult)
{
    const std::string base = std::string(DEMCORE_TEST_TMP) + "/cliKill";
    fs::remove_all(base);
    const std::string cfg = writeConfig(base, "kill", 0.06);
    ASSERT_EQ(runCommand(exe + " run " + cfg + " --dir " + base + "/ref --log > /dev/null 2>&1"), 0);
    // same packing for the killed run
    fs::create_directories(base + "/killed");
    fs::copy_file(base + "/ref/packing.h5", base + "/killed/packing.h5");
    const pid_t pid = fork();
    if (pid == 0)
    {
        const int devnull = open("/dev/null", 1);
        dup2(devnull, 1);
        dup2(devnull, 2);
        execl(exe.c_str(), exe.c_str(), "run", cfg.c_str(), "--dir", (base + "/killed").c_str(), "--log",
              static_cast<char*>(nullptr));
        _exit(127);
    }
    // kill it soon after its first checkpoint
    const auto t0 = std::chrono::steady_clock::now();
    while (!fs::exists(base + "/killed/checkpoint.h5")
           && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    const bool wasKilled = WIFSIGNALED(status);
    if (wasKilled) { EXPECT_FALSE(fs::exists(base + "/killed/done")); }
    ASSERT_EQ(runCommand(exe + " run " + cfg + " --dir " + base + "/killed --log > " + base + "/resume.txt 2>&1"), 0);
    if (wasKilled)
    {
        std::ifstream log(base + "/resume.txt");
        const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
        EXPECT_NE(text.find("resumed from"), std::string::npos) << text;
    }
    const auto a = checkpointPositions(base + "/ref"), b = checkpointPositions(base + "/killed");
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
        for (int d = 0; d < 3; ++d) ASSERT_EQ(a[i][d], b[i][d]) << "particle " << i;
}

TEST(Cli, BadConfigurationFailsBeforeTheRun)
{
    const std::string base = std::string(DEMCORE_TEST_TMP) + "/cliBad";
    fs::remove_all(base);
    fs::create_directories(base);
    std::ofstream(base + "/bad.toml") << "[geometry]\nwedgeAngle = 35\n";
    const int rc = runCommand(exe + " run " + base + "/bad.toml --dir " + base + "/run > " + base + "/err.txt 2>&1");
    EXPECT_EQ(rc, 2);
    std::ifstream in(base + "/err.txt");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("bad.toml"), std::string::npos) << text;
    EXPECT_NE(text.find("geometry.wedgeAngle"), std::string::npos) << text;
    EXPECT_NE(text.find("35"), std::string::npos) << text;
    EXPECT_NE(text.find("divide 360"), std::string::npos) << text;
    EXPECT_FALSE(fs::exists(base + "/run/snapshots.h5"));
}
