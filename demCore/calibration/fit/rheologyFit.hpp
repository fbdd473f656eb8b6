// demCore calibration: the paper's fitting sequence (Sec. 4 and 5) on
// coarse-grained runs, calling the rheology core for every formula.
//
//   1. mu_I (mu_o, mu_inf, I_o), Eq. (mu(I)): dry runs, band centre,
//      pg* >= pgStarBulk (f_g ~ 1 there), data mu / f_p(p*) against I.
//      f_p (beta, pStar_o), Eq. (mu(I,P)), stays at the paper's values unless
//      the data reach p* >= softnessSpan pStar_o; then it is fitted jointly
//      (data mu against (I, p*)).
//   2. f_g (aPrime, pgStar_o), Eq. (eq:smallp): dry runs, band centre, data
//      mu / (mu_I f_p) against pg*.
//   3. f_c (a), Eq. (mu): wet runs, band centre, mu / (mu_I f_p f_g) vs Bo.
//   4. f_q (alpha_1, IStar), Eq. (mu(I,P)_small): dry runs, critical state
//      (gammaDot > 0.1 gammaDot_max), p* > pStarCreepMin (the paper's
//      Fig. nonlocal uses p* > 0.003), mu / (mu_I f_p f_g) against I.
// CHOICE: the sequence is repeated nPasses times (default 3); from the
// second pass on each stage divides its data by all the other factors at the
// current coefficients (the first pass is the paper's, which neglects f_g at
// pg* >= 10 and f_q at the band centre, a bias of about 2 % on mu_o).
// Each stage is a Levenberg-Marquardt fit with standard errors from the
// covariance. A stage tries its full parameter set first and falls back to
// smaller sets (e.g. mu_o alone) when the data do not determine them
// (too few points, singular covariance, relative standard error above
// maxRelativeError, or a value at its bound); what was kept and why is in
// the stage's message. Unfitted coefficients keep their start values (the
// paper's appendix table by default).
//
// Also per run: the power law eta* = K I^(alpha - 1), Eq. (flowbehavior),
// fitted in log space to band-centre data with p* >= pStarLarge (the
// paper's Table 2 analogue), and the Sec. 6.1 shear-band analysis.
#pragma once

#include "cg/coarseGraining.hpp"
#include "fit/levenbergMarquardt.hpp"
#include "fit/shearBandFit.hpp"

