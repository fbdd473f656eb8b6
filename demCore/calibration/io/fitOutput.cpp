#include "io/fitOutput.hpp"
#include "io/cgOutput.hpp"
#include "demcore/io/Hdf5File.hpp"
#include "campaign/campaign.hpp"
#include "campaign/installLayout.hpp"
#include "fit/uncertainty.hpp"
#include "fit/paperProtocol.hpp"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <stdexcept>

namespace demcore
{
namespace calibration
{

namespace rh = granular::rheology;

namespace
{

template<class F>
void curve(H5File& f, const std::string& g, const std::vector<double>& x,
           F&& fn)
{
    std::vector<double> y;
    for (double v : x) y.push_back(fn(v));
    f.writeDouble(g + "/x", x, {x.size()});
    f.writeDouble(g + "/y", y, {y.size()});
}

std::vector<double> flat(const Eigen::MatrixXd& m)
{
    std::vector<double> v;
    for (Eigen::Index a = 0; a < m.rows(); ++a)
        for (Eigen::Index b = 0; b < m.cols(); ++b) v.push_back(m(a, b));
    return v;
}

// The joint fit, the bootstrap (covariance, correlation, bands), the
// decorrelation of every run and the functions at fixed arguments
void writeUncertainty(H5File& f, const FitReport& rep)
{
    const JointFitResult& J = rep.joint;
    f.createGroup("/joint");
    f.writeAttribute("/joint", "done", std::int64_t(J.done));
    f.writeAttribute("/joint", "message", J.message);
    f.writeAttribute("/joint", "nPoints", std::int64_t(J.nPoints));
    f.writeAttribute("/joint", "chi2PerDof", J.chi2PerDof);
    f.writeAttribute("/joint", "weighted", std::int64_t(J.weighted));
    if (J.done)
    {
        const hsize_t m = J.keys.size();
        f.writeStrings("/joint/keys", J.keys);
        f.writeDouble("/joint/value", J.values, {m});
        f.writeDouble("/joint/covarianceNaive", flat(J.covarianceNaive),
                      {m, m});
        if (J.covariance.rows() == Eigen::Index(m))
            f.writeDouble("/joint/covariance", flat(J.covariance), {m, m});
    }
    const BootstrapSummary& B = rep.bootstrap;
    f.createGroup("/bootstrap");
    f.writeAttribute("/bootstrap", "method", B.method);
    f.writeAttribute("/bootstrap", "requested", std::int64_t(B.requested));
    f.writeAttribute("/bootstrap", "succeeded", std::int64_t(B.succeeded));
    f.writeAttribute("/bootstrap", "seed", std::int64_t(B.seed));
    if (B.covariance.rows() > 0)
    {
        const hsize_t m = B.keys.size();
        f.writeStrings("/bootstrap/keys", B.keys);
        f.writeDouble("/bootstrap/covariance", flat(B.covariance), {m, m});
        f.writeDouble("/bootstrap/correlation", flat(B.correlation), {m, m});
    }
    for (const CurveBand& b : B.bands)
    {
        const std::string g = "/bands/" + b.function;
        f.writeDouble(g + "/x", b.x, {b.x.size()});
        f.writeDouble(g + "/lo", b.lo, {b.lo.size()});
        f.writeDouble(g + "/hi", b.hi, {b.hi.size()});
    }
    std::vector<double> tauMu, tauGd, dt, block, nSl, cells;
    for (const RunDecorrelation& d : rep.decorrelation)
    {
        tauMu.push_back(d.fields.tauMu);
        tauGd.push_back(d.fields.tauGammaDot);
        dt.push_back(d.fields.sliceDuration);
        block.push_back(double(d.blockLength));
        nSl.push_back(double(d.nSlices));
        cells.push_back(double(d.fields.cells));
    }
    const hsize_t nr = tauMu.size();
    f.writeDouble("/decorrelation/tauMu", tauMu, {nr});
    f.writeDouble("/decorrelation/tauGammaDot", tauGd, {nr});
    f.writeDouble("/decorrelation/sliceDuration", dt, {nr});
    f.writeDouble("/decorrelation/blockLength", block, {nr});
    f.writeDouble("/decorrelation/nSlices", nSl, {nr});
    f.writeDouble("/decorrelation/cells", cells, {nr});
    std::vector<std::string> fn, var;
    std::vector<double> x, v, se, pv;
    for (const FixedPointValue& p : rep.fixedPoints)
    {
        fn.push_back(p.function); var.push_back(p.variable);
        x.push_back(p.x); v.push_back(p.value); se.push_back(p.stdError);
        pv.push_back(p.paper);
    }
    const hsize_t np = fn.size();
    f.createGroup("/fixedPoints");
    if (np > 0)
    {
        f.writeStrings("/fixedPoints/function", fn);
        f.writeStrings("/fixedPoints/variable", var);
        f.writeDouble("/fixedPoints/x", x, {np});
        f.writeDouble("/fixedPoints/value", v, {np});
        f.writeDouble("/fixedPoints/stdError", se, {np});
        f.writeDouble("/fixedPoints/paper", pv, {np});
    }
}

std::ofstream openCsv(const std::filesystem::path& p)
{
    std::ofstream os(p);
    if (!os)
    {
        throw std::runtime_error("cannot write CSV file '" + p.string() + "'");
    }
    os << std::setprecision(10);
    return os;
}

} // namespace


void writeFitH5
(
    const FitReport& rep,
    const std::vector<CgResult>& runs,
    const std::string& path
)
{
    H5File f = H5File::create(path);
    f.writeAttribute("/", "layout", std::string("demCore-fit"));
    f.writeAttribute("/", "layoutVersion", std::int64_t(1));
    f.writeAttribute("/", "creator", std::string("demCore fit"));
    f.writeAttribute("/", "creatorVersion", std::string(calibrationVersion()));
    f.writeAttribute("/", "protocol", rep.protocol);
    writeCreepPerRateH5(f, rep);

    // coefficients, in the order of the core's key table
    const rh::Coefficients paper;
    std::vector<std::string> keys, stage;
    std::vector<double> value, se, n, paperValue, seNaive, seBoot, seRep,
                        paperSe;
    std::vector<std::int8_t> fitted;
    for (std::size_t k = 0; k < rh::nCoefficientKeys; ++k)
    {
        const rh::CoefficientKey& key = rh::coefficientKeys()[k];
        const CoefficientEstimate& e = rep.estimates[k];
        keys.push_back(key.key);
        value.push_back(rep.coefficients.*(key.member));
        se.push_back(e.fitted ? e.stdError : 0.0);
        n.push_back(double(e.nPoints));
        fitted.push_back(e.fitted);
        stage.push_back(e.stage);
        paperValue.push_back(paper.*(key.member));
        seNaive.push_back(e.fitted ? e.stdErrorNaive : 0.0);
        seBoot.push_back(e.stdErrorBootstrap);
        seRep.push_back(e.stdErrorReplicas);
        paperSe.push_back(paperStandardError(key.key));
    }
    const hsize_t nk = keys.size();
    f.writeDouble("/coefficients/stdErrorNaive", seNaive, {nk});
    f.writeDouble("/coefficients/stdErrorBootstrap", seBoot, {nk});
    f.writeDouble("/coefficients/stdErrorReplicas", seRep, {nk});
    f.writeDouble("/coefficients/paperStdError", paperSe, {nk});
    f.writeAttribute("/", "protocol", rep.protocol);
    f.writeAttribute("/", "errorMethod", rep.bootstrap.method);
    f.writeAttribute("/", "replicas", std::int64_t(rep.replicas));
    {
        std::vector<double> sd(rep.seeds.begin(), rep.seeds.end());
        if (!sd.empty()) f.writeAttribute("/", "seeds", sd);
    }
    writeUncertainty(f, rep);
    f.writeStrings("/coefficients/key", keys);
    f.writeDouble("/coefficients/value", value, {nk});
    f.writeDouble("/coefficients/stdError", se, {nk});
    f.writeDouble("/coefficients/nPoints", n, {nk});
    f.writeInt8("/coefficients/fitted", fitted, {nk});
    f.writeStrings("/coefficients/stage", stage);
    f.writeDouble("/coefficients/paper", paperValue, {nk});
    f.writeStrings("/messages", rep.messages);

    // stage data and model curves (core functions)
    const rh::Coefficients& c = rep.coefficients;
    for (const StageResult& s : rep.stages)
    {
        const std::string g = "/stages/" + s.name;
        f.createGroup(g);
        f.writeAttribute(g, "formula", s.formula);
        f.writeAttribute(g, "message", s.message);
        f.writeAttribute(g, "nPoints", std::int64_t(s.nPoints));
        f.writeAttribute(g, "residualStd", s.residualStd);
        std::string fk;
        for (const std::string& k : s.fitted) fk += (fk.empty() ? "" : " ") + k;
        f.writeAttribute(g, "fitted", fk);
        f.writeDouble(g + "/x", s.x, {s.x.size()});
        f.writeDouble(g + "/y", s.y, {s.y.size()});
        std::vector<double> run(s.run.begin(), s.run.end());
        f.writeDouble(g + "/run", run, {run.size()});
        // the error bar of each point: y sigma_mu / mu (bootstrap sigma_mu
        // of its cell; NaN where there is none)
        std::vector<double> yErr(s.y.size(),
                                 std::numeric_limits<double>::quiet_NaN());
        for (std::size_t q = 0; q < s.y.size() && q < s.cell.size(); ++q)
        {
            if (s.run[q] < rep.sigmaMu.size()
             && s.cell[q] < rep.sigmaMu[s.run[q]].size() && s.mu[q] != 0)
                yErr[q] = std::abs(s.y[q]/s.mu[q])
                         *rep.sigmaMu[s.run[q]][s.cell[q]];
        }
        f.writeDouble(g + "/yError", yErr, {yErr.size()});
    }
    curve(f, "/curves/mu_I", logspace(1e-6, 1, 200),
          [&](double I) { return rh::inertialFriction(I, c); });
    curve(f, "/curves/f_g", logspace(1e-2, 1e3, 200),
          [&](double x) { return rh::smallPressureCorrection(x, c); });
    curve(f, "/curves/f_c", logspace(1e-3, 1e2, 200),
          [&](double x) { return rh::cohesionCorrection(x, c); });
    curve(f, "/curves/f_q", logspace(1e-7, 1, 200),
          [&](double x) { return rh::creepCorrection(x, c); });
    // the paper's appendix curves, for comparison
    const rh::Coefficients pc;
    curve(f, "/paperCurves/mu_I", logspace(1e-6, 1, 200),
          [&](double I) { return rh::inertialFriction(I, pc); });
    curve(f, "/paperCurves/f_g", logspace(1e-2, 1e3, 200),
          [&](double x) { return rh::smallPressureCorrection(x, pc); });
    curve(f, "/paperCurves/f_c", logspace(1e-3, 1e2, 200),
          [&](double x) { return rh::cohesionCorrection(x, pc); });
    curve(f, "/paperCurves/f_q", logspace(1e-7, 1, 200),
          [&](double x) { return rh::creepCorrection(x, pc); });

    // all points
    {
        const std::vector<FitPoint>& P = rep.points;
        std::vector<double> run, r, z, I, ps, pg, Bo, mu, eta;
        std::vector<std::int8_t> centre, critical;
        for (const FitPoint& p : P)
        {
            run.push_back(double(p.run));
            r.push_back(p.r); z.push_back(p.z); I.push_back(p.I);
            ps.push_back(p.pStar); pg.push_back(p.pgStar); Bo.push_back(p.Bo);
            mu.push_back(p.mu); eta.push_back(p.etaStar);
            centre.push_back(p.centre); critical.push_back(p.critical);
        }
        const hsize_t np = P.size();
        f.writeDouble("/points/run", run, {np});
        f.writeDouble("/points/r", r, {np});
        f.writeDouble("/points/z", z, {np});
        f.writeDouble("/points/I", I, {np});
        f.writeDouble("/points/pStar", ps, {np});
        f.writeDouble("/points/pgStar", pg, {np});
        f.writeDouble("/points/Bo", Bo, {np});
        f.writeDouble("/points/mu", mu, {np});
        f.writeDouble("/points/etaStar", eta, {np});
        f.writeInt8("/points/centre", centre, {np});
        f.writeInt8("/points/critical", critical, {np});
    }

    // per run
    for (std::size_t k = 0; k < rep.runs.size(); ++k)
    {
        const RunSummary& rs = rep.runs[k];
        char name[32];
        std::snprintf(name, sizeof(name), "/runs/%04zu", k);
        const std::string g = name;
        f.createGroup(g);
        f.writeAttribute(g, "source", rs.source);
        f.writeAttribute(g, "surfaceTension", rs.surfaceTension);
        f.writeAttribute(g, "globalBondNumber", rs.BoG);
        f.writeAttribute(g, "pMean", rs.pMean);
        f.writeAttribute(g, "rotationRate", rs.rotationRate);
        f.writeAttribute(g, "d", rs.material.d);
        f.writeAttribute(g, "k", rs.material.k);
        f.writeAttribute(g, "rho", rs.material.rho);
        const PowerLawFit& pl = rs.powerLaw;
        f.writeAttribute(g, "powerLawFitted", std::int64_t(pl.fitted));
        f.writeAttribute(g, "powerLawK", pl.K);
        f.writeAttribute(g, "powerLawSeK", pl.seK);
        f.writeAttribute(g, "powerLawAlphaMinus1", pl.alphaMinus1);
        f.writeAttribute(g, "powerLawSeAlphaMinus1", pl.seAlphaMinus1);
        f.writeAttribute(g, "powerLawPoints", std::int64_t(pl.nPoints));
        f.writeAttribute(g, "powerLawMessage", pl.message);
        if (pl.fitted)
        {
            curve(f, g + "/powerLawCurve", logspace(1e-4, 1, 100),
                  [&](double I)
                  { return rh::powerLawViscosity(I, pl.K,
                                                 pl.alphaMinus1 + 1); });
        }
        const ShearBandAnalysis& b = rs.band;
        const std::string sb = g + "/shearBand";
        f.createGroup(sb);
        f.writeAttribute(sb, "message", b.message);
        f.writeAttribute(sb, "fillHeight", b.fillHeight);
        f.writeAttribute(sb, "bulkDensity", b.bulkDensity);
        f.writeAttribute(sb, "widthFitted", std::int64_t(b.widthFitted));
        f.writeAttribute(sb, "Wtop", b.Wtop);
        f.writeAttribute(sb, "seWtop", b.seWtop);
        f.writeAttribute(sb, "beta", b.beta);
        f.writeAttribute(sb, "seBeta", b.seBeta);
        std::vector<double> cols[14];
        for (const ShearBandRow& row : b.rows)
        {
            const double v[14] = {row.z, row.A, row.B, row.Rc, row.W, row.seA,
                row.seB, row.seRc, row.seW, row.gammaDotMaxPredicted,
                row.gammaDotMaxCg, row.pHydrostatic, row.IMax, row.etaStarMax};
            for (int q = 0; q < 14; ++q) cols[q].push_back(v[q]);
        }
        const char* names[14] = {"z", "A", "B", "Rc", "W", "seA", "seB",
            "seRc", "seW", "gammaDotMaxPredicted", "gammaDotMaxCg",
            "pHydrostatic", "IMax", "etaStarMax"};
        for (int q = 0; q < 14; ++q)
        {
            f.writeDouble(sb + "/" + names[q], cols[q], {cols[q].size()});
        }
        if (b.widthFitted)
        {
            std::vector<double> zz;
            for (int q = 0; q <= 100; ++q) zz.push_back(b.fillHeight*q/100.0);
            curve(f, sb + "/widthCurve", zz, [&](double z)
                  { return rh::shearBandWidth(z, b.Wtop, b.fillHeight,
                                              b.beta); });
        }
        // omega(r) profiles of the CG and the erf fits (core function)
        if (k < runs.size() && runs[k].angularVelocity.size()
                                   == runs[k].nr*runs[k].nz
         && runs[k].rotationRate > 0)
        {
            const CgResult& cg = runs[k];
            std::vector<double> om(cg.nr*cg.nz);
            for (std::size_t q = 0; q < om.size(); ++q)
            {
                om[q] = rh::normalisedAngularVelocity(cg.angularVelocity[q],
                                                      cg.rotationRate);
            }
            f.writeDouble(g + "/omega/r", cg.r, {cg.r.size()});
            f.writeDouble(g + "/omega/z", cg.z, {cg.z.size()});
            f.writeDouble(g + "/omega/omega", om, {cg.nz, cg.nr});
            std::vector<double> fit;
            for (const ShearBandRow& row : b.rows)
                for (double r : cg.r)
                    fit.push_back(rh::shearBandProfile(r, row.A, row.B,
                                                       row.Rc, row.W));
            f.writeDouble(g + "/omega/erfFit", fit, {b.rows.size(), cg.nr});
        }
    }
}


void writeFitCsv(const FitReport& rep, const std::string& folder)
{
    namespace fs = std::filesystem;
    const fs::path dir(folder);
    writeCreepPerRateCsv(rep, folder);
    const rh::Coefficients paper;
    {
        std::ofstream os = openCsv(dir/"coefficients.csv");
        os << "key,value,stdError,nPoints,fitted,stage,paper,stdErrorNaive,"
              "stdErrorBootstrap,stdErrorReplicas,paperStdError,"
              "deviationInCombinedErrors\n";
        for (std::size_t k = 0; k < rh::nCoefficientKeys; ++k)
        {
            const rh::CoefficientKey& key = rh::coefficientKeys()[k];
            const CoefficientEstimate& e = rep.estimates[k];
            os << key.key << "," << rep.coefficients.*(key.member) << ","
               << (e.fitted ? e.stdError : 0.0) << "," << e.nPoints << ","
               << int(e.fitted) << "," << e.stage << ","
               << paper.*(key.member) << ","
               << (e.fitted ? e.stdErrorNaive : 0.0) << ","
               << e.stdErrorBootstrap << "," << e.stdErrorReplicas << ","
               << paperStandardError(key.key) << ","
               << paperDeviation(rep, k) << "\n";
        }
    }
    {
        std::ofstream os = openCsv(dir/"fixedPoints.csv");
        os << "function,variable,x,value,stdError,paper\n";
        for (const FixedPointValue& p : rep.fixedPoints)
            os << p.function << "," << p.variable << "," << p.x << ","
               << p.value << "," << p.stdError << "," << p.paper << "\n";
    }
    {
        std::ofstream os = openCsv(dir/"points.csv");
        os << "run,r,z,I,pStar,pgStar,Bo,mu,etaStar,centre,critical\n";
        for (const FitPoint& p : rep.points)
        {
            os << p.run << "," << p.r << "," << p.z << "," << p.I << ","
               << p.pStar << "," << p.pgStar << "," << p.Bo << "," << p.mu
               << "," << p.etaStar << "," << int(p.centre) << ","
               << int(p.critical) << "\n";
        }
    }
    {
        std::ofstream os = openCsv(dir/"runs.csv");
        os << "run,source,sigma,Bo_g,p_mean,Omega,nCentre,nCritical,"
              "alphaMinus1,seAlphaMinus1,K,seK,powerLawPoints,W_top,seW_top,"
              "beta_W,seBeta_W,fillHeight\n";
        for (std::size_t k = 0; k < rep.runs.size(); ++k)
        {
            const RunSummary& r = rep.runs[k];
            const PowerLawFit& pl = r.powerLaw;
            const ShearBandAnalysis& b = r.band;
            os << k << "," << r.source << "," << r.surfaceTension << ","
               << r.BoG << "," << r.pMean << "," << r.rotationRate << ","
               << r.nCentre << "," << r.nCritical << ",";
            if (pl.fitted)
                os << pl.alphaMinus1 << "," << pl.seAlphaMinus1 << "," << pl.K
                   << "," << pl.seK;
            else
                os << ",,,";
            os << "," << pl.nPoints << ",";
            if (b.widthFitted)
                os << b.Wtop << "," << b.seWtop << "," << b.beta << ","
                   << b.seBeta;
            else
                os << ",,,";
            os << "," << b.fillHeight << "\n";
        }
    }
    {
        std::ofstream os = openCsv(dir/"shearBand.csv");
        os << "run,z,A,B,Rc,W,seRc,seW,gammaDotMaxPredicted,gammaDotMaxCg,"
              "pHydrostatic,IMax,etaStarMax\n";
        for (std::size_t k = 0; k < rep.runs.size(); ++k)
            for (const ShearBandRow& row : rep.runs[k].band.rows)
                os << k << "," << row.z << "," << row.A << "," << row.B << ","
                   << row.Rc << "," << row.W << "," << row.seRc << ","
                   << row.seW << "," << row.gammaDotMaxPredicted << ","
                   << row.gammaDotMaxCg << "," << row.pHydrostatic << ","
                   << row.IMax << "," << row.etaStarMax << "\n";
    }
}

double paperDeviation(const FitReport& rep, std::size_t k)
{
    const rh::CoefficientKey& key = rh::coefficientKeys()[k];
    const CoefficientEstimate& e = rep.estimates[k];
    if (!e.fitted) return std::numeric_limits<double>::quiet_NaN();
    const rh::Coefficients paper;
    const double se = e.stdError, sp = paperStandardError(key.key);
    const double combined = std::sqrt(se*se + sp*sp);
    return (rep.coefficients.*(key.member) - paper.*(key.member))/combined;
}

bool drawPlots(const std::string& fitH5, const std::string& folder)
{
    std::string why;
    const std::string python = plotPython(why);
    if (python.empty())
    {
        std::cerr << "demCore: warning: the plots are not drawn: " << why
                  << "\n  (the fit results are written)\n";
        return false;
    }
    std::string script;
    try
    {
        script = (shippedDir("scripts")/"plotCalibration.py").string();
    }
    catch (const std::exception& e)
    {
        std::cerr << "demCore: warning: the plots are not drawn: " << e.what()
                  << "\n  (the fit results are written)\n";
        return false;
    }
    const std::string cmd = shellWord(python) + " " + shellWord(script) + " "
                          + shellWord(fitH5) + " " + shellWord(folder);
    // our buffered lines first: the script's own lines go to the same
    // terminal (they came out in the middle of the summary)
    std::cout << std::flush;
    if (std::system(cmd.c_str()) != 0)
    {
        std::cerr << "demCore: warning: the plots failed (" << cmd
                  << "); the fit results are written\n";
        return false;
    }
    return true;
}


double paperGlobalBondNumber(double sigma)
{
    // Eq. (Surf) and Eq. (Bol)
    static const double s[] = {0, 0.01, 0.02, 0.04, 0.06, 0.10, 0.20, 0.30,
                               0.40, 0.50};
    static const double b[] = {0, 0.06, 0.12, 0.24, 0.36, 0.60, 1.28, 1.94,
                               2.54, 3.46};
    for (std::size_t k = 0; k < 10; ++k)
    {
        if (std::abs(sigma - s[k]) < 1e-9) return b[k];
    }
    return -1;
}


void printCorrelationMatrix
(
    std::ostream& os,
    const BootstrapSummary& B,
    const std::string& indent
)
{
    os << indent << std::setw(9) << "";
    for (const std::string& k : B.keys) os << std::setw(9) << k;
    os << "\n";
    for (std::size_t a = 0; a < B.keys.size(); ++a)
    {
        os << indent << std::setw(9) << B.keys[a];
        for (std::size_t b = 0; b < B.keys.size(); ++b)
        {
            std::ostringstream c;
            c << std::fixed << std::setprecision(2)
              << B.correlation(Eigen::Index(a), Eigen::Index(b));
            os << std::setw(9) << c.str();
        }
        os << "\n";
    }
}


void printFitSummary
(
    std::ostream& os,
    const FitReport& rep,
    const std::vector<std::string>& names
)
{
    const rh::Coefficients paper;
    const std::ios::fmtflags flags = os.flags();
    const std::streamsize prec = os.precision();
    os << std::setprecision(4)
       << "  protocol: " << rep.protocol << "\n  errors: "
       << (rep.bootstrap.method.empty() ? std::string("naive covariance")
                                         : rep.bootstrap.method) << "\n";
    for (std::size_t k = 0; k < rep.decorrelation.size(); ++k)
    {
        const RunDecorrelation& d = rep.decorrelation[k];
        os << "  decorrelation time " << std::left << std::setw(14)
           << (k < names.size() ? names[k] : std::to_string(k))
           << " tau_int = " << d.fields.seconds() << " s (mu "
           << d.fields.tauMu << ", gammaDot " << d.fields.tauGammaDot
           << " slices of " << d.fields.sliceDuration << " s, "
           << d.fields.cells << " cells); block " << d.blockLength << " of "
           << d.nSlices << " slices\n";
    }
    os << "  this fit vs the paper (value +- error; naive covariance error; "
          "paper appendix +- its error; deviation in combined errors):\n"
       << "    " << std::left << std::setw(9) << "key" << std::setw(12)
       << "value" << std::setw(12) << "+- error" << std::setw(12)
       << "naive" << std::setw(12) << "replicas" << std::setw(20)
       << "paper" << std::setw(10) << "dev" << "[points, stage]\n";
    for (std::size_t k = 0; k < rh::nCoefficientKeys; ++k)
    {
        const rh::CoefficientKey& key = rh::coefficientKeys()[k];
        const CoefficientEstimate& e = rep.estimates[k];
        std::ostringstream pp;
        pp << paper.*(key.member);
        if (paperStandardError(key.key) > 0)
            pp << " +- " << paperStandardError(key.key);
        os << "    " << std::left << std::setw(9) << key.key << std::setw(12)
           << rep.coefficients.*(key.member);
        if (e.fitted)
        {
            std::ostringstream rs;
            if (std::isfinite(e.stdErrorReplicas)) rs << e.stdErrorReplicas;
            else rs << "-";
            os << std::setw(12) << e.stdError << std::setw(12)
               << e.stdErrorNaive << std::setw(12) << rs.str()
               << std::setw(20) << pp.str() << std::setw(10)
               << paperDeviation(rep, k) << "[" << e.nPoints << ", "
               << e.stage << "]";
        }
        else
        {
            os << std::setw(12) << "(fixed)" << std::setw(12) << ""
               << std::setw(12) << "" << std::setw(20) << pp.str();
        }
        os << "\n";
    }
    const BootstrapSummary& B = rep.bootstrap;
    if (B.correlation.rows() > 1)
    {
        os << "  correlation matrix (bootstrap):\n";
        printCorrelationMatrix(os, B, "    ");
    }
    if (rep.joint.done && rep.joint.covarianceNaive.rows() > 1)
    {
        os << "  covariance (joint fit, naive):\n";
        for (Eigen::Index a = 0; a < rep.joint.covarianceNaive.rows(); ++a)
        {
            os << "    " << std::setw(9) << rep.joint.keys[std::size_t(a)];
            for (Eigen::Index b = 0; b < rep.joint.covarianceNaive.cols(); ++b)
                os << std::setw(11) << rep.joint.covarianceNaive(a, b);
            os << "\n";
        }
    }
    if (!rep.fixedPoints.empty())
    {
        os << "  fitted functions at fixed arguments (bootstrap errors; "
              "paper):\n";
        for (const FixedPointValue& f : rep.fixedPoints)
            os << "    " << f.function << "(" << f.variable << " = " << f.x
               << ") = " << f.value << " +- " << f.stdError << "   paper "
               << f.paper << "   diff " << f.value - f.paper << "\n";
    }
    if (!rep.joint.message.empty())
        os << "    joint: " << rep.joint.message << "\n";
    for (const StageResult& s : rep.stages)
        os << "    stage " << s.name << ": " << s.message << "\n";
    for (const std::string& m : rep.messages)
        os << "    note: " << m << "\n";
    os << "    protocol: " << protocolDescription(rep.protocol) << "\n";
    os << "\n  run            sigma [N/m]   Bo_g      paper Bo_g   "
          "alpha-1 (power law)   W_top [m], beta of W(z)\n";
    for (std::size_t k = 0; k < rep.runs.size(); ++k)
    {
        const RunSummary& r = rep.runs[k];
        const double pb = paperGlobalBondNumber(r.surfaceTension);
        std::ostringstream pbs;
        if (pb >= 0) pbs << pb; else pbs << "-";
        os << "  " << std::left << std::setw(14)
           << (k < names.size() ? names[k] : std::to_string(k)) << " "
           << std::setw(13) << r.surfaceTension << " " << std::setw(9)
           << r.BoG << " " << std::setw(12) << pbs.str() << " ";
        std::ostringstream pl;
        if (r.powerLaw.fitted)
            pl << r.powerLaw.alphaMinus1 << " +- " << r.powerLaw.seAlphaMinus1;
        else
            pl << "-";
        os << std::setw(21) << pl.str() << " ";
        if (r.band.widthFitted)
            os << r.band.Wtop << ", " << r.band.beta << " +- "
               << r.band.seBeta;
        else
            os << "-";
        os << "\n";
    }
    if (rep.protocol == "paper")
    {
        printPaperProtocol(os, rep);
    }
    os.flags(flags);
    os.precision(prec);
}

} // namespace calibration
} // namespace demcore
