#include "fit/rheologyFit.hpp"
#include "fit/levenbergMarquardt.hpp"
#include "fit/uncertainty.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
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

using Member = double rh::Coefficients::*;

const char* keyOf(Member m)
{
    return rh::coefficientKeys()[coefficientIndex(m)].key;
}

Member memberOf(const std::string& key)
{
    return rh::coefficientKeys()[coefficientIndex(key)].member;
}

// "k1, k2, ..." of a candidate set
std::string keyList(const std::vector<Member>& keys)
{
    std::string names;
    for (Member mm : keys)
        names += std::string(names.empty() ? "" : ", ") + keyOf(mm);
    return names;
}

// search bounds of each coefficient (inside validate()'s ranges)
void boundsOf(Member m, double& lo, double& hi)
{
    lo = 1e-12;
    hi = 1e6;
    if (m == &rh::Coefficients::mu_o) { lo = 1e-4; hi = 2; }
    else if (m == &rh::Coefficients::mu_inf) { lo = 1e-4; hi = 5; }
    else if (m == &rh::Coefficients::I_o) { lo = 1e-6; hi = 10; }
    else if (m == &rh::Coefficients::beta) { lo = 0.01; hi = 5; }
    else if (m == &rh::Coefficients::pStar_o) { lo = 1e-4; hi = 1e3; }
    else if (m == &rh::Coefficients::aPrime) { lo = 0; hi = 0.999; }
    else if (m == &rh::Coefficients::pgStar_o) { lo = 1e-3; hi = 1e3; }
    else if (m == &rh::Coefficients::alpha_1) { lo = 0.01; hi = 5; }
    else if (m == &rh::Coefficients::IStar) { lo = 1e-12; hi = 1; }
    else if (m == &rh::Coefficients::a) { lo = 0; hi = 1e3; }
}

struct Stage
{
    std::string name;
    std::string formula;
    std::vector<std::vector<Member>> candidates;   // preferred first
    std::function<bool(const FitPoint&)> select;
    std::function<double(const FitPoint&)> x;
    //- data value and model value for coefficients c
    std::function<double(const rh::Coefficients&, const FitPoint&)> y;
    std::function<double(const rh::Coefficients&, const FitPoint&)> model;
};


