#include "coefficientDictionary.hpp"
#include "cgOutput.hpp"
#include "paperProtocol.hpp"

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
        << "// Each line: value; // +- standard error, points used, stage "
           "(or 'fixed': not\n"
        << "// determined by the data, kept at its start value); the "
           "paper's appendix value.\n"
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
            os << "+- " << e.stdError << ", " << e.nPoints << " points, "
               << e.stage;
        }
        else
        {
            os << "fixed";
        }
        os << "; paper " << paper.*(key.member) << "\n"
           << std::setprecision(9);
    }

    os << "\n// Fit stages:\n";
    for (const StageResult& s : rep.stages)
    {
        os << "//   " << s.name << " [" << s.formula << "]: "
           << oneLine(s.message) << "\n";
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
