// The paper's fitting protocol (paperProtocol.hpp, demCore fit --protocol
// paper): on synthetic runs made by the rheology core plus noise it recovers
// the coefficients within tolerances derived from the noise, one I* per
// rotation rate and I* = c Omega; its f_c step uses the mu_o of step 1
// (a recovered exactly by hand); the outputs name the protocol; a wrong
// protocol name is refused by the CLI and the campaign reader with the
// option (key), the value and the allowed values.
#include "campaign/campaign.hpp"
#include "io/coefficientDictionary.hpp"
#include "io/fitOutput.hpp"
#include "fit/paperProtocol.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

using namespace demcore::calibration;
namespace rh = granular::rheology;
namespace fs = std::filesystem;

namespace
{

using C = rh::Coefficients;

// A CgResult whose cells are given points (one row, r and z irrelevant):
// I, p*, pg*, Bo set directly, so each subset can sit where the paper's
// neglects hold
struct PointRun
{
    CgResult cg;
    PointRun(double rotationRate, bool wet)
    {
        cg.material = rh::MaterialProperties::paper(wet ? 0.1 : 0.0);
        cg.surfaceTension = wet ? 0.1 : 0.0;
        cg.rotationRate = rotationRate;
        cg.nz = 1;
        cg.z = {0.02};
    }
    void add(const rh::DimensionlessState& s, double mu, bool centre)
    {
        cg.r.push_back(0.05 + 1e-6*double(cg.r.size()));
        cg.I.push_back(s.I);
        cg.p.push_back(100);
        cg.mu.push_back(mu);
        cg.pStar.push_back(s.pStar);
        cg.pgStar.push_back(s.pgStar);
        cg.Bo.push_back(s.Bo);
        cg.etaStar.push_back(std::numeric_limits<double>::quiet_NaN());
        cg.included.push_back(1);
        cg.bandCentre.push_back(centre);
        cg.criticalState.push_back(1);
        cg.nr = cg.r.size();
    }
};

C truth()
{
    C c;                    // beta, pStar_o stay at the paper's values
    c.mu_o = 0.17;          // not the paper's 0.15 nor 0.16
    c.mu_inf = 0.45;
    c.I_o = 0.05;
    c.aPrime = 0.6;
    c.pgStar_o = 3.0;
    c.alpha_1 = 0.55;
    c.a = 1.2;
    return c;
}

constexpr double IStarPerRate = 4e-3;       // I* = 4e-3 Omega [rev/s]
const double dryRates[] = {0.00025, 0.0005, 0.001, 0.002};
constexpr double wetRate = 1e-8;            // I* = 4e-11: f_q = 1 there
constexpr double pStarPerPgStar = 7.9e-4;   // the paper's rho d^2 g / k

double muOf(C c, double rate, const rh::DimensionlessState& s)
{
    c.IStar = IStarPerRate*rate;
    return rh::frictionCoefficient(s, c, rh::Corrections());
}

// The subsets, each where the factors its step neglects are 1 within
// 1e-5 (checked by neglectsHold):
//   dry centre, bulk (step 1): pg* in [40, 110] (f_g - 1 ~ 1e-6),
//     I >= 2e-3 >= 250 I* (f_q = 1), p* = 7.9e-4 pg* < 0.09 (f_p fixed);
//   dry centre, near the surface (step 3): pg* in [0.05, 9.9] (below the
//     bulk's pg* >= 10);
//   dry critical, slow (step 4): I in [I*/20, 50 I*], pg* in [10, 100];
//   wet centre (steps 2 and 3): p* = 1e-13 (f_p = 1), I in [1e-8, 1e-7]
//     (mu_I = mu_o within 4e-6, f_q = 1 at Omega = 1e-8 rev/s), Bo in
//     [0.3, 3], pg* in [40, 200] (bulk) or [0.05, 9.9]
std::vector<CgResult> campaign(double noise, unsigned seed)
{
    const C c = truth();
    std::mt19937 gen(seed);
    std::normal_distribution<double> N(0, 1);
    std::uniform_real_distribution<double> U(0, 1);
    auto logU = [&](double a, double b) { return a*std::pow(b/a, U(gen)); };
    std::vector<CgResult> runs;
    auto put = [&](PointRun& run, rh::DimensionlessState s, bool centre)
    {
        run.add(s, muOf(c, run.cg.rotationRate, s)*(1 + noise*N(gen)),
                centre);
    };
    for (double rate : dryRates)
    {
        PointRun run(rate, false);
        const double IStar = IStarPerRate*rate;
        for (int k = 0; k < 250; ++k)
        {
            rh::DimensionlessState s;
            s.I = logU(2e-3, 1);
            s.pgStar = k < 150 ? logU(40, 110) : logU(0.05, 9.9);
            s.pStar = pStarPerPgStar*s.pgStar;
            put(run, s, true);
        }
        for (int k = 0; k < 150; ++k)
        {
            rh::DimensionlessState s;
            s.I = logU(IStar/20, 50*IStar);
            s.pgStar = logU(10, 100);
            s.pStar = pStarPerPgStar*s.pgStar;
            put(run, s, false);
        }
        runs.push_back(run.cg);
    }
    for (int w = 0; w < 2; ++w)
    {
        PointRun run(wetRate, true);
        for (int k = 0; k < 250; ++k)
        {
            rh::DimensionlessState s;
            s.I = logU(1e-8, 1e-7);
            s.pgStar = k < 150 ? logU(40, 200) : logU(0.05, 9.9);
            s.pStar = 1e-13;
            s.Bo = logU(0.3, 3);
            put(run, s, true);
        }
        runs.push_back(run.cg);
    }
    return runs;
}

// The largest |factor - 1| a step neglects on the data of that step
double neglectsHold(const std::vector<CgResult>& runs)
{
    const C c = truth();
    double worst = 0;
    for (const FitPoint& p : fitPoints(runs))
    {
        C ci = c;
        ci.IStar = IStarPerRate*runs[p.run].rotationRate;
        if (p.centre)                                     // f_q, steps 1-3
            worst = std::max(worst, 1 - rh::creepCorrection(p.I, ci));
        if (p.centre && p.pgStar >= 10)                   // f_g, steps 1-2
            worst = std::max(worst, 1 - rh::smallPressureCorrection(p.pgStar, c));
        if (!p.dry)                                       // f_p, mu_I, step 2
        {
            worst = std::max(worst, 1 - rh::softnessCorrection(p.pStar, c));
            worst = std::max(worst, rh::inertialFriction(p.I, c)/c.mu_o - 1);
        }
    }
    return worst;
}

const CoefficientEstimate& estimate(const FitReport& rep, double C::* m)
{
    for (std::size_t k = 0; k < rh::nCoefficientKeys; ++k)
        if (rh::coefficientKeys()[k].member == m) return rep.estimates[k];
    throw std::logic_error("key");
}

const StageResult& stage(const FitReport& rep, const std::string& name)
{
    for (const StageResult& s : rep.stages)
        if (s.name == name) return s;
    throw std::logic_error("no stage " + name);
}

} // namespace