void runStage
(
    const Stage& st,
    const std::vector<FitPoint>& all,
    const FitSettings& set,
    FitReport& rep
)
{
    StageResult sr;
    sr.name = st.name;
    sr.formula = st.formula;
    std::vector<const FitPoint*> pts;
    const rh::Coefficients base = rep.coefficients;
    for (const FitPoint& p : all)
    {
        if (!st.select(p))
        {
            continue;
        }
        double y;
        try
        {
            y = st.y(base, p);
        }
        catch (const std::domain_error&)
        {
            continue;   // outside f_p's range
        }
        if (!std::isfinite(y))
        {
            continue;
        }
        pts.push_back(&p);
        sr.x.push_back(st.x(p));
        sr.y.push_back(y);
        sr.run.push_back(p.run);
        sr.cell.push_back(p.cell);
        sr.mu.push_back(p.mu);
    }
    sr.nPoints = pts.size();
    std::ostringstream msg;
    if (pts.empty())
    {
        msg << "no data for this stage: coefficients kept";
    }

    const std::vector<std::vector<Member>> candidates =
        stageCandidates(st.name, st.candidates, set, msg);
    const bool isForced = set.forcedStageKeys.count(st.name) > 0;

    bool done = false;
    for (const std::vector<Member>& cand : candidates)
    {
        if (pts.empty())
        {
            break;
        }
        const std::size_t m = cand.size();
        const std::string names = keyList(cand);
        if (!enoughPointsFor(pts.size(), m, set, names, msg))
        {
            continue;
        }
        LmProblem pb;
        pb.nPoints = pts.size();
        pb.lower.resize(static_cast<Eigen::Index>(m));
        pb.upper.resize(static_cast<Eigen::Index>(m));
        Eigen::VectorXd p0(static_cast<Eigen::Index>(m));
        for (std::size_t k = 0; k < m; ++k)
        {
            const Eigen::Index e = static_cast<Eigen::Index>(k);
            boundsOf(cand[k], pb.lower(e), pb.upper(e));
            p0(e) = std::min(std::max(base.*(cand[k]), pb.lower(e)),
                             pb.upper(e));
        }
        auto coeffsOf = [&](const Eigen::VectorXd& p)
        {
            rh::Coefficients c = base;
            for (std::size_t k = 0; k < m; ++k)
            {
                c.*(cand[k]) = p(static_cast<Eigen::Index>(k));
            }
            return c;
        };
        // the data y are computed with the base coefficients, except when
        // the stage fits the coefficients the data depend on (f_p jointly)
        pb.residuals = [&](const Eigen::VectorXd& p, Eigen::VectorXd& r)
        {
            const rh::Coefficients c = coeffsOf(p);
            for (std::size_t k = 0; k < pts.size(); ++k)
            {
                double v;
                try
                {
                    v = sr.y[k] - st.model(c, *pts[k]);
                }
                catch (const std::domain_error&)
                {
                    v = std::numeric_limits<double>::quiet_NaN();
                }
                r(static_cast<Eigen::Index>(k)) = v;
            }
        };
        LmResult f;
        if (!fitCandidate(pb, p0, names, msg, f))
        {
            continue;
        }
        std::string why;
        if (!isForced)
        {
            // a forced choice (a bootstrap resample) is accepted as it is:
            // the spread over resamples is the error
            std::vector<std::string> keys;
            for (Member mm : cand) keys.push_back(keyOf(mm));
            why = undeterminedParameters(f, pb, keys, set.maxRelativeError);
        }
        const rh::Coefficients c = coeffsOf(f.params);
        if (why.empty() && !rh::validate(c).empty())
        {
            why = rh::validate(c);
        }
        if (!why.empty())
        {
            msg << "(" << names << ") not determined by the data: " << why
                << "; ";
            continue;
        }
        rep.coefficients = c;
        for (std::size_t k = 0; k < m; ++k)
        {
            const std::size_t ki = coefficientIndex(cand[k]);
            CoefficientEstimate& est = rep.estimates[ki];
            est.value = c.*(cand[k]);
            est.stdError = f.standardErrors(static_cast<Eigen::Index>(k));
            est.stdErrorNaive = est.stdError;
            est.nPoints = pts.size();
            est.fitted = true;
            est.stage = st.name;
            sr.fitted.push_back(keyOf(cand[k]));
        }
        sr.residualStd = std::sqrt(f.residualVariance);
        msg << "fitted (" << names << ") to " << pts.size() << " points";
        done = true;
        break;
    }
    if (!done && !pts.empty())
    {
        msg << "nothing fitted: coefficients kept";
    }
    sr.message = msg.str();
    rep.stages.push_back(sr);
}

} // namespace


std::vector<double> logspace(double a, double b, std::size_t n)
{
    std::vector<double> v(n);
    for (std::size_t k = 0; k < n; ++k)
    {
        v[k] = a*std::pow(b/a, double(k)/double(n - 1));
    }
    return v;
}


std::string shortNumber(double v)
{
    std::ostringstream os;
    os.precision(4);
    os << v;
    return os.str();
}


std::size_t coefficientIndex(const std::string& key)
{
    for (std::size_t k = 0; k < rh::nCoefficientKeys; ++k)
    {
        if (key == rh::coefficientKeys()[k].key)
        {
            return k;
        }
    }
    throw std::invalid_argument("fit: unknown coefficient key '" + key + "'");
}


std::size_t coefficientIndex(Member m)
{
    for (std::size_t k = 0; k < rh::nCoefficientKeys; ++k)
    {
        if (rh::coefficientKeys()[k].member == m)
        {
            return k;
        }
    }
    throw std::logic_error("coefficient member not in the key table");
}


bool enoughPointsFor
(
    std::size_t n,
    std::size_t m,
    const FitSettings& set,
    const std::string& names,
    std::ostream& msg
)
{
    if (n < set.minPointsPerParameter*m || n <= m)
    {
        msg << "(" << names << "): " << n << " points, need "
            << std::max(set.minPointsPerParameter*m, m + 1) << "; ";
        return false;
    }
    return true;
}


