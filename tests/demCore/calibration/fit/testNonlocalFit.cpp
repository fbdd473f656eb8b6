// The fit of the nonlocal amplitude A (demCore/calibration/nonlocalFit.hpp)
// against synthetic continua whose answer is known by hand: Brent's method
// on known functions, A recovered from widths made at a known A, the
// bootstrap error propagated through d ln W/d ln A against its closed form,
// the dictionary's nonlocalA block, and the bandfit table's bad input.
// The same fit with the real continuum (granularFoam) on a synthetic
// target: the case test case.nonlocalFit.synthetic.
#include "fit/nonlocalFit.hpp"
#include "campaign/campaignTestSupport.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

using namespace demcore::calibration;

namespace
{

// ln W_i(A) = ln W0_i + s_i ln A: a continuum whose widths grow as A^s_i
struct PowerLawContinuum
{
    std::vector<double> z, W0, s;
    std::size_t calls = 0;

    BandRows operator()(double A, std::size_t) 
    {
        ++calls;
        BandRows b;
        for (std::size_t i = 0; i < z.size(); ++i)
        {
            b.z.push_back(z[i]);
            b.Rc.push_back(0.03);
            b.W.push_back(W0[i]*std::pow(A, s[i]));
        }
        return b;
    }
};

PowerLawContinuum fiveHeights()
{
    PowerLawContinuum c;
    c.z = {0.004, 0.008, 0.012, 0.016, 0.020};
    c.W0 = {0.006, 0.008, 0.010, 0.011, 0.012};
    c.s = {0.5, 0.45, 0.4, 0.35, 0.3};
    return c;
}

std::string tempFile(const std::string& name, const std::string& text)
{
    const std::string path = ::testing::TempDir() + name;
    std::ofstream(path) << text;
    return path;
}

} // namespace


TEST(NonlocalFit, BrentFindsTheMinimumOfKnownFunctions)
{
    // a parabola: the parabolic step is exact
    std::size_t n = 0;
    BrentResult r = brentMinimise
    (
        [&](double x) { ++n; return (x - 0.7)*(x - 0.7) + 2; }, -3, 3, 1e-4, 50
    );
    EXPECT_TRUE(r.converged);
    EXPECT_NEAR(r.x, 0.7, 2e-4);
    EXPECT_NEAR(r.fx, 2, 1e-7);
    EXPECT_EQ(r.evaluations, n);
    EXPECT_LT(n, 12u);

    // not a parabola: cosh has its minimum at 0 (golden and parabolic steps)
    r = brentMinimise([](double x) { return std::cosh(x - 1.3); }, -2, 4, 1e-5, 60);
    EXPECT_TRUE(r.converged);
    EXPECT_NEAR(r.x, 1.3, 1e-4);

    // a minimum at the end of the interval: Brent approaches the bound
    r = brentMinimise([](double x) { return x; }, 0, 1, 1e-3, 60);
    EXPECT_LT(r.x, 0.005);

    // an evaluation budget is respected and reported
    r = brentMinimise([](double x) { return std::cosh(x); }, -5, 3, 1e-9, 4);
    EXPECT_FALSE(r.converged);
    EXPECT_EQ(r.evaluations, 4u);

    EXPECT_THROW(brentMinimise([](double x) { return x; }, 1, 0, 1e-3, 10),
                 std::invalid_argument);
}


TEST(NonlocalFit, RecoversTheAOfItsOwnWidths)
{
    // target: the continuum's own widths at A = 0.27, so the objective's
    // minimum (zero) is there
    PowerLawContinuum c = fiveHeights();
    const double Atrue = 0.27;
    const BandRows target = c(Atrue, 0);
    NonlocalFitSettings set;
    set.tolLnA = 0.01;
    const NonlocalFitResult fit = fitNonlocalA
    (
        target, {}, [&](double A, std::size_t k) { return c(A, k); }, set
    );
    EXPECT_TRUE(fit.converged);
    EXPECT_NEAR(std::log(fit.A), std::log(Atrue), 0.02);
    EXPECT_NEAR(fit.best.objective, 0, 1e-5);
    EXPECT_EQ(fit.best.nHeights, 5u);
    // the two extra runs of the slope, and the slope itself: exactly s_i
    EXPECT_EQ(fit.evaluations.size(), fit.brentEvaluations + 2);
    for (std::size_t i = 0; i < 5; ++i)
    {
        EXPECT_NEAR(fit.slope[i], c.s[i], 1e-9);
    }
    // no resamples: no error, said so
    EXPECT_TRUE(std::isnan(fit.seA));
    EXPECT_NE(fit.errorMethod.find("not estimated"), std::string::npos);
}