TEST(PaperProtocol, SyntheticDataWhereItsNeglectsHold)
{
    const std::vector<CgResult> noiseless = campaign(0, 1);
    ASSERT_LT(neglectsHold(noiseless), 1e-5);

    // exact data: every step recovers its coefficients (the neglects leave
    // at most ~1e-5 relative)
    {
        FitReport rep = fitPaperProtocol(noiseless);
        const C c = truth();
        for (std::size_t k = 0; k < rh::nCoefficientKeys; ++k)
        {
            const rh::CoefficientKey& key = rh::coefficientKeys()[k];
            if (key.member == &C::beta || key.member == &C::pStar_o
             || key.member == &C::IStar)
                continue;
            EXPECT_TRUE(rep.estimates[k].fitted) << key.key;
            EXPECT_NEAR(rep.coefficients.*(key.member), c.*(key.member),
                        1e-4*c.*(key.member)) << key.key;
        }
        ASSERT_EQ(rep.creepPerRate.size(), 4u);
        for (std::size_t g = 0; g < 4; ++g)
        {
            EXPECT_DOUBLE_EQ(rep.creepPerRate[g].rotationRate, dryRates[g]);
            EXPECT_NEAR(rep.creepPerRate[g].IStar, IStarPerRate*dryRates[g],
                        1e-4*IStarPerRate*dryRates[g]);
        }
    }

    // relative noise eps on mu: each step's estimate lies within 4 of its
    // standard errors, widened by what the earlier steps' errors carry in.
    // a = (mu/mu_o - 1)/Bo moves by (1/Bo + a) times the relative error of
    // mu_o (Bo >= 0.3). The data of f_g, mu/(mu_I f_p f_c), and of f_q,
    // mu/(mu_I f_p f_g), move by the relative errors of mu_I (at most those
    // of mu_o plus mu_inf) and of f_c (at most that of a); a uniform
    // relative shift of their data moves aPrime, pgStar_o, alpha_1, I* by
    // at most 4.2 times as much (relative) on these data (a separate
    // least-squares check), 10 bounds it
    const double eps = 1e-3;
    const std::vector<CgResult> runs = campaign(eps, 2017);
    const FitReport rep = fitPaperProtocol(runs);
    EXPECT_EQ(rep.protocol, "paper");
    const C c = truth();
    const double relMuO = estimate(rep, &C::mu_o).stdError/c.mu_o;
    const double relMuI = relMuO
                        + estimate(rep, &C::mu_inf).stdError/c.mu_inf;
    const double relA = estimate(rep, &C::a).stdError/c.a;
    for (std::size_t k = 0; k < rh::nCoefficientKeys; ++k)
    {
        const rh::CoefficientKey& key = rh::coefficientKeys()[k];
        const CoefficientEstimate& e = rep.estimates[k];
        if (key.member == &C::beta || key.member == &C::pStar_o)
        {
            EXPECT_FALSE(e.fitted) << key.key << ": p* < 0.09, f_p fixed";
            continue;
        }
        if (key.member == &C::IStar) continue;       // per rate, below
        ASSERT_TRUE(e.fitted) << key.key;
        const double want = c.*(key.member);
        double carried = 0;
        if (key.member == &C::a)
            carried = (1/0.3 + c.a)*relMuO;
        if (e.stage == "f_g" || e.stage == "f_q")
            carried = 10*(relMuI + relA)*std::abs(want);
        const double tol = 4*std::hypot(e.stdError, carried);
        std::printf("%-9s true %-10.4g fit %-10.4g +- %-9.3g (%zu points, %s)"
                    " dev/se %6.2f  tol %.3g\n", key.key, want, e.value,
                    e.stdError, e.nPoints, e.stage.c_str(),
                    (e.value - want)/e.stdError, tol);
        EXPECT_GT(e.stdError, 0) << key.key;
        EXPECT_LT(e.stdError, 100*eps*want) << key.key;
        EXPECT_LT(std::abs(e.value - want), tol) << key.key;
    }
    // one I* per rate (ascending), alpha_1 shared; the dictionary's IStar
    // is that of the slowest rate
    ASSERT_EQ(rep.creepPerRate.size(), 4u);
    EXPECT_EQ(rep.coefficients.IStar, rep.creepPerRate.front().IStar);
    for (std::size_t g = 0; g < 4; ++g)
    {
        const RateCreepFit& r = rep.creepPerRate[g];
        const double want = IStarPerRate*dryRates[g];
        std::printf("Omega %-8g I* true %-9.4g fit %-9.4g +- %-9.3g (%zu "
                    "points)\n", r.rotationRate, want, r.IStar, r.seIStar,
                    r.nPoints);
        EXPECT_TRUE(r.fitted);
        std::size_t want4 = 0;          // critical (centre too), p* > 0.003
        for (const FitPoint& p : fitPoints({runs[g]}))
            want4 += p.critical && p.pStar > 0.003;
        EXPECT_EQ(r.nPoints, want4);
        EXPECT_LT(std::abs(r.IStar - want),
                  4*std::hypot(r.seIStar, 10*(relMuI + relA)*want));
        EXPECT_DOUBLE_EQ(r.alpha_1, rep.coefficients.alpha_1);
        if (g > 0) EXPECT_GT(r.rotationRate, rep.creepPerRate[g - 1].rotationRate);
    }
    // I* = c Omega^s with s = 1, c = b = 4e-3
    const RateScalingFit& s = rep.IStarScaling;
    ASSERT_TRUE(s.powerFitted) << s.message;
    ASSERT_TRUE(s.linearFitted) << s.message;
    std::printf("I* = c Omega^s: c %.4g +- %.3g, s %.4f +- %.3g; b %.4g +- "
                "%.3g\n", s.c, s.seC, s.s, s.seS, s.b, s.seB);
    EXPECT_LT(std::abs(s.s - 1), 4*s.seS + 1e-3);
    EXPECT_LT(std::abs(s.b - IStarPerRate), 4*s.seB + 1e-3*IStarPerRate);
    EXPECT_LT(std::abs(s.c - IStarPerRate), 4*s.seC + 1e-2*IStarPerRate);
    // the stages in the paper's order, their data as the paper plots them
    ASSERT_EQ(rep.stages.size(), 4u);
    EXPECT_EQ(rep.stages[0].name, "mu_I");
    EXPECT_EQ(rep.stages[1].name, "f_c");
    EXPECT_EQ(rep.stages[2].name, "f_g");
    EXPECT_EQ(rep.stages[3].name, "f_q");
    EXPECT_EQ(stage(rep, "mu_I").nPoints, 4u*150);   // dry bulk centre
    EXPECT_EQ(stage(rep, "f_c").nPoints, 2u*150);    // wet bulk centre
    EXPECT_EQ(stage(rep, "f_g").nPoints, 6u*250);    // dry and wet centre
    for (const StageResult& st : rep.stages)
        std::printf("  stage %s: %s\n", st.name.c_str(), st.message.c_str());
}