bool fitCandidate
(
    const LmProblem& pb,
    const Eigen::VectorXd& p0,
    const std::string& names,
    std::ostream& msg,
    LmResult& f
)
{
    try
    {
        f = levenbergMarquardt(pb, p0);
    }
    catch (const std::exception& e)
    {
        msg << "(" << names << "): " << e.what() << "; ";
        return false;
    }
    return true;
}


std::vector<FitPoint> fitPoints(const std::vector<CgResult>& runs)
{
    std::vector<FitPoint> pts;
    for (std::size_t k = 0; k < runs.size(); ++k)
    {
        const CgResult& cg = runs[k];
        const bool dry = cg.material.capillaryForceMax == 0;
        for (std::size_t iz = 0; iz < cg.nz; ++iz)
            for (std::size_t ir = 0; ir < cg.nr; ++ir)
            {
                const std::size_t c = cg.index(iz, ir);
                if (!cg.included[c] || !(cg.p[c] > 0)
                 || !std::isfinite(cg.mu[c]) || !(cg.I[c] > 0)
                 || !std::isfinite(cg.I[c]))
                {
                    continue;
                }
                FitPoint p;
                p.run = k;
                p.cell = c;
                p.r = cg.r[ir];
                p.z = cg.z[iz];
                p.I = cg.I[c];
                p.pStar = cg.pStar[c];
                p.pgStar = cg.pgStar[c];
                p.Bo = cg.Bo[c];
                p.mu = cg.mu[c];
                p.etaStar = cg.etaStar[c];
                p.centre = cg.bandCentre[c] != 0;
                p.critical = cg.criticalState[c] != 0;
                p.dry = dry;
                pts.push_back(p);
            }
    }
    return pts;
}


PowerLawFit fitPowerLaw
(
    const std::vector<FitPoint>& points,
    std::size_t run,
    double pStarLarge
)
{
    PowerLawFit out;
    std::vector<double> I, eta;
    for (const FitPoint& p : points)
    {
        if (p.run == run && p.centre && p.pStar >= pStarLarge
         && p.etaStar > 0 && std::isfinite(p.etaStar))
        {
            I.push_back(p.I);
            eta.push_back(p.etaStar);
        }
    }
    out.nPoints = I.size();
    if (I.size() < 4)
    {
        out.message = std::to_string(I.size()) + " band-centre points with "
                      "p* >= " + shortNumber(pStarLarge) + " (need 4)";
        return out;
    }
    LmProblem pb;
    pb.nPoints = I.size();
    pb.residuals = [&](const Eigen::VectorXd& p, Eigen::VectorXd& r)
    {
        for (std::size_t k = 0; k < I.size(); ++k)
        {
            r(static_cast<Eigen::Index>(k)) = std::log(eta[k])
              - std::log(rh::powerLawViscosity(I[k], p(0), p(1) + 1.0));
        }
    };
    pb.lower = Eigen::Vector2d(1e-30, -10);
    pb.upper = Eigen::Vector2d(1e30, 10);
    // start: log-log regression through two extreme points
    const auto mm = std::minmax_element(I.begin(), I.end());
    const std::size_t a = static_cast<std::size_t>(mm.first - I.begin());
    const std::size_t b = static_cast<std::size_t>(mm.second - I.begin());
    double slope = -1;
    if (I[b] > I[a])
    {
        slope = std::log(eta[b]/eta[a])/std::log(I[b]/I[a]);
    }
    const double K0 = eta[a]/std::pow(I[a], slope);
    const LmResult f = levenbergMarquardt(pb, Eigen::Vector2d(K0, slope));
    if (!f.covarianceOk)
    {
        out.message = "power law undetermined: " + f.message;
        return out;
    }
    out.fitted = true;
    out.K = f.params(0);
    out.seK = f.standardErrors(0);
    out.alphaMinus1 = f.params(1);
    out.seAlphaMinus1 = f.standardErrors(1);
    return out;
}


