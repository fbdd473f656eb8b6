// The calibration's bootstrap errors against the spread of independent
// realizations, on synthetic coarse-grained runs whose noise has a known
// correlation in space and time (issue 13, item 1).
//
// A dry shear band (gammaDot Gaussian in r, hydrostatic p) whose mu is the
// paper's law times (1 + 0.03 e), e an AR(1) series in time (rho 0.6 between
// slices, tau_int = 4) of a field smoothed over about two cells in space:
// a point is not independent of its neighbours nor of its next slices.
// Over independent realizations the fitted coefficients scatter by some SD;
// the block bootstrap's mean standard error must match it, while the naive
// covariance error, which takes every cell and slice as independent, is
// several times too small (so the test tells the two apart).
#include "fit/paperProtocol.hpp"
#include "fit/rheologyFit.hpp"
#include "cg/timeSeries.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>

using namespace demcore::calibration;
namespace rh = granular::rheology;

namespace
{

// component offsets of CgTimeSlices (coarseGraining.hpp)
enum { cN = 0, cM = 1, cVol = 4, cDwdr = 6, cContact = 17 };

CgResult syntheticBand
(
    std::mt19937_64& gen,
    std::size_t nSlices,
    const rh::Coefficients& truth = rh::Coefficients()
)
{
    const std::size_t nr = 24, nz = 16;
    CgResult res;
    res.nr = nr;
    res.nz = nz;
    for (std::size_t ir = 0; ir < nr; ++ir) res.r.push_back(0.04 + 0.0025*(ir + 0.5));
    for (std::size_t iz = 0; iz < nz; ++iz) res.z.push_back(0.004 + 0.002*(iz + 0.5));
    res.material = rh::MaterialProperties::paper(0);
    res.settings.excludeRBelow = 0.04;
    res.settings.excludeRAbove = 0.10;
    res.settings.excludeZBelow = 0.0;
    res.settings.excludeZAbove = 0.04;
    res.source = "synthetic";
    const std::size_t cells = nr*nz;
    const rh::MaterialProperties& mat = res.material;

    // the noise: white in space and time, smoothed over ~2 cells, AR(1)
    std::normal_distribution<double> N(0, 1);
    const double rho = 0.4;
    std::vector<double> e(cells, 0.0);
    // white noise smoothed by the weights exp(-(a^2 + b^2)/4) over +-3
    // cells (periodic), scaled to unit variance by sqrt(sum of weights^2)
    auto smoothField = [&]()
    {
        std::vector<double> w(cells), s(cells, 0.0);
        for (double& v : w) v = N(gen);
        double sum2 = 0;
        for (int a = -3; a <= 3; ++a)
            for (int b = -3; b <= 3; ++b) sum2 += std::exp(-(a*a + b*b)/2.0);
        const int NZ = int(nz), NR = int(nr);
        for (int iz = 0; iz < NZ; ++iz)
            for (int ir = 0; ir < NR; ++ir)
            {
                double v = 0;
                for (int a = -3; a <= 3; ++a)
                    for (int b = -3; b <= 3; ++b)
                    {
                        const int jz = (iz + a + NZ) % NZ;
                        const int jr = (ir + b + NR) % NR;
                        v += std::exp(-(a*a + b*b)/4.0)
                            *w[std::size_t(jz*NR + jr)];
                    }
                s[std::size_t(iz*NR + ir)] = v/std::sqrt(sum2);
            }
        return s;
    };
    e = smoothField();
    res.slices.nSlices = nSlices;
    res.slices.cells = cells;
    const std::size_t nc = CgTimeSlices::nComponents;
    res.slices.sums.assign(nSlices*nc*cells, 0.0);
    for (std::size_t q = 0; q < nSlices; ++q)
    {
        if (q > 0)
        {
            const std::vector<double> f = smoothField();
            for (std::size_t c = 0; c < cells; ++c)
                e[c] = rho*e[c] + std::sqrt(1 - rho*rho)*f[c];
        }
        res.slices.nSnapshots.push_back(1);
        res.slices.tFirst.push_back(0.02*q);
        res.slices.tLast.push_back(0.02*q);
        double* S = res.slices.sums.data() + q*nc*cells;
        for (std::size_t iz = 0; iz < nz; ++iz)
            for (std::size_t ir = 0; ir < nr; ++ir)
            {
                const std::size_t c = iz*nr + ir;
                const double r = res.r[ir], z = res.z[iz];
                const double p = 1200*9.81*(0.04 - z) + 2;
                const double gd = 20*std::exp(-0.5*std::pow((r - 0.07)/0.008, 2));
                rh::DimensionlessState st;
                st.I = rh::inertialNumber(
                    rh::ShearRate::fromPaperDefinition(gd), p, mat);
                st.pStar = rh::pressureStiffness(p, mat);
                st.pgStar = rh::pressureGravity(p, mat);
                const double mu = rh::frictionCoefficient(st, truth,
                                                          rh::Corrections())
                                 *(1 + 0.03*e[c]);
                S[cN*cells + c] = 1;
                S[cM*cells + c] = 1000;
                S[cVol*cells + c] = 0.6;
                S[cDwdr*cells + c] = 1000*2*gd/r;   // gammaDot = r/2 dw/dr
                for (int k : {0, 3, 5}) S[(cContact + k)*cells + c] = p;
                S[(cContact + 1)*cells + c] = mu*p;   // sigma_r phi
            }
    }
    std::vector<double> ones(nSlices, 1.0);
    CgResult full = resampleInTime(res, ones);
    full.slices = res.slices;
    return full;
}

using PerKey = std::map<std::string, std::vector<double>>;

//- Each fitted coefficient's value, bootstrap and naive error, by key
void collect(const FitReport& rep, PerKey& value, PerKey& boot, PerKey& naive)
{
    for (std::size_t q = 0; q < rh::nCoefficientKeys; ++q)
    {
        const CoefficientEstimate& e = rep.estimates[q];
        if (!e.fitted) continue;
        const std::string key = rh::coefficientKeys()[q].key;
        value[key].push_back(e.value);
        boot[key].push_back(e.stdErrorBootstrap);
        naive[key].push_back(e.stdErrorNaive);
    }
}

} // namespace


