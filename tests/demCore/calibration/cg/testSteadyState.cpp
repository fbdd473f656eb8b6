// The steady-state detector (steadyState.hpp) on series with a known
// transient: x(t) = 10 s exp(-t / 2 s) + noise of SD s. The block means of
// b = 2 samples (white noise, tau = 1) leave the band 4 s sqrt(1/2) = 2.83 s
// around the plateau for good when 10 exp(-t/2) < 2.83, t > 2.5 s; the
// noise moves it later now and then. A linear drift has no plateau.
#include "cg/steadyState.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

using namespace demcore::calibration;

TEST(SteadyState, TransientThenPlateauAndDrift)
{
    std::mt19937_64 gen(5);
    std::normal_distribution<double> N(0, 1);
    int found = 0;
    for (int trial = 0; trial < 20; ++trial)
    {
        std::vector<double> t, x, drift;
        for (int k = 0; k < 200; ++k)
        {
            t.push_back(0.1*k);
            x.push_back(5 + 10*std::exp(-t.back()/2) + N(gen));
            drift.push_back(5 + 0.5*t.back() + N(gen));
        }
        std::string why;
        const double t0 = plateauStart(t, x, why);
        EXPECT_TRUE(why.empty()) << why;
        EXPECT_GT(t0, 1.6) << trial;      // the transient is 4.5 s at 1.6 s
        // the tail (0.4 s at 6.3 s) plus a 3.4-sigma block mean of the
        // noise: one trial in a few reaches about 6 s
        EXPECT_LT(t0, 7.0) << trial;
        found += std::isfinite(t0);
        const double td = plateauStart(t, drift, why);
        EXPECT_TRUE(std::isnan(td)) << td;
        EXPECT_NE(why.find("still drifts"), std::string::npos) << why;
        if (trial == 0)
            std::printf("transient exp(-t/2): plateau from %.2f s; drift: %s\n",
                        t0, why.c_str());
    }
    EXPECT_EQ(found, 20);
    std::string why;
    EXPECT_TRUE(std::isnan(plateauStart({0, 1, 2}, {1, 2, 3}, why)));
    EXPECT_NE(why.find("need 12"), std::string::npos) << why;
}