FitReport fitSequential
(
    const std::vector<FitPoint>& points,
    std::size_t nDry,
    std::size_t nWet,
    const FitSettings& set
)
{
    const std::string v = rh::validate(set.start);
    if (!v.empty())
    {
        throw std::invalid_argument("fit: start coefficients: " + v);
    }
    FitReport rep;
    rep.coefficients = set.start;
    for (std::size_t k = 0; k < rh::nCoefficientKeys; ++k)
    {
        rep.estimates[k].value = set.start.*(rh::coefficientKeys()[k].member);
        rep.estimates[k].stage = "fixed";
    }
    rep.points = points;

    if (nDry == 0)
    {
        rep.messages.push_back
        (
            "no dry run (sigma = 0): mu_I, f_g and f_q cannot be separated "
            "from cohesion; they keep their start values"
        );
    }
    if (nWet == 0)
    {
        rep.messages.push_back
        (
            "no wet run (sigma > 0): f_c (a) is not fitted"
        );
    }

    double maxPStar = 0;
    for (const FitPoint& p : rep.points)
    {
        if (p.dry && p.centre) maxPStar = std::max(maxPStar, p.pStar);
    }
    const bool fitSoftness =
        maxPStar >= set.softnessSpan*set.start.pStar_o;
    if (!fitSoftness)
    {
        std::ostringstream os;
        os << "f_p: beta and pStar_o fixed (largest centre p* = " << maxPStar
           << " < " << set.softnessSpan << " pStar_o)";
        rep.messages.push_back(os.str());
    }

    using C = rh::Coefficients;
    using rh::Corrections;
    const double pgBulk = set.pgStarBulk;
    const double pmin = set.pStarCreepMin;

    // The product of the switched-on factors, without mu_I when asked: the
    // data of a stage are mu divided by the other factors (core functions)
    auto others = [](const C& c, const FitPoint& p, const Corrections& on,
                     bool withMuI)
    {
        rh::DimensionlessState s;
        s.I = p.I;
        s.pStar = p.pStar;
        s.pgStar = p.pgStar;
        s.Bo = p.Bo;
        double f = rh::frictionCoefficient(s, c, on);
        if (!withMuI)
        {
            f /= rh::inertialFriction(p.I, c);
        }
        return f;
    };

    // CHOICE: the paper's one-pass sequence neglects f_g in the mu_I data
    // (pg* >= 10) and f_q at the band centre; that biases mu_o by about
    // 1 - f_g(10) ~ 2 %. The sequence is therefore repeated (nPasses):
    // from the second pass on, every stage divides its data by ALL other
    // factors at the current coefficients. The first pass is the paper's.
    for (int pass = 0; pass < set.nPasses; ++pass)
    {
        rep.stages.clear();
        std::vector<std::string> keep = rep.messages;
        const bool first = pass == 0;
        auto switches = [first](bool sp, bool cr, bool co)
        {
            Corrections on;
            on.softness = true;
            on.smallPressure = first ? sp : true;
            on.creep = first ? cr : true;
            on.cohesion = first ? co : true;
            return on;
        };

        // 1. mu_I (and f_p when the data reach soft states)
        {
            Stage st;
            st.name = "mu_I";
            st.x = [](const FitPoint& p) { return p.I; };
            st.select = [pgBulk](const FitPoint& p)
            { return p.dry && p.centre && p.pgStar >= pgBulk; };
            Corrections on = switches(false, false, false);
            if (fitSoftness)
            {
                st.formula = "mu = mu_I(I) f_p(p*) [x others]";
                // CHOICE: after the I-shape alone, the softness with mu_o
                // alone: data over a narrow I range (the paper's cell,
                // I = 1e-3..8e-3) but a wide p* range (its gravity sweep)
                // determine f_p and not mu_inf, I_o
                st.candidates = {{&C::mu_o, &C::mu_inf, &C::I_o, &C::beta,
                                  &C::pStar_o},
                                 {&C::mu_o, &C::mu_inf, &C::I_o},
                                 {&C::mu_o, &C::beta, &C::pStar_o},
                                 {&C::mu_o, &C::pStar_o},
                                 {&C::mu_o}};
                on.softness = false;
                st.y = [on, others](const C& c, const FitPoint& p)
                { return p.mu/others(c, p, on, false); };
                st.model = [](const C& c, const FitPoint& p)
                {
                    return rh::inertialFriction(p.I, c)
                          *rh::softnessCorrection(p.pStar, c);
                };
            }
            else
            {
                st.formula = "mu / f_p(p*) [/ others] = mu_I(I)";
                st.candidates = {{&C::mu_o, &C::mu_inf, &C::I_o},
                                 {&C::mu_o}};
                st.y = [on, others](const C& c, const FitPoint& p)
                { return p.mu/others(c, p, on, false); };
                st.model = [](const C& c, const FitPoint& p)
                { return rh::inertialFriction(p.I, c); };
            }
            runStage(st, rep.points, set, rep);
        }
        // 2. f_g
        {
            Stage st;
            st.name = "f_g";
            st.formula = "mu / (mu_I(I) f_p(p*)) [/ others] = f_g(pg*)";
            st.candidates = {{&C::aPrime, &C::pgStar_o}, {&C::aPrime}};
            st.select = [](const FitPoint& p) { return p.dry && p.centre; };
            st.x = [](const FitPoint& p) { return p.pgStar; };
            Corrections on = switches(false, false, false);
            on.smallPressure = false;
            st.y = [on, others](const C& c, const FitPoint& p)
            { return p.mu/others(c, p, on, true); };
            st.model = [](const C& c, const FitPoint& p)
            { return rh::smallPressureCorrection(p.pgStar, c); };
            runStage(st, rep.points, set, rep);
        }
        // 3. f_c
        {
            Stage st;
            st.name = "f_c";
            st.formula = "mu / (mu_I(I) f_p(p*) f_g(pg*)) [/ others] = f_c(Bo)";
            st.candidates = {{&C::a}};
            st.select = [](const FitPoint& p) { return !p.dry && p.centre; };
            st.x = [](const FitPoint& p) { return p.Bo; };
            Corrections on = switches(true, false, false);
            on.cohesion = false;
            st.y = [on, others](const C& c, const FitPoint& p)
            { return p.mu/others(c, p, on, true); };
            st.model = [](const C& c, const FitPoint& p)
            { return rh::cohesionCorrection(p.Bo, c); };
            runStage(st, rep.points, set, rep);
        }
        // 4. f_q
        {
            Stage st;
            st.name = "f_q";
            st.formula = "mu / (mu_I(I) f_p(p*) f_g(pg*)) [/ others] = f_q(I)";
            st.candidates = {{&C::alpha_1, &C::IStar}, {&C::IStar}};
            st.select = [pmin](const FitPoint& p)
            { return p.dry && p.critical && p.pStar > pmin; };
            st.x = [](const FitPoint& p) { return p.I; };
            Corrections on = switches(true, false, false);
            on.creep = false;
            st.y = [on, others](const C& c, const FitPoint& p)
            { return p.mu/others(c, p, on, true); };
            st.model = [](const C& c, const FitPoint& p)
            { return rh::creepCorrection(p.I, c); };
            runStage(st, rep.points, set, rep);
        }
        if (pass + 1 < set.nPasses)
        {
            rep.messages = keep;
        }
    }

    return rep;
}