TEST(PaperProtocol, FcStepUsesTheMuOOfStepOne)
{
    // by hand: dry bulk centre mu = mu_I(I) f_p(p*) exactly with mu_o =
    // 0.18; wet bulk centre mu = 0.18 (1 + 1.3 Bo) exactly. Step 1 gives
    // mu_o = 0.18, step 2 a = 1.3 exactly; with the paper's fixed 0.15 it
    // would give a = (1.2 (1 + 1.3 Bo) - 1)/Bo = 1.56 + 0.2/Bo instead
    C c;
    c.mu_o = 0.18;
    PointRun dry(0.01, false), wet(0.01, true);
    rh::Corrections fp = rh::Corrections::none();
    fp.softness = true;
    for (int k = 0; k < 40; ++k)
    {
        rh::DimensionlessState s;
        s.I = 1e-3*std::pow(1000.0, k/39.0);
        s.pgStar = 20 + k;
        s.pStar = pStarPerPgStar*s.pgStar;
        dry.add(s, rh::frictionCoefficient(s, c, fp), true);
        rh::DimensionlessState w;
        w.I = 1e-3;
        w.pgStar = 20;
        w.Bo = 0.1*(k + 1);
        wet.add(w, 0.18*(1 + 1.3*w.Bo), true);
    }
    const FitReport rep = fitPaperProtocol({dry.cg, wet.cg});
    EXPECT_NEAR(rep.coefficients.mu_o, 0.18, 1e-9);
    EXPECT_NEAR(rep.coefficients.a, 1.3, 1e-8);
    const CoefficientEstimate& a = estimate(rep, &C::a);
    EXPECT_TRUE(a.fitted);
    EXPECT_EQ(a.stage, "f_c");
    EXPECT_EQ(a.nPoints, 40u);
    // the stage's data are the raw friction over that mu_o
    const StageResult& fc = stage(rep, "f_c");
    ASSERT_EQ(fc.y.size(), 40u);
    for (std::size_t k = 0; k < fc.y.size(); ++k)
    {
        EXPECT_NEAR(fc.y[k], 1 + 1.3*fc.x[k], 1e-12);
    }
}