TEST(Uncertainty, BootstrapErrorsMatchTheSpreadOfRealizations)
{
    std::mt19937_64 gen(2026);
    FitSettings set;
    set.pgStarBulk = 3;
    set.resamples = 60;
    set.jointFit = false;
    PerKey value, boot, naive;
    const int nReal = 24;
    double meanTau = 0;
    for (int k = 0; k < nReal; ++k)
    {
        set.bootstrapSeed = 100 + std::uint64_t(k);
        const CgResult run = syntheticBand(gen, 50);
        const FitReport rep = fitRheology({run}, set);
        meanTau += rep.decorrelation.at(0).fields.tauMu/nReal;
        if (k == 0)
        {
            const RunDecorrelation& d = rep.decorrelation.at(0);
            std::printf("synthetic band: block %zu of %zu slices\n",
                        d.blockLength, d.nSlices);
        }
        collect(rep, value, boot, naive);
    }
    // tau_int of mu: the AR(1) rho = 0.4 gives 2.33 slices; 50 slices
    // per run estimate it to about +-30 % (the window's bias undone)
    std::printf("mean tau_int of mu over %d realizations %.2f slices (AR(1) "
                "0.4: 2.33)\n", nReal, meanTau);
    EXPECT_NEAR(meanTau, 2.33, 0.8);
    int checked = 0, naiveTooSmall = 0;
    for (const auto& kv : value)
    {
        if (kv.second.size() < std::size_t(nReal)) continue;   // fitted always
        const std::string& key = kv.first;
        const double sd = sampleStdDev(kv.second);
        double mb = 0, mn = 0;
        for (double v : boot[key]) mb += v/nReal;
        for (double v : naive[key]) mn += v/nReal;
        std::printf("%-9s spread of %d realizations %.4g; mean bootstrap "
                    "error %.4g (ratio %.2f); mean naive error %.4g (ratio "
                    "%.2f)\n", key.c_str(), nReal, sd, mb, mb/sd, mn, mn/sd);
        // 24 realizations know the SD to about 15 %; the bootstrap of 50
        // slices in blocks of 3 tau_int is low by 10-20 % (testTimeSeries)
        // and high where a stage's keys trade against each other (mu_o)
        EXPECT_GT(mb/sd, 0.65) << key;
        EXPECT_LT(mb/sd, 1.8) << key;
        naiveTooSmall += mn/sd < 0.55;
        ++checked;
    }
    EXPECT_GE(checked, 3);
    // the naive errors miss the correlation (the test tells them apart)
    EXPECT_GE(naiveTooSmall, 2);
}