FitReport fitSequentialOnce
(
    const std::vector<CgResult>& runs,
    const FitSettings& set
)
{
    std::size_t nDry = 0, nWet = 0;
    for (const CgResult& cg : runs)
    {
        (cg.material.capillaryForceMax == 0 ? nDry : nWet) += 1;
    }
    FitReport rep = fitSequential(fitPoints(runs), nDry, nWet, set);
    rep.protocol = "sequential";
    return rep;
}


FitReport fitRheology
(
    const std::vector<CgResult>& runs,
    const FitSettings& set
)
{
    return fitWithErrors(runs, set, fitSequentialOnce, "sequential");
}


FitReport fitWithErrors
(
    const std::vector<CgResult>& runs,
    const FitSettings& set,
    const ProtocolFit& once,
    const std::string& protocol,
    const ResampleObserver& observe
)
{
    if (runs.empty())
    {
        throw std::invalid_argument("fit: no coarse-grained runs given");
    }
    // CHOICE: a coefficient is determined when its HONEST (bootstrap)
    // relative error is below maxRelativeError, not only its naive one: a
    // stage whose keys fail is refitted with its next smaller candidate set
    // (e.g. mu_o alone for mu_I), and a joint fit whose keys fail is left
    // out, then the errors are estimated anew (at most 4 rounds). Without
    // this the choice of what is fitted changed between realizations.
    FitSettings s = set;
    FitReport rep;
    std::vector<std::string> notes;
    for (int round = 0; ; ++round)
    {
        rep = once(runs, s);
        rep.protocol = protocol;
        estimateUncertainty(runs, s, rep, once, observe);   // and the joint fit
        if (round == 4) break;
        std::set<std::string> shrink;
        bool dropJoint = false;
        std::string which;
        for (std::size_t k = 0; k < rh::nCoefficientKeys; ++k)
        {
            const CoefficientEstimate& e = rep.estimates[k];
            if (!e.fitted || !std::isfinite(e.stdErrorBootstrap)
             || e.stdErrorBootstrap <= s.maxRelativeError*std::abs(e.value))
            {
                continue;
            }
            which += std::string(which.empty() ? "" : ", ")
                   + rh::coefficientKeys()[k].key + " = "
                   + shortNumber(e.value) + " +- "
                   + shortNumber(e.stdErrorBootstrap);
            if (e.stage.rfind("joint/", 0) == 0) dropJoint = true;
            else shrink.insert(e.stage);
        }
        if (which.empty()) break;
        // the joint fit goes first: the stages' own values may hold
        if (dropJoint && s.jointFit)
        {
            s.jointFit = false;
            notes.push_back("joint fit left out: bootstrap errors above "
                + shortNumber(s.maxRelativeError) + " of the value (" + which
                + ")");
            continue;
        }
        for (const std::string& st : shrink) s.skippedCandidates[st] += 1;
        notes.push_back("stage(s) refitted with fewer coefficients: bootstrap "
            "errors above " + shortNumber(s.maxRelativeError)
            + " of the value (" + which + ")");
    }
    rep.messages.insert(rep.messages.end(), notes.begin(), notes.end());

    // per run: summary, power law, shear band
    for (std::size_t k = 0; k < runs.size(); ++k)
    {
        const CgResult& cg = runs[k];
        RunSummary rs;
        rs.source = cg.source;
        rs.surfaceTension = cg.surfaceTension;
        rs.BoG = cg.globalBondNumber;
        rs.pMean = cg.pMean;
        rs.rotationRate = cg.rotationRate;
        rs.material = cg.material;
        rs.nCentre = cg.nCentre;
        rs.nCritical = cg.nCritical;
        rs.nSnapshots = cg.nSnapshots;
        rs.tFirst = cg.tFirst;
        rs.tLast = cg.tLast;
        rs.creatorVersion = cg.creatorVersion;
        rs.powerLaw = fitPowerLaw(rep.points, k, set.pStarLarge);
        rs.band = analyseShearBand(cg, rep.coefficients);
        rep.runs.push_back(rs);
    }
    return rep;
}


