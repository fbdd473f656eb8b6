// Independent realizations (issue 13, item 1): a campaign's `replicas = N`
// repeats every run from N packings of seeds seed + k, `calibrate --seed S`
// sets the seed of replica 0, bad values are refused by name; the spread
// between replicas by hand (addReplicaSpread). No DEM is run (--dry-run).
#include "campaign/campaignTestSupport.hpp"
#include "fit/uncertainty.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using namespace demcore::calibration;
using campaignTest::count;
using campaignTest::shell;


TEST(Replicas, DryRunListsEveryReplicaWithItsSeedAndPacking)
{
    const fs::path dir = fs::absolute("replicasCampaign");
    fs::remove_all(dir);
    campaignTest::writeSmokeCampaign(dir);
    {
        // replicas = 3 in [campaign]
        std::string text = campaignTest::readText(dir/"smoke.toml");
        text.insert(text.find("threadsPerRun"), "replicas = 3\n");
        std::ofstream(dir/"smoke.toml") << text;
    }
    const std::string cmd = "cd " + dir.string() + " && "
        DEMCORE_CALIBRATE_EXE " calibrate smoke.toml -o "
        + (dir/"out").string() + " --dry-run --seed 7 2>&1";
    int rc = 0;
    const std::string out = shell(cmd, rc);
    ASSERT_EQ(rc, 0) << out;
    // one packing per replica, two runs per replica
    EXPECT_EQ(count(out, " prepare "), 3u) << out;
    EXPECT_EQ(count(out, "/packing.h5"), 1u) << out;
    EXPECT_EQ(count(out, "/packing_r1.h5"), 1u) << out;
    EXPECT_EQ(count(out, "/packing_r2.h5"), 1u) << out;
    EXPECT_EQ(count(out, " run "), 6u) << out;
    EXPECT_EQ(count(out, "configs/wet_r2.toml"), 1u) << out;
    // replica k: run.seed = 7 + k, and its shared packing
    const std::string r0 = campaignTest::readText(dir/"out/configs/dry.toml");
    const std::string r2 = campaignTest::readText(dir/"out/configs/wet_r2.toml");
    EXPECT_NE(r0.find("seed = 7"), std::string::npos) << r0;
    EXPECT_NE(r2.find("seed = 9"), std::string::npos) << r2;
    EXPECT_NE(r2.find("packing_r2.h5"), std::string::npos) << r2;
    const std::string p1 = campaignTest::readText(dir/"out/configs/packing_r1.toml");
    EXPECT_NE(p1.find("seed = 8"), std::string::npos) << p1;

    // bad values, named
    std::string text = campaignTest::readText(dir/"smoke.toml");
    text.replace(text.find("replicas = 3"), 12, "replicas = 0");
    std::ofstream(dir/"smoke.toml") << text;
    const std::string bad = shell(cmd, rc);
    EXPECT_NE(rc, 0);
    EXPECT_NE(bad.find("replicas = 0 is out of range: allowed an integer 1 .. "
                       "1000"), std::string::npos) << bad;
    const std::string negative = shell("cd " + dir.string() + " && "
        DEMCORE_CALIBRATE_EXE " calibrate smoke.toml --dry-run --seed -3 2>&1",
        rc);
    EXPECT_NE(rc, 0);
    EXPECT_NE(negative.find("--seed"), std::string::npos) << negative;
}


TEST(Replicas, SpreadByHand)
{
    // three replicas of a: 1.0, 1.2, 1.1 -> SD 0.1, / sqrt(3) = 0.0577;
    // the bootstrap's 0.03 is smaller: the reported error is the spread's.
    // mu_o: values 0.16, 0.16, 0.16 -> spread 0, the bootstrap's 0.01 stays
    FitReport pooled;
    const std::size_t ka = 9, kmu = 0;   // a and mu_o in the key table
    ASSERT_STREQ(granular::rheology::coefficientKeys()[ka].key, "a");
    ASSERT_STREQ(granular::rheology::coefficientKeys()[kmu].key, "mu_o");
    pooled.estimates[ka].fitted = true;
    pooled.estimates[ka].value = 1.1;
    pooled.estimates[ka].stdErrorBootstrap = 0.03;
    pooled.estimates[ka].stdError = 0.03;
    pooled.estimates[kmu].fitted = true;
    pooled.estimates[kmu].value = 0.16;
    pooled.estimates[kmu].stdErrorBootstrap = 0.01;
    pooled.estimates[kmu].stdError = 0.01;
    std::vector<FitReport> each(3);
    const double a[3] = {1.0, 1.2, 1.1};
    for (int k = 0; k < 3; ++k)
    {
        each[k].estimates[ka].fitted = true;
        each[k].estimates[ka].value = a[k];
        each[k].estimates[kmu].fitted = true;
        each[k].estimates[kmu].value = 0.16;
    }
    addReplicaSpread(pooled, each);
    EXPECT_EQ(pooled.replicas, 3u);
    EXPECT_NEAR(pooled.estimates[ka].stdErrorReplicas, 0.1/std::sqrt(3.0),
                1e-12);
    EXPECT_NEAR(pooled.estimates[ka].stdError, 0.1/std::sqrt(3.0), 1e-12);
    EXPECT_NEAR(pooled.estimates[kmu].stdErrorReplicas, 0, 1e-15);
    EXPECT_DOUBLE_EQ(pooled.estimates[kmu].stdError, 0.01);
    // a coefficient not fitted in every replica gets no replica error
    each[1].estimates[ka].fitted = false;
    FitReport again = pooled;
    again.estimates[ka].stdErrorReplicas = std::nan("");
    again.estimates[ka].stdError = 0.03;
    addReplicaSpread(again, each);
    EXPECT_TRUE(std::isnan(again.estimates[ka].stdErrorReplicas));
    EXPECT_DOUBLE_EQ(again.estimates[ka].stdError, 0.03);
}
