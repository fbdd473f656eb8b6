// A smoke campaign end to end with the real engine (label `smoke`, about a
// minute on 2 cores): `demCore calibrate` on a tiny split-bottom cell with a
// dry and a wet run prints one command per run with --dry-run, then runs
// prepare -> runs -> cg -> fit, writes the dictionary, fit.h5, CSV and PNG,
// reports each run's Bo_g, and a second call does not redo the runs.
#include "campaign/campaignTestSupport.hpp"

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

using campaignTest::count;
using campaignTest::shell;


TEST(SmokeCampaign, DryRunThenCalibrateThenResume)
{
    const fs::path dir = fs::absolute("smokeCampaign");
    fs::remove_all(dir);
    fs::create_directories(dir);
    campaignTest::writeSmokeCampaign(dir);
    const std::string exe = DEMCORE_EXE;
    const std::string cmd = "cd " + dir.string() + " && " + exe
                          + " calibrate smoke.toml -o " + (dir/"out").string();
    int rc = 0;

    // one command per run (and one for the shared packing)
    std::string out = shell(cmd + " --dry-run 2>&1", rc);
    ASSERT_EQ(rc, 0) << out;
    EXPECT_EQ(count(out, " run " + (dir/"out/configs").string()), 2u) << out;
    EXPECT_EQ(count(out, " prepare "), 1u) << out;
    EXPECT_FALSE(fs::exists(dir/"out/dry/snapshots.h5"));

    const auto t0 = std::chrono::steady_clock::now();
    out = shell(cmd + " --no-plots 2>&1", rc);
    const double wall = std::chrono::duration<double>(
        std::chrono::steady_clock::now() - t0).count();
    ASSERT_EQ(rc, 0) << out;
    std::printf("smoke campaign: %.1f s wall\n%s\n", wall, out.c_str());
    for (const char* f : {"fit/granularCoefficients", "fit/fit.h5",
                          "fit/coefficients.csv", "fit/runs.csv",
                          "dry/cg.h5", "wet/cg.h5", "dry/done", "wet/done"})
    {
        EXPECT_TRUE(fs::exists(dir/"out"/f)) << f;
    }
    // Bo_g per run: 0 dry; wet within a factor 3 of the hydrostatic
    // estimate f_c_max / (rho_b g H/2 d^2), rho_b = 0.6 rho_p
    const std::regex row("\\n  (dry|wet) +([0-9.e-]+) +([0-9.e+-]+) ");
    double boDry = -1, boWet = -1;
    for (std::sregex_iterator it(out.begin(), out.end(), row), end;
         it != end; ++it)
    {
        ((*it)[1] == "dry" ? boDry : boWet) = std::stod((*it)[3]);
    }
    EXPECT_EQ(boDry, 0.0) << out;
    const double pi = 3.14159265358979323846;
    const double fc = 2*pi*1.1e-3*0.1*std::cos(20*pi/180);
    const double est = fc/(0.6*2000*9.81*0.004*2.2e-3*2.2e-3);
    EXPECT_GT(boWet, est/3) << out;
    EXPECT_LT(boWet, est*3) << out;

    // resumable: the finished runs are not redone
    out = shell(cmd + " --no-plots 2>&1", rc);
    ASSERT_EQ(rc, 0) << out;
    EXPECT_EQ(count(out, "already finished, not redone"), 2u) << out;
}