void runFitStage
(
    const FitStage& s,
    const std::vector<FitPoint>& points,
    const FitSettings& settings,
    FitReport& report
)
{
    runStage(Stage{s.name, s.formula, s.candidates, s.select, s.x, s.y,
                   s.model}, points, settings, report);
}


std::vector<std::vector<Member>> stageCandidates
(
    const std::string& stage,
    const std::vector<std::vector<Member>>& all,
    const FitSettings& set,
    std::ostream& msg
)
{
    // a forced choice (bootstrap resamples): exactly those keys, no checks
    const auto forced = set.forcedStageKeys.find(stage);
    if (forced != set.forcedStageKeys.end())
    {
        std::vector<std::vector<Member>> candidates;
        if (!forced->second.empty())
        {
            std::vector<Member> keys;
            for (const std::string& k : forced->second)
            {
                keys.push_back(memberOf(k));
            }
            candidates.push_back(keys);
        }
        return candidates;
    }
    // candidate sets ruled out by the bootstrap errors of an earlier round
    std::vector<std::vector<Member>> candidates = all;
    const auto skip = set.skippedCandidates.find(stage);
    if (skip != set.skippedCandidates.end())
    {
        const std::size_t n = std::min(skip->second, candidates.size());
        for (std::size_t k = 0; k < n; ++k)
        {
            msg << "(" << keyList(candidates[k]) << ") not determined by the bootstrap "
                   "errors (relative error above "
                << shortNumber(set.maxRelativeError) << "); ";
        }
        candidates.erase(candidates.begin(),
                         candidates.begin() + std::ptrdiff_t(n));
    }
    return candidates;
}


void coefficientSearchBounds(Member m, double& lower, double& upper)
{
    boundsOf(m, lower, upper);
}

} // namespace calibration
} // namespace demcore