TEST(PaperProtocol, IStarScalingByHand)
{
    // I* = 5e-3 Omega^1 exactly, three rates: c = b = 5e-3, s = 1
    std::vector<RateCreepFit> r(3);
    const double om[] = {0.001, 0.01, 0.1};
    for (std::size_t k = 0; k < 3; ++k)
    {
        r[k].rotationRate = om[k];
        r[k].fitted = true;
        r[k].IStar = 5e-3*om[k];
        r[k].seIStar = 0.01*r[k].IStar;
    }
    RateScalingFit s = fitRateScaling(r);
    ASSERT_TRUE(s.powerFitted) << s.message;
    ASSERT_TRUE(s.linearFitted) << s.message;
    EXPECT_NEAR(s.c, 5e-3, 1e-9);
    EXPECT_NEAR(s.s, 1, 1e-7);
    EXPECT_NEAR(s.b, 5e-3, 1e-12);
    // errors from the per-rate errors (exact data: chi2 = 0): linear slope
    // weighted by 1/se^2: se_b = 1/sqrt(sum Omega^2/se^2) = 0.01 b/sqrt(3)
    EXPECT_NEAR(s.seB, 0.01*5e-3/std::sqrt(3.0), 1e-9);
    // two rates: the linear slope only, and says why
    r.pop_back();
    s = fitRateScaling(r);
    EXPECT_TRUE(s.linearFitted);
    EXPECT_FALSE(s.powerFitted);
    EXPECT_NE(s.message.find("needs 3 rotation rates, have 2"),
              std::string::npos) << s.message;
}