#include "rheologyCore.H"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <limits>
#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace demcore
{
namespace calibration
{

namespace rh = granular::rheology;

struct FitPoint
{
    std::size_t run = 0;
    std::size_t cell = 0;             //!< index iz*nr + ir in its run
    double r = 0, z = 0;
    double I = 0, pStar = 0, pgStar = 0, Bo = 0, mu = 0, etaStar = 0;
    bool centre = false, critical = false, dry = true;
};

struct FitSettings
{
    rh::Coefficients start;           //!< start and fixed values
    double pgStarBulk = 10;
    double pStarCreepMin = 0.003;
    double pStarLarge = 0.006;
    double softnessSpan = 0.1;
    double maxRelativeError = 1.0;
    std::size_t minPointsPerParameter = 3;
    int nPasses = 3;                  //!< 1: the paper's single pass

    //- The joint refinement of all fitted coefficients (uncertainty.hpp).
    //  CHOICE: off by default. On the quick campaign's data it is accepted
    //  in some realizations only (mu_o trades against f_g and f_q); where
    //  it was, it estimated another quantity than the sequential stages
    //  (mu_o 0.142 +- 0.004 against 0.146 .. 0.171 sequentially in five
    //  other seeds), so the estimator changed with the realization
    bool jointFit = false;
    //- Bootstrap resamples of the error estimate (0: naive errors only)
    std::size_t resamples = 200;
    std::uint64_t bootstrapSeed = 20170413;
    //- Stage name -> the keys it fits, no fallback, no acceptance checks
    //  (the bootstrap refits each resample with the full fit's choice)
    std::map<std::string, std::vector<std::string>> forcedStageKeys;
    //- Stage name -> how many of its preferred candidate sets to pass over
    //  (set by fitRheology when the bootstrap errors rule them out)
    std::map<std::string, std::size_t> skippedCandidates;

    std::string protocol = "sequential"; //!< or "paper" (paperProtocol.hpp)
};

struct StageResult
{
    std::string name;                 //!< mu_I, f_g, f_c, f_q
    std::string formula;
    std::vector<std::string> fitted;  //!< keys fitted
    std::size_t nPoints = 0;
    double residualStd = 0;
    std::string message;
    std::vector<double> x, y;         //!< the data used (x: stage variable)
    std::vector<std::size_t> run;
    std::vector<std::size_t> cell;    //!< of each point in its run
    std::vector<double> mu;           //!< the point's mu (y = mu / others)
};

struct CoefficientEstimate
{
    double value = 0;
    //- The reported error: the bootstrap's (and the replicas' spread, the
    //  larger of the two) when available, else the naive one
    double stdError = 0;
    //- From the covariance of the last fit that set the value (sequential
    //  stage or joint fit), cells and snapshots taken as independent
    double stdErrorNaive = 0;
    double stdErrorBootstrap = std::numeric_limits<double>::quiet_NaN();
    double stdErrorReplicas = std::numeric_limits<double>::quiet_NaN();
    std::size_t nPoints = 0;
    bool fitted = false;
    std::string stage;
};

struct PowerLawFit
{
    bool fitted = false;
    double K = 0, seK = 0, alphaMinus1 = 0, seAlphaMinus1 = 0;
    std::size_t nPoints = 0;
    std::string message;
};

struct RunSummary
{
    std::string source;
    double surfaceTension = 0, BoG = 0, pMean = 0, rotationRate = 0;
    rh::MaterialProperties material;
    std::size_t nCentre = 0, nCritical = 0, nSnapshots = 0;
    double tFirst = 0, tLast = 0;
    std::string creatorVersion;
    PowerLawFit powerLaw;
    ShearBandAnalysis band;
};

//- Decorrelation of one run's fields and the bootstrap's block length
struct RunDecorrelation
{
    CgDecorrelation fields;
    std::size_t nSlices = 0;
    std::size_t blockLength = 0;      //!< [slices]
};

//- The joint refinement: every fitted coefficient at once, least squares on
//  mu over the points of all stages, weights 1/sigma_mu of each cell
struct JointFitResult
{
    bool done = false;
    std::string message;
    std::vector<std::string> keys;
    std::vector<double> values;
    std::size_t nPoints = 0;
    double chi2PerDof = 0;
    bool weighted = false;            //!< bootstrap sigma_mu per cell
    Eigen::MatrixXd covarianceNaive;  //!< s^2 (J^T J)^-1
    Eigen::MatrixXd covariance;       //!< bootstrap (empty: none)
};

//- A fitted function at a fixed argument inside the data's range: stable
//  when the coefficients are correlated
struct FixedPointValue
{
    std::string function;             //!< mu_I, f_g, f_c, f_q
    std::string variable;             //!< I, pg*, Bo
    double x = 0, value = 0;
    double stdError = std::numeric_limits<double>::quiet_NaN();
    double paper = 0;                 //!< the paper's appendix function
};

//- The bootstrap's confidence band of a fitted curve (16 and 84 % points)
struct CurveBand
{
    std::string function;
    std::vector<double> x, lo, hi;
};

struct BootstrapSummary
{
    std::size_t requested = 0, succeeded = 0;
    std::uint64_t seed = 0;
    std::string method;               //!< one line, for the dictionary
    std::vector<std::string> keys;    //!< the resampled coefficients
    Eigen::MatrixXd covariance, correlation;
    std::vector<CurveBand> bands;
};

//- The paper protocol's f_q of one rotation rate (paperProtocol.hpp)
struct RateCreepFit
{
    double rotationRate = 0;          //!< |Omega| [rev/s]
    std::size_t nPoints = 0, nRuns = 0;
    bool fitted = false;
    //- se*: the block bootstrap's standard deviation when it ran (at
    //  least 10 resamples fitted this rate), else the naive one
    double IStar = 0, seIStar = 0;
    double alpha_1 = 0, seAlpha_1 = 0;   //!< shared by the rates
    double seIStarNaive = 0, seAlpha_1Naive = 0;   //!< least-squares
    std::size_t nResamples = 0;          //!< bootstrap resamples used
};

//- I* against Omega: I* = c Omega^s and the linear I* = b Omega
struct RateScalingFit
{
    std::size_t nRates = 0;
    bool powerFitted = false, linearFitted = false;
    double c = 0, seC = 0, s = 0, seS = 0;   //!< Omega in rev/s
    double b = 0, seB = 0;
    std::string message;
};

struct FitReport
{
    rh::Coefficients coefficients;
    std::array<CoefficientEstimate, rh::nCoefficientKeys> estimates;
    std::vector<StageResult> stages;
    std::vector<RunSummary> runs;
    std::vector<FitPoint> points;
    std::vector<std::string> messages;

    std::string protocol = "sequential";  //!< "sequential + joint" ...
    JointFitResult joint;
    std::vector<RunDecorrelation> decorrelation;   //!< per run
    BootstrapSummary bootstrap;
    std::vector<FixedPointValue> fixedPoints;
    //- Bootstrap standard deviation of mu per run and cell (empty: none)
    std::vector<std::vector<double>> sigmaMu;
    std::size_t replicas = 1;             //!< independent realizations pooled
    std::vector<std::uint64_t> seeds;     //!< of the realizations, if known
    std::vector<RateCreepFit> creepPerRate;   //!< paper protocol only
    RateScalingFit IStarScaling;              //!< paper protocol only
};

//- A number with 4 significant digits, for messages
std::string shortNumber(double v);

//- n points from a to b, equally spaced in log (the curves of the plots)
std::vector<double> logspace(double a, double b, std::size_t n);

//- The index of a coefficient key in rheologyCore's coefficientKeys();
//  throws std::invalid_argument naming an unknown key
std::size_t coefficientIndex(const std::string& key);

//- The index of a coefficient member in rheologyCore's coefficientKeys()
//  (the table owns the names); std::logic_error for a member not in it
std::size_t coefficientIndex(double granular::rheology::Coefficients::* member);

//- The data points of the runs (included cells with finite mu, I, p > 0)
std::vector<FitPoint> fitPoints(const std::vector<CgResult>& runs);

//- The sequential stages only (no joint fit, no bootstrap, no per-run
//  analysis): coefficients, estimates with naive errors, stages
FitReport fitSequential
(
    const std::vector<FitPoint>& points,
    std::size_t nDry,
    std::size_t nWet,
    const FitSettings& settings
);

//- One fit of a protocol, without errors and without the per-run
//  analysis: the sequential stages (fitSequentialOnce) or the paper's steps
//  (paperProtocol.hpp). fitWithErrors calls it on the data and the
//  bootstrap on every resample, with the stage choice of the data's fit
//  forced (FitSettings::forcedStageKeys)
using ProtocolFit = std::function<FitReport(const std::vector<CgResult>& runs,
                                            const FitSettings& settings)>;

//- Called for every bootstrap resample r (of the last round) with its
//  report, or nullptr when its refit failed: a protocol's own outputs
//  beyond the coefficients (the paper's per-rate I*) get their errors so
using ResampleObserver = std::function<void(std::size_t r,
                                            const FitReport* resample)>;

//- fitSequential on fitPoints(runs): the default protocol's ProtocolFit
FitReport fitSequentialOnce
(
    const std::vector<CgResult>& runs,
    const FitSettings& settings
);

//- A protocol's fit with the errors that hold: once(runs), the joint fit
//  and the block bootstrap (estimateUncertainty, uncertainty.hpp), repeated
//  with fewer coefficients while a bootstrap error is above
//  maxRelativeError of its value (at most 4 rounds), then the per-run
//  analysis; rep.protocol = protocol (or "... + joint")
FitReport fitWithErrors
(
    const std::vector<CgResult>& runs,
    const FitSettings& settings,
    const ProtocolFit& once,
    const std::string& protocol,
    const ResampleObserver& observe = ResampleObserver()
);

//- The whole default fit: fitWithErrors with fitSequentialOnce; throws
//  std::invalid_argument for no runs
FitReport fitRheology
(
    const std::vector<CgResult>& runs,
    const FitSettings& settings = FitSettings()
);

//- The power law of one run's points (used by fitRheology)
PowerLawFit fitPowerLaw
(
    const std::vector<FitPoint>& points,
    std::size_t run,
    double pStarLarge
);

//- One stage of a fit sequence (public so that another protocol,
//  paperProtocol.cpp, runs its stages through the same machinery):
//  candidates are the parameter sets to try, preferred first; y is the data
//  value and model the model value of a point for coefficients c
struct FitStage
{
    std::string name;
    std::string formula;
    std::vector<std::vector<double rh::Coefficients::*>> candidates;
    std::function<bool(const FitPoint&)> select;
    std::function<double(const FitPoint&)> x;
    std::function<double(const rh::Coefficients&, const FitPoint&)> y;
    std::function<double(const rh::Coefficients&, const FitPoint&)> model;
};

//- Run one stage on the points: fits the first candidate the data
//  determine, updates report.coefficients and estimates, appends the
//  stage's result (its data, what was fitted and why)
void runFitStage
(
    const FitStage& stage,
    const std::vector<FitPoint>& points,
    const FitSettings& settings,
    FitReport& report
);

//- The parameter sets a stage tries, preferred first, after the settings:
//  a bootstrap resample's forcedStageKeys for the stage (exactly those
//  keys, or none when the data's fit fitted none), else the candidates
//  less the first skippedCandidates ones (each named in msg). runFitStage
//  and the paper protocol's per-rate f_q step both choose through it
std::vector<std::vector<double rh::Coefficients::*>> stageCandidates
(
    const std::string& stage,
    const std::vector<std::vector<double rh::Coefficients::*>>& candidates,
    const FitSettings& settings,
    std::ostream& msg
);

//- Whether nPoints data can determine nParameters coefficients: at least
//  settings.minPointsPerParameter per coefficient and more points than
//  coefficients; else false and "(names): n points, need N; " on msg
bool enoughPointsFor
(
    std::size_t nPoints,
    std::size_t nParameters,
    const FitSettings& settings,
    const std::string& names,
    std::ostream& msg
);

//- One candidate set's Levenberg-Marquardt fit (every stage and the paper
//  protocol's per-rate f_q step): levenbergMarquardt(problem, start) into
//  fit; a failure gives false and "(names): reason; " on msg
bool fitCandidate
(
    const LmProblem& problem,
    const Eigen::VectorXd& start,
    const std::string& names,
    std::ostream& msg,
    LmResult& fit
);

//- The search bounds the stages use for a coefficient (inside validate()'s
//  ranges)
void coefficientSearchBounds
(
    double rh::Coefficients::* member,
    double& lower,
    double& upper
);

} // namespace calibration
} // namespace demcore