TEST(NonlocalFit, BootstrapErrorPropagatedThroughTheSlope)
{
    // Every resample moves every DEM width by the same factor exp(eps_b).
    // With s_i the slopes, delta ln A = sum s_i eps_b / sum s_i^2, so the
    // error is A sd(eps) sum s_i / sum s_i^2 (hand computation below).
    PowerLawContinuum c = fiveHeights();
    const double Atrue = 0.4;
    const BandRows target = c(Atrue, 0);
    const std::vector<double> eps = {0.05, -0.03, 0.01, -0.07, 0.04, 0.0, 0.02};
    std::vector<BandRows> resamples;
    for (double e : eps)
    {
        BandRows b = target;
        for (double& w : b.W) w *= std::exp(e);
        resamples.push_back(b);
    }
    // a resample with a height not fitted is left out
    BandRows broken = target;
    broken.W[2] = std::nan("");
    resamples.push_back(broken);

    const NonlocalFitResult fit = fitNonlocalA
    (
        target, resamples, [&](double A, std::size_t k) { return c(A, k); },
        NonlocalFitSettings()
    );
    double mean = 0;
    for (double e : eps) mean += e;
    mean /= double(eps.size());
    double var = 0;
    for (double e : eps) var += (e - mean)*(e - mean);
    const double sdEps = std::sqrt(var/double(eps.size() - 1));
    double sumS = 0, sumS2 = 0;
    for (double s : c.s)
    {
        sumS += s;
        sumS2 += s*s;
    }
    EXPECT_EQ(fit.resamplesUsed, eps.size());
    EXPECT_EQ(fit.resamplesTotal, eps.size() + 1);
    EXPECT_NEAR(fit.seA, fit.A*sdEps*sumS/sumS2, 1e-6*fit.A);
    // the target is exact: the residuals' error is zero
    EXPECT_NEAR(fit.seAMisfit, 0, 1e-3*fit.A);
}


TEST(NonlocalFit, MisfitComparesAtTheTargetHeights)
{
    BandRows target;
    target.z = {0.005, 0.010, 0.015, 0.030};
    target.Rc = {0.030, 0.029, 0.028, 0.027};
    target.W = {0.004, 0.005, 0.006, 0.007};
    BandRows cont;
    cont.z = {0.004, 0.012, 0.020};
    cont.Rc = {0.031, 0.029, 0.027};
    cont.W = {0.004, 0.006, 0.008};
    // z = 0.005: W = 0.004 + 0.002/8 = 0.00425; 0.010: 0.0055; 0.015: 0.00675;
    // 0.030 outside the continuum's range
    const WidthMisfit m = widthMisfit(target, cont, 0.75);
    EXPECT_EQ(m.nHeights, 3u);
    EXPECT_TRUE(std::isnan(m.logRatio[3]));
    const double r0 = 0.00425/0.004, r1 = 0.0055/0.005, r2 = 0.00675/0.006;
    EXPECT_NEAR(m.logRatio[1], std::log(r1), 1e-12);
    EXPECT_NEAR(m.objective, (std::log(r0)*std::log(r0) + std::log(r1)*std::log(r1)
                              + std::log(r2)*std::log(r2))/3, 1e-12);
    EXPECT_NEAR(m.maxRatio, r2, 1e-12);
    EXPECT_NEAR(m.minRatio, r0, 1e-12);
    EXPECT_NEAR(m.maxAbsRatioMinus1, r2 - 1, 1e-12);
    // R_c at 0.005: 0.031 - 0.002/8 = 0.03075 (0.00075 off); at 0.015:
    // 0.029 - 0.002*3/8 = 0.02825 (0.00025); at 0.010: 0.0295 (0.0005)
    EXPECT_NEAR(m.maxAbsDeltaRc, 0.00075, 1e-12);
    // 3 of 4 heights is below a coverage of 0.8: an error naming the counts
    try
    {
        widthMisfit(target, cont, 0.8);
        FAIL() << "no error";
    }
    catch (const std::runtime_error& e)
    {
        EXPECT_NE(std::string(e.what()).find("cover 3 of the target's 4 heights"),
                  std::string::npos) << e.what();
    }
}


TEST(NonlocalFit, DictionaryGetsNonlocalANextToTheCoefficients)
{
    const std::string dict =
        "FoamFile { version 2.0; format ascii; class dictionary; object x; }\n"
        "mu_o        0.16;  // +- 0.01\n"
        "aPrime      0.75;  // fixed\n"
        "a           1.47;  // fixed\n"
        "\n// Notes:\n//   something\n";
    NonlocalFitResult fit;
    fit.A = 0.2468;
    fit.seA = 0.0123;
    fit.errorMethod = "bootstrap";
    const std::string once = withNonlocalCoefficients(dict, fit, 20, {"from run X"});
    const std::size_t aLine = once.find("a           1.47;");
    const std::size_t tag = once.find("// nonlocal fluidity (demCore fitnonlocal)");
    const std::size_t key = once.find("nonlocalA   0.2468;");
    const std::size_t xi = once.find("xiMax       20;");
    ASSERT_NE(key, std::string::npos) << once;
    ASSERT_NE(xi, std::string::npos) << once;
    EXPECT_LT(aLine, tag);
    EXPECT_LT(tag, key);
    EXPECT_LT(key, xi);
    EXPECT_LT(xi, once.find("// Notes:"));
    EXPECT_NE(once.find("+- 0.0123 (bootstrap)"), std::string::npos) << once;
    EXPECT_NE(once.find("//   from run X"), std::string::npos) << once;

    // a second fit replaces the first: one nonlocalA line, the new value
    fit.A = 0.3;
    const std::string twice = withNonlocalCoefficients(once, fit, 15, {"from run Y"});
    EXPECT_EQ(twice.find("0.2468"), std::string::npos) << twice;
    EXPECT_EQ(twice.find("from run X"), std::string::npos) << twice;
    EXPECT_NE(twice.find("nonlocalA   0.3;"), std::string::npos) << twice;
    EXPECT_EQ(twice.find("nonlocalA"), twice.rfind("nonlocalA   0.3;")) << twice;
    EXPECT_NE(twice.find("xiMax       15;"), std::string::npos) << twice;
    // and without the block the input is back
    EXPECT_EQ(withoutNonlocalCoefficients(twice), dict);

    EXPECT_THROW(withNonlocalCoefficients("mu_o 0.16;\n", fit, 20, {}),
                 std::runtime_error);
}