TEST(PaperProtocol, OutputsNameTheProtocolAndCompareWithTheAppendix)
{
    const std::vector<CgResult> runs = campaign(1e-3, 7);
    FitSettings set;
    set.protocol = "paper";
    const FitReport rep = fitWithProtocol(runs, set);
    EXPECT_EQ(rep.protocol, "paper");
    const std::string dict = coefficientDictionary(rep);
    EXPECT_NE(dict.find("// Fit protocol paper: the paper's Sec. 4 and 5"),
              std::string::npos) << dict;
    EXPECT_NE(dict.find("// I* per rotation rate"), std::string::npos);
    EXPECT_NE(dict.find("//   Omega 0.001 rev/s: I* "), std::string::npos)
        << dict;
    std::ostringstream os;
    printFitSummary(os, rep, {});
    const std::string sum = os.str();
    std::printf("%s", sum.c_str());
    EXPECT_NE(sum.find("paper protocol vs the paper's appendix table"),
              std::string::npos);
    EXPECT_NE(sum.find("I* per rotation rate"), std::string::npos);
    EXPECT_NE(sum.find("IStar@0.01"), std::string::npos);
    // the writers: fit.h5 and the CSV tables, with the per-rate table
    fs::create_directories("paperOut");
    writeFitH5(rep, runs, "paperOut/fit.h5");
    writeFitCsv(rep, "paperOut");
    EXPECT_TRUE(fs::exists("paperOut/fit.h5"));
    std::ifstream in("paperOut/creepPerRate.csv");
    std::string header, line;
    std::getline(in, header);
    EXPECT_EQ(header, "rotationRate,nRuns,nPoints,fitted,IStar,seIStar,"
                      "alpha_1,seAlpha_1,seIStarNaive,seAlpha_1Naive,"
                      "nResamples");
    int rows = 0;
    while (std::getline(in, line)) ++rows;
    EXPECT_EQ(rows, 4);
    EXPECT_TRUE(fs::exists("paperOut/IStarScaling.csv"));
    // the default protocol is the sequential fit, which says so
    const FitReport seq = fitWithProtocol(runs, FitSettings());
    EXPECT_EQ(seq.protocol, "sequential");
    EXPECT_TRUE(seq.creepPerRate.empty());
    EXPECT_NE(coefficientDictionary(seq).find("// Fit protocol sequential"),
              std::string::npos);
    set.protocol = "nonsense";
    EXPECT_THROW(fitWithProtocol(runs, set), std::invalid_argument);
    // wet runs only: mu_I and f_q keep their start values, f_c and f_g are
    // fitted, and the note says so
    const FitReport wet = fitPaperProtocol({runs[4], runs[5]});
    EXPECT_FALSE(estimate(wet, &C::mu_o).fitted);
    EXPECT_FALSE(estimate(wet, &C::IStar).fitted);
    EXPECT_TRUE(estimate(wet, &C::a).fitted);
    EXPECT_TRUE(estimate(wet, &C::aPrime).fitted);
    bool note = false;
    for (const std::string& m : wet.messages)
        note |= m.find("mu_I and f_q keep their start values")
                != std::string::npos;
    EXPECT_TRUE(note);
}


TEST(PaperProtocol, UnknownProtocolRefusedByTheCliAndTheCampaign)
{
    const int rc = std::system((std::string(DEMCORE_CALIBRATE_EXE)
        + " fit some/run --protocol nonsense > badProtocol.txt 2>&1").c_str());
    std::ifstream log("badProtocol.txt");
    const std::string out((std::istreambuf_iterator<char>(log)),
                          std::istreambuf_iterator<char>());
    EXPECT_NE(rc, 0) << out;
    EXPECT_NE(out.find("--protocol 'nonsense' is not a fit protocol: allowed "
                       "sequential, paper"), std::string::npos) << out;

    const std::string file = "badProtocol.toml";
    {
        std::ofstream os(file);
        os << "[campaign]\nbase = \"" GRANULAR_PROJECT_DIR
              "/demCore/cases/tinyCell.toml\"\n"
              "[fit]\nprotocol = \"nonsense\"\n[[runs]]\nname = \"a\"\n";
    }
    try
    {
        loadCampaign(file);
        ADD_FAILURE() << "campaign with protocol = nonsense accepted";
    }
    catch (const std::exception& e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find("badProtocol.toml"), std::string::npos) << m;
        EXPECT_NE(m.find("[fit] protocol = 'nonsense' is not a fit protocol: "
                         "allowed sequential, paper"), std::string::npos) << m;
    }
}
