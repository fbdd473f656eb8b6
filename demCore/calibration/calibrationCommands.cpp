#include "calibrationCommands.hpp"

#include "cgOutput.hpp"
#include "coarseGraining.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace demcore
{

namespace
{

using namespace calibration;

constexpr double pi = 3.14159265358979323846;

// Run an action; any error is printed with the command's name and turns
// into CLI11's exit code 1
template<class F>
void guarded(const char* command, F&& f)
{
    try
    {
        f();
    }
    catch (const CLI::ParseError&)
    {
        throw;
    }
    catch (const std::exception& e)
    {
        std::cerr << "demCore " << command << ": error: " << e.what() << "\n";
        throw CLI::RuntimeError(1);
    }
}

//- A run folder (holding snapshots.h5) or a snapshot file
std::string snapshotPath(const std::string& arg)
{
    const fs::path p(arg);
    if (fs::is_directory(p))
    {
        const fs::path f = p/"snapshots.h5";
        if (!fs::exists(f))
        {
            throw std::runtime_error
            (
                "run folder '" + arg + "' has no snapshots.h5"
            );
        }
        return f.string();
    }
    if (!fs::exists(p))
    {
        throw std::runtime_error
        (
            "'" + arg + "' is neither a run folder nor a snapshot file"
        );
    }
    return p.string();
}

struct CgOptions
{
    std::vector<std::string> runs;
    CgSettings s;
    std::string kernel = "gaussian";
    std::vector<double> rRange, zRange, exclR, exclZ;
    double wedgeDeg = notSet;
    double thetaDeg = notSet;
    std::string output;
    bool noCsv = false;
};

void addCg(CLI::App& app)
{
    auto o = std::make_shared<CgOptions>();
    CLI::App* cg = app.add_subcommand
    (
        "cg",
        "Coarse-grain snapshots over a time window on an axisymmetric (r, z) "
        "grid; writes cg.h5 and cg.csv next to each run's snapshots"
    );
    cg->add_option("runs", o->runs, "run folders or snapshot files")
        ->required();
    cg->add_option("--t-start", o->s.tStart, "window start [s]");
    cg->add_option("--t-end", o->s.tEnd, "window end [s]");
    cg->add_option("--stride", o->s.stride, "use every n-th snapshot")
        ->default_val(1);
    cg->add_option("--nr", o->s.nr, "cells in r")->default_val(47);
    cg->add_option("--nz", o->s.nz, "cells in z")->default_val(47);
    cg->add_option("--kernel", o->kernel, "gaussian or lucy")
        ->default_val("gaussian");
    cg->add_option("--width", o->s.width,
                   "kernel width w [m] (default: mean particle radius)");
    cg->add_option("--cutoff", o->s.cutoff, "kernel cut-off [m] (default 3 w)");
    cg->add_option("--r-range", o->rRange, "grid r range [m]")
        ->expected(2);
    cg->add_option("--z-range", o->zRange, "grid z range [m]")
        ->expected(2);
    cg->add_option("--wedge-angle", o->wedgeDeg,
                   "wedge angle [deg] (default: parameters or estimated)");
    cg->add_flag("--include-fixed", o->s.includeFixed,
                 "count fixed wall particles in density and velocity");
    cg->add_option("--stiffness", o->s.stiffness, "k [N/m] (default: run)");
    cg->add_option("--gravity", o->s.gravity, "|g| [m/s^2] (default: run)");
    cg->add_option("--sigma", o->s.surfaceTension,
                   "surface tension [N/m] (default: run)");
    cg->add_option("--contact-angle", o->thetaDeg,
                   "contact angle [deg] (default: run, else 20)");
    cg->add_option("--omega", o->s.rotationRate,
                   "rotation rate [rev/s] (default: run)");
    cg->add_option("--fill-height", o->s.fillHeight, "fill height H [m]");
    cg->add_option("--exclude-r", o->exclR,
                   "analysis region in r [m] (default 0.045 0.105)")
        ->expected(2);
    cg->add_option("--exclude-z", o->exclZ,
                   "analysis region in z [m] (default 0.004 0.035)")
        ->expected(2);
    cg->add_option("--centre-fraction", o->s.centreFraction,
                   "band centre: gammaDot > f gammaDot_max(z)")
        ->default_val(0.8);
    cg->add_option("--critical-fraction", o->s.criticalFraction,
                   "critical state: gammaDot > f gammaDot_max(z)")
        ->default_val(0.1);
    cg->add_option("-o,--output", o->output,
                   "output cg.h5 (one run only; default RUN/cg.h5)");
    cg->add_flag("--no-csv", o->noCsv, "do not write the CSV table");

    cg->callback([o]()
    {
        guarded("cg", [&]()
        {
            CgSettings s = o->s;
            s.kernel = kernelTypeFromName(o->kernel);
            if (o->rRange.size() == 2)
            {
                s.rLo = o->rRange[0];
                s.rHi = o->rRange[1];
            }
            if (o->zRange.size() == 2)
            {
                s.zLo = o->zRange[0];
                s.zHi = o->zRange[1];
            }
            if (o->exclR.size() == 2)
            {
                s.excludeRBelow = o->exclR[0];
                s.excludeRAbove = o->exclR[1];
            }
            if (o->exclZ.size() == 2)
            {
                s.excludeZBelow = o->exclZ[0];
                s.excludeZAbove = o->exclZ[1];
            }
            if (!std::isnan(o->wedgeDeg)) s.wedgeAngle = o->wedgeDeg*pi/180;
            if (!std::isnan(o->thetaDeg)) s.contactAngle = o->thetaDeg*pi/180;
            if (!o->output.empty() && o->runs.size() != 1)
            {
                throw std::runtime_error("--output needs exactly one run");
            }
            for (const std::string& run : o->runs)
            {
                const std::string snap = snapshotPath(run);
                const SnapshotFile file(snap);
                const CgResult res = coarseGrain(file, s);
                const fs::path out = o->output.empty()
                    ? fs::path(snap).parent_path()/"cg.h5"
                    : fs::path(o->output);
                writeCgH5(res, out.string());
                if (!o->noCsv)
                {
                    fs::path csv = out;
                    csv.replace_extension(".csv");
                    writeCgCsv(res, csv.string());
                }
                std::cout << "demCore cg: " << snap << ": " << res.nSnapshots
                          << " snapshots (t = " << res.tFirst << " .. "
                          << res.tLast << " s), " << res.nr << " x " << res.nz
                          << " cells, " << res.nCentre << " band-centre / "
                          << res.nCritical << " critical-state cells, p_mean = "
                          << res.pMean << " Pa, Bo_g = "
                          << res.globalBondNumber << " -> " << out.string()
                          << "\n";
            }
        });
    });
}

} // namespace


void addCalibrationCommands(CLI::App& app)
{
    addCg(app);
}

} // namespace demcore