TEST(NonlocalFit, BandfitTableBadInputIsNamed)
{
    const std::string good = tempFile("nlfGood.csv",
        "z,A,B,Rc,W\n0.02,0.5,0.5,0.03,0.006\n0.01,0.5,0.5,0.031,0.004\n");
    const BandRows b = readBandfitCsv(good);
    ASSERT_EQ(b.size(), 2u);
    EXPECT_DOUBLE_EQ(b.z[0], 0.01);     // sorted by z
    EXPECT_DOUBLE_EQ(b.W[1], 0.006);

    auto message = [](const std::string& path)
    {
        try
        {
            readBandfitCsv(path);
        }
        catch (const std::runtime_error& e)
        {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    const std::string noW = tempFile("nlfNoW.csv", "z,Rc\n0.01,0.03\n");
    EXPECT_NE(message(noW).find("no column 'W'"), std::string::npos) << message(noW);
    const std::string text = tempFile("nlfText.csv", "z,Rc,W\n0.01,0.03,wide\n");
    EXPECT_NE(message(text).find("line 2: 'wide' is not a finite number (column W)"),
              std::string::npos) << message(text);
    const std::string neg = tempFile("nlfNeg.csv", "z,Rc,W\n0.01,0.03,-1\n");
    EXPECT_NE(message(neg).find("is not > 0"), std::string::npos) << message(neg);
    EXPECT_NE(message(::testing::TempDir() + "nlfMissing.csv").find("cannot open"),
              std::string::npos);
}


TEST(NonlocalFit, CommandBadInputIsNamed)
{
    // the command's own checks, before any continuum run: no continuum
    // found, a bad A interval, a failing continuum, a continuum writing a
    // table without W; the dictionary is left unchanged each time
    const std::string exe = DEMCORE_CALIBRATE_EXE;
    const std::string cg = std::string(GRANULAR_PROJECT_DIR)
                         + "/tests/cases/nonlocalFitData/quickDry.cg.h5";
    const std::string dict = tempFile("nlfDict",
        "mu_o 0.16;\naPrime 0.75;\na 1.47;\n");
    const std::string work = ::testing::TempDir() + "nlfWork";
    auto run = [&](const std::string& args, int& rc)
    {
        return campaignTest::shell(exe + " fitnonlocal " + cg + " --coefficients "
                                   + dict + " --work " + work + " " + args + " 2>&1", rc);
    };
    int rc = 0;
    std::string out = campaignTest::shell("env -u GRANULAR_PROJECT " + exe
        + " fitnonlocal " + cg + " --coefficients " + dict + " 2>&1", rc);
    EXPECT_NE(rc, 0);
    EXPECT_NE(out.find("GRANULAR_PROJECT is not set"), std::string::npos) << out;
    EXPECT_NE(out.find("give --continuum COMMAND"), std::string::npos) << out;

    out = run("--continuum true --a-range 0.5 0.1", rc);
    EXPECT_NE(rc, 0);
    EXPECT_NE(out.find("--a-range 0.5 0.1: need 0 < A_min < A_max <= 10"),
              std::string::npos) << out;

    out = run("--continuum false", rc);
    EXPECT_NE(rc, 0);
    EXPECT_NE(out.find("continuum run 0 (A = "), std::string::npos) << out;
    EXPECT_NE(out.find("failed (exit"), std::string::npos) << out;
    EXPECT_NE(out.find("log.continuum"), std::string::npos) << out;

    // a "continuum" that writes a table without W (it gets -o PATH last)
    const std::string script = tempFile("nlfBadContinuum.sh",
        "#!/bin/sh\nfor a; do out=$a; done\nprintf 'z,Rc\\n0.01,0.03\\n' > \"$out\"\n");
    out = run("--continuum 'sh " + script + "'", rc);
    EXPECT_NE(rc, 0);
    EXPECT_NE(out.find("no column 'W'"), std::string::npos) << out;

    std::ifstream is(dict);
    const std::string after((std::istreambuf_iterator<char>(is)),
                            std::istreambuf_iterator<char>());
    EXPECT_EQ(after, "mu_o 0.16;\naPrime 0.75;\na 1.47;\n");
}
