#include "fit/uncertainty.hpp"
#include "fit/levenbergMarquardt.hpp"
#include "cg/timeSeries.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace demcore
{
namespace calibration
{

namespace
{

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

double& member(rh::Coefficients& c, const std::string& key)
{
    return c.*(rh::coefficientKeys()[coefficientIndex(key)].member);
}

double memberValue(const rh::Coefficients& c, const std::string& key)
{
    return c.*(rh::coefficientKeys()[coefficientIndex(key)].member);
}

std::vector<std::string> fittedKeys(const FitReport& rep)
{
    std::vector<std::string> keys;
    for (std::size_t k = 0; k < rh::nCoefficientKeys; ++k)
    {
        if (rep.estimates[k].fitted) keys.push_back(rh::coefficientKeys()[k].key);
    }
    return keys;
}

// The points of the joint fit: every stage's selection
bool jointSelect(const FitPoint& p, const FitSettings& s)
{
    return p.centre || (p.dry && p.critical && p.pStar > s.pStarCreepMin);
}

double modelMu(const rh::Coefficients& c, const FitPoint& p)
{
    rh::DimensionlessState st;
    st.I = p.I;
    st.pStar = p.pStar;
    st.pgStar = p.pgStar;
    st.Bo = p.Bo;
    return rh::frictionCoefficient(st, c, rh::Corrections());
}


// The functions whose values at fixed arguments are reported, with the
// stage whose data give their range
struct StableFunction
{
    const char* name;
    const char* variable;
    std::vector<double> candidates;
    double (*value)(double, const rh::Coefficients&);
    double curveLo, curveHi;
};

const std::vector<StableFunction>& stableFunctions()
{
    static const std::vector<StableFunction> f =
    {
        {"mu_I", "I", {1e-5, 1e-4, 1e-3, 1e-2, 3e-2, 1e-1, 3e-1, 1},
         [](double x, const rh::Coefficients& c)
         { return rh::inertialFriction(x, c); }, 1e-6, 1},
        {"f_g", "pg*", {0.3, 1, 2, 3, 5, 10, 30, 100},
         [](double x, const rh::Coefficients& c)
         { return rh::smallPressureCorrection(x, c); }, 1e-2, 1e3},
        {"f_c", "Bo", {0.01, 0.03, 0.1, 0.3, 1, 3, 10},
         [](double x, const rh::Coefficients& c)
         { return rh::cohesionCorrection(x, c); }, 1e-3, 1e2},
        {"f_q", "I", {1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1},
         [](double x, const rh::Coefficients& c)
         { return rh::creepCorrection(x, c); }, 1e-7, 1},
    };
    return f;
}


// Run body(i) for i < n on up to `threads` threads
template<class F>
void parallelFor(std::size_t n, F&& body)
{
    const std::size_t threads = std::max<std::size_t>
    (
        1, std::min<std::size_t>(n, std::thread::hardware_concurrency())
    );
    std::atomic<std::size_t> next(0);
    auto work = [&]()
    {
        for (std::size_t i = next++; i < n; i = next++) body(i);
    };
    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
}

} // namespace


double paperStandardError(const std::string& key)
{
    // the appendix table (mu_o, beta, pStar_o without errors)
    if (key == "mu_inf") return 0.01;
    if (key == "I_o") return 0.007;
    if (key == "aPrime") return 0.05;
    if (key == "pgStar_o") return 0.30;
    if (key == "alpha_1") return 0.07;
    if (key == "IStar") return 1.08e-5;
    if (key == "a") return 0.17;
    return 0;
}


void refineJointly
(
    FitReport& rep,
    const FitSettings& set,
    const PointSigma& sigma,
    const std::vector<std::string>& keysIn,
    bool forced
)
{
    JointFitResult J;
    J.keys = keysIn.empty() ? fittedKeys(rep) : keysIn;
    J.weighted = static_cast<bool>(sigma);
    if (J.keys.empty())
    {
        J.message = "no coefficient fitted by the stages: nothing to refine";
        rep.joint = J;
        return;
    }
    std::vector<const FitPoint*> pts;
    std::vector<double> w;
    for (const FitPoint& p : rep.points)
    {
        if (!jointSelect(p, set)) continue;
        double s = 1;
        if (sigma)
        {
            s = sigma(p);
            if (!(s > 0) || !std::isfinite(s)) continue;
        }
        double m;
        try
        {
            m = modelMu(rep.coefficients, p);
        }
        catch (const std::domain_error&)
        {
            continue;
        }
        if (!std::isfinite(m) || !std::isfinite(p.mu)) continue;
        pts.push_back(&p);
        w.push_back(1/s);
    }
    const std::size_t m = J.keys.size();
    J.nPoints = pts.size();
    if (pts.size() < std::max(set.minPointsPerParameter*m, m + 1))
    {
        J.message = std::to_string(pts.size()) + " points for "
                  + std::to_string(m) + " coefficients: sequential values kept";
        rep.joint = J;
        return;
    }
    LmProblem pb;
    pb.nPoints = pts.size();
    pb.lower.resize(Eigen::Index(m));
    pb.upper.resize(Eigen::Index(m));
    Eigen::VectorXd p0(static_cast<Eigen::Index>(m));
    for (std::size_t k = 0; k < m; ++k)
    {
        const Eigen::Index e = Eigen::Index(k);
        coefficientSearchBounds
        (
            rh::coefficientKeys()[coefficientIndex(J.keys[k])].member,
            pb.lower(e), pb.upper(e)
        );
        p0(e) = std::min(std::max(memberValue(rep.coefficients, J.keys[k]),
                                  pb.lower(e)), pb.upper(e));
    }
    const rh::Coefficients base = rep.coefficients;
    auto coeffsOf = [&](const Eigen::VectorXd& p)
    {
        rh::Coefficients c = base;
        for (std::size_t k = 0; k < m; ++k) member(c, J.keys[k]) = p(Eigen::Index(k));
        return c;
    };
    pb.residuals = [&](const Eigen::VectorXd& p, Eigen::VectorXd& r)
    {
        const rh::Coefficients c = coeffsOf(p);
        for (std::size_t i = 0; i < pts.size(); ++i)
        {
            double v;
            try
            {
                v = (pts[i]->mu - modelMu(c, *pts[i]))*w[i];
            }
            catch (const std::domain_error&)
            {
                v = nan;
            }
            r(Eigen::Index(i)) = v;
        }
    };
    LmResult f;
    try
    {
        f = levenbergMarquardt(pb, p0);
    }
    catch (const std::exception& e)
    {
        J.message = std::string("joint fit failed: ") + e.what()
                  + ": sequential values kept";
        rep.joint = J;
        return;
    }
    const rh::Coefficients c = coeffsOf(f.params);
    std::string why;
    if (!forced)
    {
        if (!f.covarianceOk) why = "singular covariance";
        for (std::size_t k = 0; k < m && why.empty(); ++k)
        {
            const Eigen::Index e = Eigen::Index(k);
            const double v = f.params(e);
            const double se = f.standardErrors(e);
            if (v <= pb.lower(e)*(1 + 1e-9) + 1e-300
             || v >= pb.upper(e)*(1 - 1e-9))
                why = J.keys[k] + " at its search bound " + shortNumber(v);
            else if (!(se <= set.maxRelativeError*std::abs(v)))
                why = J.keys[k] + " = " + shortNumber(v) + " +- "
                    + shortNumber(se) + ", relative error above "
                    + shortNumber(set.maxRelativeError)
                    + " (the product law's factors trade against each other "
                      "on these data)";
        }
        if (why.empty()) why = rh::validate(c);
    }
    if (!why.empty())
    {
        J.message = "joint fit not accepted (" + why + "): sequential values "
                    "kept";
        rep.joint = J;
        return;
    }
    J.done = true;
    J.values.assign(f.params.data(), f.params.data() + m);
    J.chi2PerDof = f.residualVariance;
    J.covarianceNaive = f.covariance;
    std::ostringstream msg;
    msg << "refined (";
    for (std::size_t k = 0; k < m; ++k) msg << (k ? ", " : "") << J.keys[k];
    msg << ") jointly on " << pts.size() << " points, "
        << (J.weighted ? "weights 1/sigma_mu (bootstrap)" : "unweighted")
        << ", chi2/dof " << shortNumber(f.residualVariance);
    J.message = msg.str();
    rep.coefficients = c;
    for (std::size_t k = 0; k < m; ++k)
    {
        CoefficientEstimate& e = rep.estimates[coefficientIndex(J.keys[k])];
        e.value = f.params(Eigen::Index(k));
        e.stdErrorNaive = f.covarianceOk
            ? f.standardErrors(Eigen::Index(k)) : nan;
        e.stdError = e.stdErrorNaive;
        e.nPoints = pts.size();
        e.fitted = true;
        if (e.stage.rfind("joint/", 0) != 0) e.stage = "joint/" + e.stage;
    }
    rep.joint = J;
    rep.protocol = "sequential + joint";
}


void estimateUncertainty
(
    const std::vector<CgResult>& runs,
    const FitSettings& set,
    FitReport& rep,
    const ProtocolFit& refit,
    const ResampleObserver& observe
)
{
    // 1. decorrelation and block lengths
    rep.decorrelation.assign(runs.size(), RunDecorrelation());
    bool slices = true;
    for (std::size_t k = 0; k < runs.size(); ++k)
    {
        RunDecorrelation& d = rep.decorrelation[k];
        d.nSlices = runs[k].slices.nSlices;
        if (d.nSlices < 4)
        {
            slices = false;
            continue;
        }
        // computed once per run: by the cg stage when it ran in this
        // process (a campaign), else here
        d.fields = runs[k].decorrelation ? *runs[k].decorrelation
                                         : decorrelationTime(runs[k]);
        d.blockLength = blockLength(d.fields.tauSlices(), d.nSlices);
    }
    auto naiveOnly = [&](const std::string& why)
    {
        rep.messages.push_back("errors: naive covariance only (" + why + ")");
        if (set.jointFit) refineJointly(rep, set, PointSigma());
        rep.bootstrap = BootstrapSummary();
        rep.bootstrap.method = "naive least-squares covariance (cells and "
            "snapshots taken as independent: too small; " + why + ")";
    };
    if (set.resamples == 0)
    {
        naiveOnly("no bootstrap asked, resamples = 0");
        return;
    }
    if (!slices)
    {
        naiveOnly("a run has fewer than 4 time slices: coarse-grain with "
                  "more snapshots, or with a newer demCore cg");
        return;
    }
    // 2. the resamples' weights (one stream, drawn in order: reproducible)
    const std::size_t R = set.resamples;
    std::mt19937_64 rng(set.bootstrapSeed);
    std::vector<std::vector<std::vector<double>>> weight(R);
    for (std::size_t r = 0; r < R; ++r)
    {
        for (std::size_t k = 0; k < runs.size(); ++k)
        {
            weight[r].push_back(movingBlockWeights
            (
                rep.decorrelation[k].nSlices,
                rep.decorrelation[k].blockLength, rng
            ));
        }
    }

    // 3. sigma_mu per cell (the joint fit's weights)
    std::vector<std::vector<double>> sigmaMu(runs.size());
    parallelFor(runs.size(), [&](std::size_t k)
    {
        const std::size_t cells = runs[k].nr*runs[k].nz;
        std::vector<double> n(cells, 0), mean(cells, 0), m2(cells, 0);
        for (std::size_t r = 0; r < R; ++r)
        {
            const CgResult b = resampleInTime(runs[k], weight[r][k]);
            for (std::size_t c = 0; c < cells; ++c)
            {
                const double x = b.mu[c];
                if (!std::isfinite(x)) continue;
                n[c] += 1;
                const double d = x - mean[c];
                mean[c] += d/n[c];
                m2[c] += d*(x - mean[c]);
            }
        }
        sigmaMu[k].assign(cells, nan);
        for (std::size_t c = 0; c < cells; ++c)
        {
            if (n[c] >= std::max(5.0, 0.5*double(R)))
                sigmaMu[k][c] = std::sqrt(m2[c]/(n[c] - 1));
        }
    });
    rep.sigmaMu = sigmaMu;
    const PointSigma sigma = [&sigmaMu](const FitPoint& p)
    {
        return p.run < sigmaMu.size() && p.cell < sigmaMu[p.run].size()
            ? sigmaMu[p.run][p.cell] : nan;
    };

    // 4. the joint fit of the full data, weighted
    FitSettings forced = set;
    forced.forcedStageKeys.clear();
    // the keys each stage fitted in ANY pass (a stage may fall back to
    // fewer keys in a later pass; the earlier fit's value stands)
    for (const StageResult& s : rep.stages)
    {
        forced.forcedStageKeys[s.name].clear();
    }
    for (std::size_t k = 0; k < rh::nCoefficientKeys; ++k)
    {
        const CoefficientEstimate& e = rep.estimates[k];
        if (e.fitted)
            forced.forcedStageKeys[e.stage].push_back(rh::coefficientKeys()[k].key);
    }
    if (set.jointFit)
    {
        refineJointly(rep, set, sigma);
    }
    const std::vector<std::string> jointKeys =
        rep.joint.done ? rep.joint.keys : std::vector<std::string>();
    const std::vector<std::string> keys = fittedKeys(rep);

    // 5. refit every resample
    std::vector<std::vector<double>> value(R);   // [r][key], empty: failed
    std::mutex failMutex;
    std::string firstFailure;
    parallelFor(R, [&](std::size_t r)
    {
        try
        {
            std::vector<CgResult> rr;
            rr.reserve(runs.size());
            for (std::size_t k = 0; k < runs.size(); ++k)
            {
                rr.push_back(resampleInTime(runs[k], weight[r][k]));
            }
            FitReport b = refit(rr, forced);
            if (!jointKeys.empty())
            {
                refineJointly(b, forced, sigma, jointKeys, true);
                if (!b.joint.done) throw std::runtime_error(b.joint.message);
            }
            std::vector<double> v;
            for (const std::string& key : keys)
            {
                if (!b.estimates[coefficientIndex(key)].fitted)
                {
                    std::string why;
                    for (const StageResult& st : b.stages)
                    {
                        for (const auto& fk : forced.forcedStageKeys)
                            if (fk.first == st.name
                             && std::find(fk.second.begin(), fk.second.end(),
                                          key) != fk.second.end())
                                why = st.name + ": " + st.message;
                    }
                    throw std::runtime_error(key + " not fitted (" + why + ")");
                }
                v.push_back(memberValue(b.coefficients, key));
            }
            value[r] = v;
            if (observe) observe(r, &b);
        }
        catch (const std::exception& e)
        {
            if (observe) observe(r, nullptr);
            std::lock_guard<std::mutex> lock(failMutex);
            if (firstFailure.empty()) firstFailure = e.what();
        }
    });

    // 6. statistics
    BootstrapSummary& B = rep.bootstrap;
    B = BootstrapSummary();
    B.requested = R;
    B.seed = set.bootstrapSeed;
    B.keys = keys;
    std::vector<std::vector<double>> ok;
    for (const std::vector<double>& v : value)
    {
        if (!v.empty()) ok.push_back(v);
    }
    B.succeeded = ok.size();
    std::ostringstream method;
    method << "block bootstrap over time: " << B.succeeded << " of " << R
           << " resamples refitted (circular moving blocks of ceil(3 tau_int) "
              "slices per run, whole fields, seed " << B.seed << ")";
    B.method = method.str();
    if (B.succeeded < R)
    {
        rep.messages.push_back("bootstrap: " + std::to_string(R - B.succeeded)
            + " of " + std::to_string(R) + " resamples failed, left out (first: "
            + firstFailure + ")");
    }
    if (ok.size() < 10)
    {
        rep.messages.push_back("bootstrap: fewer than 10 resamples succeeded: "
                               "the naive errors are reported");
        return;
    }
    const std::size_t nk = keys.size();
    Eigen::MatrixXd X(Eigen::Index(ok.size()), Eigen::Index(nk));
    for (std::size_t r = 0; r < ok.size(); ++r)
        for (std::size_t q = 0; q < nk; ++q)
            X(Eigen::Index(r), Eigen::Index(q)) = ok[r][q];
    const Eigen::RowVectorXd mean = X.colwise().mean();
    const Eigen::MatrixXd D = X.rowwise() - mean;
    B.covariance = D.transpose()*D/double(ok.size() - 1);
    B.correlation = B.covariance;
    for (std::size_t a = 0; a < nk; ++a)
        for (std::size_t b = 0; b < nk; ++b)
        {
            const double s = std::sqrt(B.covariance(Eigen::Index(a), Eigen::Index(a))
                                      *B.covariance(Eigen::Index(b), Eigen::Index(b)));
            B.correlation(Eigen::Index(a), Eigen::Index(b)) = s > 0
                ? B.covariance(Eigen::Index(a), Eigen::Index(b))/s : nan;
        }
    for (std::size_t q = 0; q < nk; ++q)
    {
        CoefficientEstimate& e = rep.estimates[coefficientIndex(keys[q])];
        // CHOICE: the standard deviation over the resamples (on the quick
        // campaign it agrees with the half-width of the central 68 % within
        // 10-30 %: no heavy tails)
        e.stdErrorBootstrap =
            std::sqrt(B.covariance(Eigen::Index(q), Eigen::Index(q)));
        e.stdError = e.stdErrorBootstrap;
    }
    if (rep.joint.done)
    {
        // the joint keys' block of the bootstrap covariance
        const std::size_t nj = rep.joint.keys.size();
        rep.joint.covariance.resize(Eigen::Index(nj), Eigen::Index(nj));
        std::vector<Eigen::Index> at;    // of each joint key in keys
        for (const std::string& k : rep.joint.keys)
            at.push_back(std::find(keys.begin(), keys.end(), k) - keys.begin());
        for (std::size_t a = 0; a < nj; ++a)
            for (std::size_t b = 0; b < nj; ++b)
                rep.joint.covariance(Eigen::Index(a), Eigen::Index(b)) =
                    B.covariance(at[a], at[b]);
    }

    // 7. the fitted functions at fixed arguments and their bands
    auto resampleCoefficients = [&](std::size_t r)
    {
        rh::Coefficients c = rep.coefficients;
        for (std::size_t q = 0; q < nk; ++q) member(c, keys[q]) = ok[r][q];
        return c;
    };
    const rh::Coefficients paper;
    rep.fixedPoints.clear();
    for (const StableFunction& fn : stableFunctions())
    {
        const StageResult* st = nullptr;
        for (const StageResult& s : rep.stages)
        {
            if (s.name == fn.name && !s.fitted.empty() && !s.x.empty()) st = &s;
        }
        if (st)
        {
            const auto mm = std::minmax_element(st->x.begin(), st->x.end());
            for (double x : fn.candidates)
            {
                if (x < *mm.first || x > *mm.second) continue;
                FixedPointValue fp;
                fp.function = fn.name;
                fp.variable = fn.variable;
                fp.x = x;
                fp.value = fn.value(x, rep.coefficients);
                fp.paper = fn.value(x, paper);
                std::vector<double> v;
                for (std::size_t r = 0; r < ok.size(); ++r)
                    v.push_back(fn.value(x, resampleCoefficients(r)));
                fp.stdError = sampleStdDev(v);
                rep.fixedPoints.push_back(fp);
            }
        }
        CurveBand band;
        band.function = fn.name;
        band.x = logspace(fn.curveLo, fn.curveHi, 200);
        for (double x : band.x)
        {
            std::vector<double> v;
            for (std::size_t r = 0; r < ok.size(); ++r)
                v.push_back(fn.value(x, resampleCoefficients(r)));
            band.lo.push_back(quantile(v, 0.16));
            band.hi.push_back(quantile(v, 0.84));
        }
        B.bands.push_back(band);
    }
}


void addReplicaSpread
(
    FitReport& pooled,
    const std::vector<FitReport>& perReplica
)
{
    pooled.replicas = std::max<std::size_t>(1, perReplica.size());
    if (perReplica.size() < 2) return;
    for (std::size_t k = 0; k < rh::nCoefficientKeys; ++k)
    {
        CoefficientEstimate& e = pooled.estimates[k];
        if (!e.fitted) continue;
        std::vector<double> v;
        for (const FitReport& r : perReplica)
        {
            if (r.estimates[k].fitted) v.push_back(r.estimates[k].value);
        }
        if (v.size() != perReplica.size()) continue;
        e.stdErrorReplicas = sampleStdDev(v)/std::sqrt(double(v.size()));
        const double boot = std::isfinite(e.stdErrorBootstrap)
                          ? e.stdErrorBootstrap : e.stdErrorNaive;
        e.stdError = std::max(boot, e.stdErrorReplicas);
    }
}

} // namespace calibration
} // namespace demcore
