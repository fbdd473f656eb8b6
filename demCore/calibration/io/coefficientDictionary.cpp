#include "io/coefficientDictionary.hpp"
#include "io/cgOutput.hpp"
#include "io/fitOutput.hpp"
#include "fit/paperProtocol.hpp"

#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace demcore
{
namespace calibration
{

namespace
{

std::string utcNow()
{
    const std::time_t t =
        std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm tm{};
    gmtime_r(&t, &tm);
    std::ostringstream os;
    os << std::put_time(&tm, "%Y-%m-%d %H:%M:%S UTC");
    return os.str();
}

// A comment line never contains a newline or the end of a C comment
std::string oneLine(std::string s)
{
    for (char& c : s)
    {
        if (c == '\n' || c == '\r') c = ' ';
    }
    return s;
}

} // namespace


std::string coefficientDictionary
(
    const FitReport& rep,
    const std::string& objectName
)
{
    const rh::Coefficients paper;
    std::ostringstream os;
    os  << "/*--------------------------------*- C++ -*----------------------"
           "------------*\\\n"
        << "  =========                 |\n"
        << "  \\\\      /  F ield         | OpenFOAM: The Open Source CFD "
           "Toolbox\n"
        << "   \\\\    /   O peration     |\n"
        << "    \\\\  /    A nd           | Generalized mu(I) coefficients "
           "from demCore fit\n"
        << "     \\\\/     M anipulation  |\n"
        << "\\*-------------------------------------------------------------"
           "--------------*/\n"
        << "FoamFile\n{\n"
        << "    version     2.0;\n"
        << "    format      ascii;\n"
        << "    class       dictionary;\n"
        << "    object      " << objectName << ";\n"
        << "}\n"
        << "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * "
           "* * * * * * //\n\n"
        << "// Coefficients of mu(I, p*, pg*, Bo) = mu_I(I) f_g(pg*) f_q(I) "
           "f_c(Bo) f_p(p*)\n"
        << "// (Roy, Luding & Weinhart, New J. Phys. 19 (2017) 043014), "
           "fitted by demCore fit\n"
        << "// (calibration " << calibrationVersion() << ") on "
        << utcNow() << ".\n"
        << "// Protocol: " << rep.protocol << ". Errors: "
        << oneLine(rep.bootstrap.method.empty()
                   ? std::string("naive least-squares covariance")
                   : rep.bootstrap.method) << ".\n";
    if (rep.replicas > 1 || !rep.seeds.empty())
    {
        os << "// Realizations: " << rep.replicas << " (packing seeds";
        for (std::uint64_t sd : rep.seeds) os << " " << sd;
        if (rep.seeds.empty()) os << " not recorded";
        os << ")" << (rep.replicas > 1 ? "; the error is the larger of the "
                      "bootstrap's and the replicas' spread / sqrt(N)" : "")
           << ".\n";
    }
    os  << "// Each line: value; // +- standard error (the honest one, see "
           "above), naive\n"
        << "// covariance error (cells and snapshots taken as independent), "
           "points used, stage\n"
        << "// (or 'fixed': not determined by the data, kept at its start "
           "value); the paper's\n"
        << "// appendix value.\n"
        << "// Fit protocol " << oneLine(protocolDescription(rep.protocol))
        << "\n\n";

    os << std::setprecision(9);
    for (std::size_t k = 0; k < rh::nCoefficientKeys; ++k)
    {
        const rh::CoefficientKey& key = rh::coefficientKeys()[k];
        const CoefficientEstimate& e = rep.estimates[k];
        std::ostringstream line;
        line << std::setprecision(9) << rep.coefficients.*(key.member) << ";";
        os << std::left << std::setw(12) << key.key << std::setw(18)
           << line.str() << "// ";
        os << std::setprecision(3);
        if (e.fitted)
        {
            os << "+- " << e.stdError << " (naive " << e.stdErrorNaive
               << "), " << e.nPoints << " points, " << e.stage;
        }
        else
        {
            os << "fixed";
        }
        os << "; paper " << paper.*(key.member) << "\n"
           << std::setprecision(9);
    }

    if (rep.joint.done && rep.bootstrap.correlation.rows() > 0)
    {
        os << "\n// Correlation of the fitted coefficients (bootstrap):\n";
        printCorrelationMatrix(os, rep.bootstrap, "//   ");
    }
    if (!rep.fixedPoints.empty())
    {
        os << "\n// The fitted functions inside the data (stable when the "
              "coefficients are correlated):\n" << std::setprecision(4);
        for (const FixedPointValue& f : rep.fixedPoints)
            os << "//   " << f.function << "(" << f.variable << " = " << f.x
               << ") = " << f.value << " +- " << f.stdError << "; paper "
               << f.paper << "\n";
    }
    os << std::setprecision(9);
    os << "\n// Fit stages:\n";
    for (const StageResult& s : rep.stages)
    {
        os << "//   " << s.name << " [" << s.formula << "]: "
           << oneLine(s.message) << "\n";
    }
    if (!rep.joint.message.empty())
    {
        os << "//   joint: " << oneLine(rep.joint.message) << "\n";
    }
    if (!rep.creepPerRate.empty())
    {
        os << "// I* per rotation rate (f_q, alpha_1 shared):\n"
           << std::setprecision(4);
        for (const RateCreepFit& r : rep.creepPerRate)
        {
            os << "//   Omega " << r.rotationRate << " rev/s: I* " << r.IStar
               << " +- " << r.seIStar << ", " << r.nPoints << " points\n";
        }
        const RateScalingFit& sc = rep.IStarScaling;
        if (sc.powerFitted)
            os << "//   I* = c Omega^s: c " << sc.c << " +- " << sc.seC
               << ", s " << sc.s << " +- " << sc.seS << "\n";
        if (sc.linearFitted)
            os << "//   I* = b Omega: b " << sc.b << " +- " << sc.seB
               << " s/rev\n";
        os << std::setprecision(9);
    }
    if (!rep.messages.empty())
    {
        os << "// Notes:\n";
        for (const std::string& m : rep.messages)
        {
            os << "//   " << oneLine(m) << "\n";
        }
    }
    os << std::setprecision(6);
    os << "// DEM inputs (" << rep.runs.size() << " run(s)):\n";
    for (const RunSummary& r : rep.runs)
    {
        os << "//   " << oneLine(r.source) << ": demCore " << r.creatorVersion
           << ", sigma " << r.surfaceTension << " N/m, Bo_g " << r.BoG
           << ", p_mean " << r.pMean << " Pa, d " << r.material.d
           << " m, rho_p " << r.material.rho << " kg/m^3, k "
           << r.material.k << " N/m, g " << r.material.g << " m/s^2, Omega "
           << r.rotationRate << " rev/s, " << r.nSnapshots
           << " snapshots t = " << r.tFirst << " .. " << r.tLast << " s, "
           << r.nCentre << " centre / " << r.nCritical
           << " critical cells\n";
    }
    if (!rep.decorrelation.empty())
    {
        os << "// Decorrelation (integrated autocorrelation time of mu and "
              "gammaDot over the critical-state cells) and bootstrap block:\n";
        for (std::size_t k = 0; k < rep.decorrelation.size(); ++k)
        {
            const RunDecorrelation& d = rep.decorrelation[k];
            os << "//   run " << k << ": tau_int " << d.fields.seconds()
               << " s (" << d.fields.tauMu << " / " << d.fields.tauGammaDot
               << " slices of " << d.fields.sliceDuration << " s), block "
               << d.blockLength << " of " << d.nSlices << " slices\n";
        }
    }
    os << "\n// *************************************************************"
          "************ //\n";
    return os.str();
}

void writeCoefficientDictionary
(
    const FitReport& rep,
    const std::string& path
)
{
    const std::string name = std::filesystem::path(path).filename().string();
    std::ofstream os(path);
    if (!os)
    {
        throw std::runtime_error("cannot write dictionary '" + path + "'");
    }
    os << coefficientDictionary(rep, name);
}

} // namespace calibration
} // namespace demcore
