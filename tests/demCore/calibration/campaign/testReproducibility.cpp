// Do the calibration's error bars hold between independent realizations?
// (issue 13, acceptance; label `long`, about 10-15 minutes on 2 cores)
//
// Three quick campaigns (demCore calibrate quick) from packings of seeds
// 101, 202 and 303. For every coefficient fitted in all three,
//     chi2 = sum_i (x_i - mean)^2 / sigma_i^2
// with sigma_i each campaign's reported (bootstrap) error follows a chi2
// law of 2 degrees of freedom if the errors are honest; its 99 % point is
// 9.21. Naive covariance errors gave chi2 in the hundreds. The table is
// printed (value +- error per seed, chi2 with both errors).
#include "campaign/campaignTestSupport.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace
{

struct Row
{
    double value = 0, error = 0, naive = 0;
    bool fitted = false;
};

// coefficients.csv of demCore fit: key,value,stdError,nPoints,fitted,
// stage,paper,stdErrorNaive,...
std::map<std::string, Row> readCoefficients(const fs::path& csv)
{
    std::map<std::string, Row> rows;
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line))
    {
        std::vector<std::string> c;
        std::stringstream ss(line);
        for (std::string v; std::getline(ss, v, ',');) c.push_back(v);
        if (c.size() < 8) continue;
        Row r;
        r.value = std::stod(c[1]);
        r.error = std::stod(c[2]);
        r.fitted = c[4] == "1";
        r.naive = std::stod(c[7]);
        rows[c[0]] = r;
    }
    return rows;
}

} // namespace


TEST(Reproducibility, ThreeSeedsAgreeWithinTheirErrors)
{
    const std::vector<int> seeds = {101, 202, 303};
    std::vector<std::map<std::string, Row>> fits;
    for (int s : seeds)
    {
        const fs::path dir = fs::absolute("reproducibility/seed"
                                          + std::to_string(s));
        fs::create_directories(dir);
        int rc = 0;
        const std::string out = campaignTest::shell(
            std::string(DEMCORE_EXE) + " calibrate quick --seed "
            + std::to_string(s) + " -o " + dir.string()
            + " --no-plots 2>&1", rc);
        ASSERT_EQ(rc, 0) << out;
        fits.push_back(readCoefficients(dir/"fit"/"coefficients.csv"));
        ASSERT_FALSE(fits.back().empty()) << out;
    }
    std::printf("%-9s", "key");
    for (int s : seeds) std::printf("   seed %-3d value +- error (naive)  ", s);
    std::printf("   chi2  chi2(naive)\n");
    std::size_t compared = 0;
    for (const auto& kv : fits[0])
    {
        const std::string& key = kv.first;
        bool all = true;
        for (const auto& f : fits) all = all && f.at(key).fitted;
        if (!all) continue;
        double mean = 0;
        for (const auto& f : fits) mean += f.at(key).value/fits.size();
        double chi2 = 0, chi2Naive = 0;
        std::printf("%-9s", key.c_str());
        for (const auto& f : fits)
        {
            const Row& r = f.at(key);
            chi2 += std::pow((r.value - mean)/r.error, 2);
            chi2Naive += std::pow((r.value - mean)/r.naive, 2);
            std::printf("   %-10.4g +- %-9.3g (%-9.3g)", r.value, r.error,
                        r.naive);
            // the honest error is not the naive one
            EXPECT_GT(r.error, r.naive) << key;
        }
        std::printf("   %-5.2f %-8.1f\n", chi2, chi2Naive);
        EXPECT_LT(chi2, 9.21) << key;
        ++compared;
    }
    EXPECT_GE(compared, 4u);
}