// The paper protocol's errors (issue 13, item 3 with item 1's errors): the
// same realizations fitted by the paper's four steps, every bootstrap
// resample refitted through them. Its bootstrap errors must match the
// spread of the realizations as the default protocol's do, for the
// coefficients and for the per-rate I* (the truth's I* = 3e-2 puts f_q
// between 0.45 and 0.9 in the critical state, so the step is determined),
// while its naive errors (each step's own covariance, the protocol's
// neglects in the residuals) are off by more than the bootstrap's bounds.
TEST(Uncertainty, PaperProtocolBootstrapMatchesTheSpreadOfRealizations)
{
    std::mt19937_64 gen(4711);
    rh::Coefficients truth;
    truth.IStar = 3e-2;
    FitSettings set;
    set.pgStarBulk = 3;
    set.resamples = 60;
    set.protocol = "paper";
    PerKey value, boot, naive;
    std::vector<double> rateIStar, rateBoot, rateNaive;
    const int nReal = 20;
    for (int k = 0; k < nReal; ++k)
    {
        set.bootstrapSeed = 300 + std::uint64_t(k);
        CgResult run = syntheticBand(gen, 50, truth);
        run.rotationRate = 0.04;
        const FitReport rep = fitPaperProtocol({run}, set);
        ASSERT_EQ(rep.protocol, "paper");
        collect(rep, value, boot, naive);
        for (const RateCreepFit& r : rep.creepPerRate)
        {
            if (!r.fitted) continue;
            // the bootstrap replaced the naive error
            EXPECT_GE(r.nResamples, 10u);
            rateIStar.push_back(r.IStar);
            rateBoot.push_back(r.seIStar);
            rateNaive.push_back(r.seIStarNaive);
        }
    }
    int checked = 0, naiveOff = 0;
    auto compare = [&](const std::string& key, const std::vector<double>& v,
                       const std::vector<double>& b,
                       const std::vector<double>& n)
    {
        if (v.size() < std::size_t(nReal)) return;   // fitted always
        const double sd = sampleStdDev(v);
        double mb = 0, mn = 0;
        for (double x : b) mb += x/double(b.size());
        for (double x : n) mn += x/double(n.size());
        std::printf("paper %-12s spread of %d realizations %.4g; mean "
                    "bootstrap error %.4g (ratio %.2f); mean naive %.4g "
                    "(ratio %.2f)\n", key.c_str(), nReal, sd, mb, mb/sd, mn,
                    mn/sd);
        // 20 realizations know the SD to about 16 %
        EXPECT_GT(mb/sd, 0.6) << key;
        EXPECT_LT(mb/sd, 1.8) << key;
        naiveOff += mn/sd < 0.6 || mn/sd > 1.8;
        ++checked;
    };
    for (const auto& kv : value)
    {
        compare(kv.first, kv.second, boot[kv.first], naive[kv.first]);
    }
    compare("I*(0.04/s)", rateIStar, rateBoot, rateNaive);
    EXPECT_GE(checked, 3);
    EXPECT_GE(rateIStar.size(), std::size_t(nReal));
    EXPECT_GE(naiveOff, 1);
}
