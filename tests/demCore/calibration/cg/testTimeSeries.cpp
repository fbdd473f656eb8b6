// The statistics behind the error bars against analytic results: the
// integrated autocorrelation time and the block-bootstrap standard error
// of the mean of an AR(1) series, x_t = rho x_{t-1} + e_t, for which
// tau_int = (1 + rho)/(1 - rho) and
//     Var(mean of T) = s^2/T [1 + 2 sum_{k=1}^{T-1} (1 - k/T) rho^k],
// s^2 = Var(e)/(1 - rho^2) (e.g. Priestley 1981, Sec. 5.3).
#include "cg/timeSeries.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

using namespace demcore::calibration;

namespace
{

std::vector<double> ar1(std::mt19937_64& gen, double rho, std::size_t T)
{
    std::normal_distribution<double> N(0, 1);
    std::vector<double> x(T);
    double v = N(gen)/std::sqrt(1 - rho*rho);   // stationary start
    for (std::size_t t = 0; t < T; ++t)
    {
        v = rho*v + N(gen);
        x[t] = v;
    }
    return x;
}

double analyticVarianceOfMean(double rho, std::size_t T)
{
    const double s2 = 1/(1 - rho*rho);
    double sum = 1;
    for (std::size_t k = 1; k < T; ++k)
        sum += 2*(1 - double(k)/double(T))*std::pow(rho, double(k));
    return s2/double(T)*sum;
}

} // namespace


TEST(TimeSeries, IntegratedAutocorrelationTimeOfAr1)
{
    std::mt19937_64 gen(7);
    for (double rho : {0.0, 0.5, 0.8})
    {
        std::vector<std::vector<double>> series;
        for (int k = 0; k < 100; ++k) series.push_back(ar1(gen, rho, 1000));
        std::size_t M = 0;
        const double tau = integratedAutocorrelationTime(series, &M);
        const double exact = (1 + rho)/(1 - rho);
        std::printf("AR(1) rho %.1f: tau_int %.3f (exact %.3f), window %zu\n",
                    rho, tau, exact, M);
        EXPECT_NEAR(tau/exact, 1.0, 0.05) << rho;
        EXPECT_GE(double(M), 5*tau - 2*5) << rho;
    }
    // constant and too short series carry no information
    EXPECT_EQ(integratedAutocorrelationTime({{1, 1, 1, 1, 1, 1}}), 0);
    EXPECT_EQ(integratedAutocorrelationTime({{1, 2, 3}}), 0);
}


TEST(TimeSeries, BlockBootstrapErrorOfAr1MeanMatchesAnalytic)
{
    // 200 series of T = 400, rho = 0.7 (tau_int 5.7): the mean over series
    // of the bootstrap variance of the mean against the analytic variance;
    // the naive variance s^2/T is too small by about tau_int (the test can
    // fail: it tells the two apart)
    const double rho = 0.7;
    const std::size_t T = 400;
    std::mt19937_64 gen(11), rng(13);
    double bootVar = 0, naiveVar = 0;
    const int nSeries = 200;
    for (int k = 0; k < nSeries; ++k)
    {
        const std::vector<double> x = ar1(gen, rho, T);
        const double tau = integratedAutocorrelationTime({x});
        const std::size_t L = blockLength(tau, T);
        std::vector<double> means;
        for (int r = 0; r < 300; ++r)
        {
            const std::vector<double> w = movingBlockWeights(T, L, rng);
            double s = 0, n = 0;
            for (std::size_t t = 0; t < T; ++t)
            {
                s += w[t]*x[t];
                n += w[t];
            }
            means.push_back(s/n);
        }
        const double sd = sampleStdDev(means);
        bootVar += sd*sd/nSeries;
        naiveVar += sampleStdDev(x)*sampleStdDev(x)/double(T)/nSeries;
    }
    const double exact = analyticVarianceOfMean(rho, T);
    std::printf("AR(1) rho %.1f, T %zu: bootstrap SE / analytic %.3f, naive "
                "SE / analytic %.3f\n", rho, T, std::sqrt(bootVar/exact),
                std::sqrt(naiveVar/exact));
    // L = 3 tau_int: low by about tau/(2L) = 1/6 in variance, 9 % in SE
    EXPECT_GT(std::sqrt(bootVar/exact), 0.85);
    EXPECT_LT(std::sqrt(bootVar/exact), 1.05);
    EXPECT_LT(std::sqrt(naiveVar/exact), 0.5);
}


TEST(TimeSeries, MovingBlocksAndHelpersByHand)
{
    std::mt19937_64 rng(3);
    for (int r = 0; r < 50; ++r)
    {
        const std::vector<double> w = movingBlockWeights(10, 3, rng);
        double sum = 0;
        for (double v : w) sum += v;
        EXPECT_EQ(sum, 12);          // ceil(10/3) = 4 blocks of 3
    }
    // L = 1: each sample drawn with replacement, n draws
    const std::vector<double> w1 = movingBlockWeights(7, 1, rng);
    double s1 = 0;
    for (double v : w1) s1 += v;
    EXPECT_EQ(s1, 7);
    EXPECT_THROW(movingBlockWeights(5, 6, rng), std::invalid_argument);
    EXPECT_THROW(movingBlockWeights(5, 0, rng), std::invalid_argument);
    EXPECT_EQ(blockLength(0.3, 50), 1u);     // ceil(0.9)
    EXPECT_EQ(blockLength(2.2, 50), 7u);     // ceil(6.6)
    EXPECT_EQ(blockLength(40, 50), 25u);     // at most half
    EXPECT_NEAR(sampleStdDev({1, 2, 3, 4}), std::sqrt(5.0/3.0), 1e-15);
    EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.5), 2.5);
    EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0), 1);
    EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 1), 4);
    EXPECT_TRUE(std::isnan(quantile({}, 0.5)));
}
