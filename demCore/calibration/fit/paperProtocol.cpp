#include "fit/paperProtocol.hpp"
#include "demcore/io/Hdf5File.hpp"
#include "fit/levenbergMarquardt.hpp"
#include "cg/timeSeries.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

namespace demcore
{
namespace calibration
{

namespace
{

using C = rh::Coefficients;

// The Omega of the paper's own runs (Sec. 2, Table 1), at which its
// appendix I* was fitted [rev/s]
constexpr double paperRotationRate = 0.01;

std::string str(double v)
{
    std::ostringstream os;
    os.precision(4);
    os << v;
    return os.str();
}

rh::DimensionlessState stateOf(const FitPoint& p)
{
    rh::DimensionlessState s;
    s.I = p.I;
    s.pStar = p.pStar;
    s.pgStar = p.pgStar;
    s.Bo = p.Bo;
    return s;
}

//- mu_I(I) times the factors switched on, from the core
double muIWith(const C& c, const FitPoint& p, bool softness,
               bool smallPressure, bool cohesion)
{
    rh::Corrections on = rh::Corrections::none();
    on.softness = softness;
    on.smallPressure = smallPressure;
    on.cohesion = cohesion;
    return rh::frictionCoefficient(stateOf(p), c, on);
}

// The points of one rotation rate in step 4
struct RateGroup
{
    double rate = 0;
    std::vector<std::size_t> idx;     // into the step's data
    std::set<std::size_t> runs;
};

//- Step 4: one I* per rotation rate, alpha_1 shared, fitted jointly; fills
//  rep.creepPerRate, the f_q stage, alpha_1 and IStar
//- Two rotation rates [rev/s] the same rate (to round-off)
bool sameRate(double a, double b)
{
    return std::abs(a - b) <= 1e-9*std::max(a, b);
}


void creepPerRate
(
    FitReport& rep,
    const std::vector<CgResult>& runs,
    const FitSettings& set
)
{
    StageResult sr;
    sr.name = "f_q";
    sr.formula = "mu / (mu_I(I) f_p(p*) f_g(pg*)) = f_q(I; alpha_1, "
                 "I*(Omega)), one I* per rotation rate";
    const C base = rep.coefficients;
    std::vector<RateGroup> groups;
    for (const FitPoint& p : rep.points)
    {
        if (!(p.dry && p.critical && p.pStar > set.pStarCreepMin))
        {
            continue;
        }
        double y;
        try
        {
            y = p.mu/muIWith(base, p, true, true, true);
        }
        catch (const std::domain_error&)
        {
            continue;   // outside f_p's range
        }
        if (!std::isfinite(y))
        {
            continue;
        }
        const double rate = p.run < runs.size()
                          ? std::abs(runs[p.run].rotationRate) : 0.0;
        auto g = std::find_if(groups.begin(), groups.end(),
            [rate](const RateGroup& q) { return sameRate(q.rate, rate); });
        if (g == groups.end())
        {
            groups.push_back(RateGroup{rate, {}, {}});
            g = groups.end() - 1;
        }
        g->idx.push_back(sr.x.size());
        g->runs.insert(p.run);
        sr.x.push_back(p.I);
        sr.y.push_back(y);
        sr.run.push_back(p.run);
    }
    std::sort(groups.begin(), groups.end(),
              [](const RateGroup& a, const RateGroup& b)
              { return a.rate < b.rate; });
    std::ostringstream msg;
    // a rate needs minPointsPerParameter points for its I*
    std::vector<RateGroup> used;
    for (const RateGroup& g : groups)
    {
        if (g.idx.size() < set.minPointsPerParameter)
        {
            msg << "Omega = " << str(g.rate) << " rev/s: " << g.idx.size()
                << " points, need " << set.minPointsPerParameter
                << " (left out); ";
        }
        else
        {
            used.push_back(g);
        }
    }
    std::size_t n = 0;
    for (const RateGroup& g : used) n += g.idx.size();
    sr.nPoints = n;
    if (used.empty())
    {
        msg << "no data for this stage: coefficients kept";
        sr.message = msg.str();
        rep.stages.push_back(sr);
        return;
    }

    double loA, hiA, loI, hiI;
    coefficientSearchBounds(&C::alpha_1, loA, hiA);
    coefficientSearchBounds(&C::IStar, loI, hiI);
    // start of each I*: the I of the point nearest f_q(I*) = 1 - 1/e
    std::vector<double> start;
    for (const RateGroup& g : used)
    {
        std::size_t best = g.idx.front();
        for (std::size_t i : g.idx)
        {
            if (std::abs(sr.y[i] - (1 - std::exp(-1.0)))
              < std::abs(sr.y[best] - (1 - std::exp(-1.0))))
            {
                best = i;
            }
        }
        start.push_back(std::min(std::max(sr.x[best], loI), hiI));
    }

    // the candidates, chosen as every stage's (stageCandidates: a
    // bootstrap resample takes the data's choice, a later round of
    // fitWithErrors passes over the ruled-out ones): (alpha_1, I* per
    // rate), then (I* per rate); IStar stands for the per-rate I*
    std::vector<bool> candidates;
    for (const std::vector<double C::*>& keys : stageCandidates(sr.name,
             {{&C::alpha_1, &C::IStar}, {&C::IStar}}, set, msg))
    {
        candidates.push_back(std::find(keys.begin(), keys.end(),
                                       &C::alpha_1) != keys.end());
    }
    bool done = false;
    for (const bool shared : candidates)
    {
        const std::size_t off = shared ? 1 : 0;
        const std::size_t m = used.size() + off;
        const std::string names = shared ? "alpha_1, I* per rate"
                                         : "I* per rate, alpha_1 fixed";
        if (!enoughPointsFor(n, m, set, names, msg))
        {
            continue;
        }
        LmProblem pb;
        pb.nPoints = n;
        pb.lower.resize(static_cast<Eigen::Index>(m));
        pb.upper.resize(static_cast<Eigen::Index>(m));
        Eigen::VectorXd p0(static_cast<Eigen::Index>(m));
        if (shared)
        {
            pb.lower(0) = loA;
            pb.upper(0) = hiA;
            p0(0) = std::min(std::max(base.alpha_1, loA), hiA);
        }
        // CHOICE: each I* is fitted as ln I*. Linear in I*, the first
        // Levenberg-Marquardt step from a start of 1e-4 overshoots below
        // zero, is clamped at the bound 1e-12 where f_q = 1 and every
        // derivative vanishes, and stops there (measured on the standard
        // campaign's dry runs: "singular covariance" at all three rates).
        // The errors are taken back to I* by se(I*) = I* se(ln I*).
        for (std::size_t g = 0; g < used.size(); ++g)
        {
            const Eigen::Index e = static_cast<Eigen::Index>(g + off);
            pb.lower(e) = std::log(loI);
            pb.upper(e) = std::log(hiI);
            p0(e) = std::log(start[g]);
        }
        auto coeffsOf = [&](const Eigen::VectorXd& q, std::size_t g)
        {
            C c = base;
            if (shared) c.alpha_1 = q(0);
            c.IStar = std::exp(q(static_cast<Eigen::Index>(g + off)));
            return c;
        };
        pb.residuals = [&](const Eigen::VectorXd& q, Eigen::VectorXd& r)
        {
            Eigen::Index k = 0;
            for (std::size_t g = 0; g < used.size(); ++g)
            {
                const C c = coeffsOf(q, g);
                for (std::size_t i : used[g].idx)
                {
                    r(k++) = sr.y[i] - rh::creepCorrection(sr.x[i], c);
                }
            }
        };
        LmResult f;
        if (!fitCandidate(pb, p0, names, msg, f))
        {
            continue;
        }
        // back to I*: values, bounds, errors (covariance rows and columns
        // scaled by I*)
        for (std::size_t g = 0; g < used.size(); ++g)
        {
            const Eigen::Index e = static_cast<Eigen::Index>(g + off);
            f.params(e) = std::exp(f.params(e));
            pb.lower(e) = loI;
            pb.upper(e) = hiI;
            f.standardErrors(e) *= f.params(e);
            f.covariance.row(e) *= f.params(e);
            f.covariance.col(e) *= f.params(e);
        }
        std::vector<std::string> what;
        if (shared) what.push_back("alpha_1");
        for (const RateGroup& g : used)
        {
            what.push_back("I* of Omega = " + str(g.rate) + " rev/s");
        }
        std::string why = undeterminedParameters(f, pb, what,
                                                 set.maxRelativeError);
        for (std::size_t g = 0; g < used.size() && why.empty(); ++g)
        {
            why = rh::validate(coeffsOf(f.params, g));
        }
        if (!why.empty())
        {
            msg << "(" << names << ") not determined by the data: " << why
                << "; ";
            continue;
        }
        // CHOICE: the dictionary holds one I*: that of the slowest fitted
        // rate, the one nearest the quasi-static limit (the appendix I* is
        // that of the paper's slowest, 0.01 rev/s). Not the rate with the
        // most points: point counts change between bootstrap resamples and
        // the dictionary's I* would change its rate with them. Every
        // rate's I* is in the table creepPerRate and the scaling of I* with
        // Omega in IStarScaling. (used is sorted by rate.)
        const std::size_t ref = 0;
        for (std::size_t g = 0; g < used.size(); ++g)
        {
            const RateCreepFit rf
            {
                used[g].rate, used[g].idx.size(), used[g].runs.size(), true,
                f.params(static_cast<Eigen::Index>(g + off)),
                f.standardErrors(static_cast<Eigen::Index>(g + off)),
                shared ? f.params(0) : base.alpha_1,
                shared ? f.standardErrors(0) : 0.0
            };
            rep.creepPerRate.push_back(rf);
        }
        const RateCreepFit& r = rep.creepPerRate[ref];
        rep.coefficients.alpha_1 = r.alpha_1;
        rep.coefficients.IStar = r.IStar;
        auto set1 = [&](double C::* mm, double v, double se, std::size_t np)
        {
            CoefficientEstimate& est = rep.estimates[coefficientIndex(mm)];
            est.value = v;
            est.stdError = se;
            est.stdErrorNaive = se;
            est.nPoints = np;
            est.fitted = true;
            est.stage = sr.name;
        };
        if (shared)
        {
            set1(&C::alpha_1, r.alpha_1, r.seAlpha_1, n);
            sr.fitted.push_back("alpha_1");
        }
        set1(&C::IStar, r.IStar, r.seIStar, r.nPoints);
        sr.fitted.push_back("IStar");
        sr.residualStd = std::sqrt(f.residualVariance);
        msg << "fitted (" << names << ") to " << n << " points of "
            << used.size() << " rotation rate(s); IStar is that of Omega = "
            << str(r.rotationRate) << " rev/s (the slowest)";
        done = true;
        break;
    }
    if (!done)
    {
        msg << "nothing fitted: coefficients kept";
    }
    sr.message = msg.str();
    rep.stages.push_back(sr);
    rep.IStarScaling = fitRateScaling(rep.creepPerRate);
}

//- One weighted fit of the scaling, a model linear in its parameters:
//  residuals y - X p with the weighted data y and design matrix X. The
//  parameters (Levenberg-Marquardt), their errors from the per-rate errors,
//  (X^T X)^-1, scaled up by sqrt(chi2/dof) where the scatter is larger
bool scalingFit(const Eigen::VectorXd& y, const Eigen::MatrixXd& X,
                Eigen::VectorXd& p, Eigen::VectorXd& se, std::string& why)
{
    LmProblem pb;
    pb.nPoints = static_cast<std::size_t>(y.size());
    pb.residuals = [&](const Eigen::VectorXd& q, Eigen::VectorXd& r)
    { r = y - X*q; };
    LmResult f;
    try
    {
        // from the linear least-squares solution (a start of 0 would make
        // the scaled basis of the covariance test degenerate)
        f = levenbergMarquardt(pb, X.colPivHouseholderQr().solve(y));
    }
    catch (const std::exception& e)
    {
        why = e.what();
        return false;
    }
    if (!f.covarianceOk)
    {
        why = "undetermined (singular covariance)";
        return false;
    }
    p = f.params;
    const Eigen::MatrixXd cov = (X.transpose()*X).inverse();
    se = cov.diagonal().cwiseSqrt()*std::sqrt(std::max(1.0,
                                                       f.residualVariance));
    return true;
}

} // namespace


const std::vector<std::string>& fitProtocols()
{
    static const std::vector<std::string> p{"sequential", "paper"};
    return p;
}


std::string checkFitProtocol(const std::string& name)
{
    const std::vector<std::string>& p = fitProtocols();
    if (std::find(p.begin(), p.end(), name) != p.end())
    {
        return std::string();
    }
    std::string list;
    for (const std::string& a : p) list += (list.empty() ? "" : ", ") + a;
    return "'" + name + "' is not a fit protocol: allowed " + list;
}


std::string protocolDescription(const std::string& name)
{
    if (name == "paper")
    {
        return "paper: the paper's Sec. 4 and 5 in one pass, mu_I (dry bulk "
               "centre), f_c (raw wet centre friction, mu_o of step 1), f_g "
               "(dry and wet centre), f_q (one I* per rotation rate, alpha_1 "
               "shared)";
    }
    const std::string seq = "sequential: mu_I, f_g, f_c, f_q, repeated "
        "(later passes divide each stage's data by all the other factors)";
    if (name == "sequential + joint")
    {
        return seq + ", then every fitted coefficient refined jointly on all "
                     "their points";
    }
    return seq;
}


FitReport fitWithProtocol
(
    const std::vector<CgResult>& runs,
    const FitSettings& settings
)
{
    const std::string bad = checkFitProtocol(settings.protocol);
    if (!bad.empty())
    {
        throw std::invalid_argument("fit: protocol " + bad);
    }
    if (settings.protocol == "paper")
    {
        return fitPaperProtocol(runs, settings);
    }
    return fitRheology(runs, settings);
}


FitReport fitPaperProtocolOnce
(
    const std::vector<CgResult>& runs,
    const FitSettings& set
)
{
    // the frame: the points and start estimates (the sequential stages
    // without passes), no joint fit
    FitSettings frame = set;
    frame.nPasses = 0;
    frame.jointFit = false;
    FitReport rep = fitSequentialOnce(runs, frame);
    rep.protocol = "paper";
    // fitSequential's note for data without dry runs names its own
    // sequence; here f_g is fitted on the wet centre data as well
    for (std::string& m : rep.messages)
    {
        if (m.rfind("no dry run", 0) == 0)
        {
            m = "no dry run (sigma = 0): mu_I and f_q keep their start "
                "values; f_c and f_g are fitted with them";
        }
    }

    const double pgBulk = set.pgStarBulk;
    double maxPStar = 0;
    for (const FitPoint& p : rep.points)
    {
        if (p.dry && p.centre) maxPStar = std::max(maxPStar, p.pStar);
    }
    const bool fitSoftness = maxPStar >= set.softnessSpan*set.start.pStar_o;

    // 1. mu_I, Fig. local: dry, band centre, bulk
    {
        FitStage st;
        st.name = "mu_I";
        st.select = [pgBulk](const FitPoint& p)
        { return p.dry && p.centre && p.pgStar >= pgBulk; };
        st.x = [](const FitPoint& p) { return p.I; };
        if (fitSoftness)
        {
            st.formula = "mu = mu_I(I) f_p(p*) (dry bulk centre)";
            st.candidates = {{&C::mu_o, &C::mu_inf, &C::I_o, &C::beta,
                              &C::pStar_o},
                             {&C::mu_o, &C::mu_inf, &C::I_o},
                             {&C::mu_o}};
            st.y = [](const C&, const FitPoint& p) { return p.mu; };
            st.model = [](const C& c, const FitPoint& p)
            { return muIWith(c, p, true, false, false); };
        }
        else
        {
            st.formula = "mu / f_p(p*) = mu_I(I) (dry bulk centre)";
            st.candidates = {{&C::mu_o, &C::mu_inf, &C::I_o}, {&C::mu_o}};
            st.y = [](const C& c, const FitPoint& p)
            { return p.mu/rh::softnessCorrection(p.pStar, c); };
            st.model = [](const C& c, const FitPoint& p)
            { return rh::inertialFriction(p.I, c); };
        }
        runFitStage(st, rep.points, set, rep);
    }
    // 2. f_c, Fig. mu_lim: raw friction of the wet centre against Bo.
    // CHOICE: mu_o is the one fitted in step 1, not the paper's fixed 0.15.
    // Sec. 5.1 calls its mu_o "the macroscopic friction coefficient in the
    // high pressure limit", quoting 0.15 from an earlier study of the same
    // system, while its own step 1 (and appendix table) gives 0.16 for that
    // limit; a calibration of other particles or another cell must use its
    // own, and the product mu_I f_c of the model then starts at the same
    // mu_o as f_c's fit. Bulk only (pg* >= pgStarBulk): the paper's line
    // leaves the data at high Bo (low pressure), where f_g acts.
    {
        FitStage st;
        st.name = "f_c";
        st.formula = "mu / mu_o = f_c(Bo) (raw wet bulk centre friction, "
                     "mu_o of step 1)";
        st.candidates = {{&C::a}};
        st.select = [pgBulk](const FitPoint& p)
        { return !p.dry && p.centre && p.pgStar >= pgBulk; };
        st.x = [](const FitPoint& p) { return p.Bo; };
        st.y = [](const C& c, const FitPoint& p) { return p.mu/c.mu_o; };
        st.model = [](const C& c, const FitPoint& p)
        { return rh::cohesionCorrection(p.Bo, c); };
        runFitStage(st, rep.points, set, rep);
    }
    // 3. f_g, Fig. smallprcoh: dry and wet centre, every pg*
    {
        FitStage st;
        st.name = "f_g";
        st.formula = "mu / (mu_I(I) f_p(p*) f_c(Bo)) = f_g(pg*) (dry and wet "
                     "centre)";
        st.candidates = {{&C::aPrime, &C::pgStar_o}, {&C::aPrime}};
        st.select = [](const FitPoint& p) { return p.centre; };
        st.x = [](const FitPoint& p) { return p.pgStar; };
        st.y = [](const C& c, const FitPoint& p)
        { return p.mu/muIWith(c, p, true, false, true); };
        st.model = [](const C& c, const FitPoint& p)
        { return rh::smallPressureCorrection(p.pgStar, c); };
        runFitStage(st, rep.points, set, rep);
    }
    // 4. f_q, Fig. nonlocal: per rotation rate
    creepPerRate(rep, runs, set);
    return rep;
}


FitReport fitPaperProtocol
(
    const std::vector<CgResult>& runs,
    const FitSettings& set
)
{
    // CHOICE: the paper protocol's errors are the block bootstrap's, as
    // the default protocol's: every resample runs the four steps again
    // (with the data's choice of keys), so an error includes what the
    // earlier steps pass on. No joint fit: the protocol is the paper's
    // steps. The per-rate I* get their errors from the same resamples.
    FitSettings s = set;
    s.jointFit = false;
    std::vector<std::vector<RateCreepFit>> perRate(s.resamples);
    const ResampleObserver observe =
        [&perRate](std::size_t r, const FitReport* b)
    {
        if (r < perRate.size())
        {
            perRate[r] = b ? b->creepPerRate : std::vector<RateCreepFit>();
        }
    };
    FitReport rep = fitWithErrors(runs, s, fitPaperProtocolOnce, "paper",
                                  observe);
    if (rep.bootstrap.succeeded >= 10)
    {
        for (RateCreepFit& rf : rep.creepPerRate)
        {
            std::vector<double> is, al;
            for (const std::vector<RateCreepFit>& v : perRate)
            {
                for (const RateCreepFit& q : v)
                {
                    if (q.fitted && sameRate(q.rotationRate, rf.rotationRate))
                    {
                        is.push_back(q.IStar);
                        al.push_back(q.alpha_1);
                    }
                }
            }
            rf.seIStarNaive = rf.seIStar;
            rf.seAlpha_1Naive = rf.seAlpha_1;
            rf.nResamples = is.size();
            if (is.size() >= 10)
            {
                rf.seIStar = sampleStdDev(is);
                if (rf.seAlpha_1Naive > 0) rf.seAlpha_1 = sampleStdDev(al);
            }
        }
        // the scaling weighted by the bootstrap errors
        rep.IStarScaling = fitRateScaling(rep.creepPerRate);
    }
    return rep;
}


RateScalingFit fitRateScaling(const std::vector<RateCreepFit>& perRate)
{
    RateScalingFit out;
    std::vector<double> om, is, se;
    for (const RateCreepFit& r : perRate)
    {
        if (r.fitted && r.rotationRate > 0 && r.IStar > 0)
        {
            om.push_back(r.rotationRate);
            is.push_back(r.IStar);
            // CHOICE: a rate whose I* came out exact (zero error) weighs
            // as one with a relative error of 1e-12
            se.push_back(std::max(r.seIStar, 1e-12*r.IStar));
        }
    }
    out.nRates = om.size();
    std::ostringstream msg;
    const Eigen::Index n = static_cast<Eigen::Index>(om.size());
    Eigen::VectorXd p, e;
    std::string why;
    // I* = b Omega, and ln I* = ln c + s ln Omega, weighted by the
    // per-rate errors
    Eigen::VectorXd yLin(n), yLog(n);
    Eigen::MatrixXd XLin(n, 1), XLog(n, 2);
    for (Eigen::Index k = 0; k < n; ++k)
    {
        const std::size_t i = static_cast<std::size_t>(k);
        yLin(k) = is[i]/se[i];
        XLin(k, 0) = om[i]/se[i];
        yLog(k) = std::log(is[i])*is[i]/se[i];
        XLog(k, 0) = is[i]/se[i];
        XLog(k, 1) = XLog(k, 0)*std::log(om[i]);
    }
    if (om.size() < 2)
    {
        msg << "I* = b Omega needs 2 rotation rates, have " << om.size()
            << "; ";
    }
    else if ((out.linearFitted = scalingFit(yLin, XLin, p, e, why)))
    {
        out.b = p(0);
        out.seB = e(0);
    }
    else
    {
        msg << "I* = b Omega: " << why << "; ";
    }
    if (om.size() < 3)
    {
        msg << "I* = c Omega^s needs 3 rotation rates, have " << om.size()
            << "; ";
    }
    else if ((out.powerFitted = scalingFit(yLog, XLog, p, e, why)))
    {
        out.c = std::exp(p(0));
        out.seC = out.c*e(0);
        out.s = p(1);
        out.seS = e(1);
    }
    else
    {
        msg << "I* = c Omega^s: " << why << "; ";
    }
    out.message = msg.str();
    return out;
}


double paperStandardError(std::size_t k)
{
    // the appendix table's +- (mu_o, beta, pStar_o: none given)
    static const double se[rh::nCoefficientKeys] =
        {0, 0.01, 0.007, 0, 0, 0.05, 0.30, 0.07, 1.08e-5, 0.17};
    return k < rh::nCoefficientKeys ? se[k] : 0;
}


void printPaperProtocol(std::ostream& os, const FitReport& rep)
{
    const std::ios::fmtflags flags = os.flags();
    const std::streamsize prec = os.precision();
    os << std::setprecision(4) << std::left;
    if (!rep.creepPerRate.empty())
    {
        const RateCreepFit& f = rep.creepPerRate.front();
        os << "\n  paper protocol, f_q: I* per rotation rate (alpha_1 = "
           << f.alpha_1 << " +- " << f.seAlpha_1;
        if (f.nResamples > 0) os << " (naive " << f.seAlpha_1Naive << ")";
        os << ", shared)\n"
           << "    Omega [rev/s]   runs  points  I* +- error (naive; "
              "bootstrap resamples)\n";
        for (const RateCreepFit& r : rep.creepPerRate)
        {
            os << "    " << std::setw(15) << r.rotationRate << " "
               << std::setw(5) << r.nRuns << " " << std::setw(7)
               << r.nPoints << " " << r.IStar << " +- " << r.seIStar;
            if (r.nResamples > 0)
                os << " (naive " << r.seIStarNaive << "; " << r.nResamples
                   << ")";
            else
                os << " (naive; no bootstrap)";
            os << "\n";
        }
        const RateScalingFit& s = rep.IStarScaling;
        os << "    I* = c Omega^s: ";
        if (s.powerFitted)
            os << "c = " << s.c << " +- " << s.seC << ", s = " << s.s
               << " +- " << s.seS;
        else
            os << "-";
        os << "; linear I* = b Omega: ";
        if (s.linearFitted)
            os << "b = " << s.b << " +- " << s.seB << " s/rev";
        else
            os << "-";
        os << " (" << s.nRates << " rates)";
        if (!s.message.empty()) os << "; " << s.message;
        os << "\n";
    }
    const C paper;
    os << "\n  paper protocol vs the paper's appendix table (deviation: "
          "(fit - paper) / sqrt(error^2 + paper error^2)):\n"
       << "    coefficient  this fit +- error         paper                "
          "   deviation  naive error\n";
    auto row = [&](const std::string& name, double v, double se, bool fitted,
                   double pv, double pse, double naive)
    {
        std::ostringstream fit, pap;
        fit << std::setprecision(4);
        pap << std::setprecision(4) << pv;
        if (pse > 0) pap << " +- " << pse;
        os << "    " << std::setw(12) << name << " ";
        if (fitted)
        {
            fit << v << " +- " << se;
            os << std::setw(25) << fit.str() << " " << std::setw(24)
               << pap.str() << " ";
            const double err = std::sqrt(se*se + pse*pse);
            std::ostringstream dev;
            if (err > 0) dev << std::setprecision(2) << (v - pv)/err;
            else dev << "-";
            os << std::setw(10) << dev.str() << " ";
            if (naive > 0) os << naive;
            else os << "-";
            os << "\n";
        }
        else
        {
            fit << v << " (fixed)";
            os << std::setw(25) << fit.str() << " " << pap.str() << "\n";
        }
    };
    for (std::size_t k = 0; k < rh::nCoefficientKeys; ++k)
    {
        const rh::CoefficientKey& key = rh::coefficientKeys()[k];
        const CoefficientEstimate& e = rep.estimates[k];
        row(key.key, rep.coefficients.*(key.member), e.stdError, e.fitted,
            paper.*(key.member), paperStandardError(k), e.stdErrorNaive);
    }
    if (rep.IStarScaling.linearFitted)
    {
        // the appendix I* belongs to the paper's Omega = 0.01 rev/s
        row("IStar@0.01", rep.IStarScaling.b*paperRotationRate,
            rep.IStarScaling.seB*paperRotationRate, true, paper.IStar,
            paperStandardError(coefficientIndex(&C::IStar)), 0.0);
        os << "    (IStar@0.01: the linear I* = b Omega at the paper's "
              "Omega = 0.01 rev/s, weighted by the per-rate errors)\n";
    }
    os.flags(flags);
    os.precision(prec);
}


void writeCreepPerRateH5(H5File& f, const FitReport& rep)
{
    if (rep.creepPerRate.empty())
    {
        return;
    }
    std::vector<double> rate, runs, n, is, se, seNaive, nBoot;
    std::vector<std::int8_t> fitted;
    for (const RateCreepFit& r : rep.creepPerRate)
    {
        rate.push_back(r.rotationRate);
        runs.push_back(double(r.nRuns));
        n.push_back(double(r.nPoints));
        fitted.push_back(r.fitted);
        is.push_back(r.IStar);
        se.push_back(r.seIStar);
        seNaive.push_back(r.nResamples > 0 ? r.seIStarNaive : r.seIStar);
        nBoot.push_back(double(r.nResamples));
    }
    const hsize_t m = rate.size();
    const std::string g = "/creepPerRate";
    f.createGroup(g);
    f.writeDouble(g + "/rotationRate", rate, {m});
    f.writeDouble(g + "/nRuns", runs, {m});
    f.writeDouble(g + "/nPoints", n, {m});
    f.writeInt8(g + "/fitted", fitted, {m});
    f.writeDouble(g + "/IStar", is, {m});
    f.writeDouble(g + "/seIStar", se, {m});
    f.writeDouble(g + "/seIStarNaive", seNaive, {m});
    f.writeDouble(g + "/nResamples", nBoot, {m});
    f.writeAttribute(g, "alpha_1", rep.creepPerRate.front().alpha_1);
    f.writeAttribute(g, "seAlpha_1", rep.creepPerRate.front().seAlpha_1);
    const RateScalingFit& s = rep.IStarScaling;
    f.writeAttribute(g, "scalingRates", std::int64_t(s.nRates));
    f.writeAttribute(g, "powerFitted", std::int64_t(s.powerFitted));
    f.writeAttribute(g, "c", s.c);
    f.writeAttribute(g, "seC", s.seC);
    f.writeAttribute(g, "s", s.s);
    f.writeAttribute(g, "seS", s.seS);
    f.writeAttribute(g, "linearFitted", std::int64_t(s.linearFitted));
    f.writeAttribute(g, "b", s.b);
    f.writeAttribute(g, "seB", s.seB);
    f.writeAttribute(g, "scalingMessage", s.message);
}


void writeCreepPerRateCsv(const FitReport& rep, const std::string& folder)
{
    if (rep.creepPerRate.empty())
    {
        return;
    }
    namespace fs = std::filesystem;
    auto open = [&](const char* name)
    {
        const fs::path p = fs::path(folder)/name;
        std::ofstream os(p);
        if (!os)
        {
            throw std::runtime_error("cannot write CSV file '" + p.string()
                                     + "'");
        }
        os << std::setprecision(10);
        return os;
    };
    {
        std::ofstream os = open("creepPerRate.csv");
        os << "rotationRate,nRuns,nPoints,fitted,IStar,seIStar,alpha_1,"
              "seAlpha_1,seIStarNaive,seAlpha_1Naive,nResamples\n";
        for (const RateCreepFit& r : rep.creepPerRate)
        {
            const bool boot = r.nResamples > 0;
            os << r.rotationRate << "," << r.nRuns << "," << r.nPoints << ","
               << int(r.fitted) << "," << r.IStar << "," << r.seIStar << ","
               << r.alpha_1 << "," << r.seAlpha_1 << ","
               << (boot ? r.seIStarNaive : r.seIStar) << ","
               << (boot ? r.seAlpha_1Naive : r.seAlpha_1) << ","
               << r.nResamples << "\n";
        }
    }
    {
        const RateScalingFit& s = rep.IStarScaling;
        std::ofstream os = open("IStarScaling.csv");
        os << "nRates,powerFitted,c,seC,s,seS,linearFitted,b,seB\n"
           << s.nRates << "," << int(s.powerFitted) << "," << s.c << ","
           << s.seC << "," << s.s << "," << s.seS << ","
           << int(s.linearFitted) << "," << s.b << "," << s.seB << "\n";
    }
}

} // namespace calibration
} // namespace demcore
