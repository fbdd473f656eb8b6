#include "calibrationCommands.hpp"
#include "demcore/core/Error.hpp"

#include "campaign/campaign.hpp"
#include "io/cgOutput.hpp"
#include "cg/coarseGraining.hpp"
#include "io/coefficientDictionary.hpp"
#include "io/fitOutput.hpp"
#include "io/paraviewOutput.hpp"
#include "io/profileTable.hpp"
#include "campaign/installLayout.hpp"
#include "fit/paperProtocol.hpp"
#include "fit/rheologyFit.hpp"
#include "fit/shearBandFit.hpp"
#include "campaign/slurmScript.hpp"


#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <iostream>
#include <memory>
#include <sstream>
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
        std::cerr << "demCore " << command << ": error: " << shortened(e.what()) << "\n";
        throw CLI::RuntimeError(1);
    }
}

//- A file given directly, or the file `name` inside a given folder
std::string fileOrInFolder
(
    const std::string& arg,
    const char* name,
    const char* hint
)
{
    const fs::path p(arg);
    if (fs::is_directory(p))
    {
        const fs::path f = p/name;
        if (!fs::exists(f))
        {
            throw std::runtime_error
            (
                "folder '" + arg + "' has no " + name + hint
            );
        }
        return f.string();
    }
    if (!fs::exists(p))
    {
        throw std::runtime_error
        (
            "'" + arg + "' is neither a folder nor a file"
        );
    }
    return p.string();
}

//- A number option's check: nan and inf are refused by name (cg's
//  settings use nan for "not given", so a nan would silently mean the
//  default); text is left to the option's conversion, which names it
const CLI::Validator finiteNumber
(
    [](std::string& text) -> std::string
    {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0' || std::isfinite(v))
        {
            return std::string();
        }
        return "'" + text + "' is not a finite number";
    },
    "FINITE"
);

//- Add finiteNumber to the named options of a command
void requireFinite(CLI::App* app, std::initializer_list<const char*> names)
{
    for (const char* name : names)
    {
        app->get_option(name)->check(finiteNumber);
    }
}

struct CgOptions
{
    std::vector<std::string> runs;
    CgSettings s;
    std::string kernel = "gaussian";
    std::vector<double> rRange, zRange, exclR, exclZ;
    double wedgeDeg = notSet;
    double thetaDeg = notSet;
    std::int64_t nr = 47, nz = 47;
    std::string output;
    bool noCsv = false;
    std::string shearStress = shearStressName(CgSettings().shearStress);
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
    // read as signed integers and bounded: a negative or huge count would
    // otherwise become an allocation without bound
    cg->add_option("--nr", o->nr, "cells in r (2 to 2000)")->default_val(47)
        ->check(CLI::Range(std::int64_t(2), std::int64_t(2000)));
    cg->add_option("--nz", o->nz, "cells in z (2 to 2000)")->default_val(47)
        ->check(CLI::Range(std::int64_t(2), std::int64_t(2000)));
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
    cg->add_option("--shear-stress", o->shearStress,
                   "tau of mu = tau/p and eta*: shearPlanes "
                   "(sqrt(sigma_rphi^2 + sigma_zphi^2)) or deviatoric "
                   "(sqrt(s:s/2))")
        ->default_val(o->shearStress);
    cg->add_option("-o,--output", o->output,
                   "output cg.h5 (one run only; default RUN/cg.h5)");
    cg->add_flag("--no-csv", o->noCsv, "do not write the CSV table");
    cg->add_flag("--steady-start", o->s.steadyStart,
                 "start the window at the detected steady state (torque on "
                 "the driving particles and kinetic energy at a plateau; at "
                 "least --t-start)");
    cg->add_option("--max-slices", o->s.maxTimeSlices,
                   "time slices kept for the bootstrap (0: none)")
        ->default_val(64);
    requireFinite(cg, {"--t-start", "--t-end", "--width", "--cutoff", "--r-range", "--z-range",
                       "--wedge-angle", "--stiffness", "--gravity", "--sigma", "--contact-angle",
                       "--omega", "--fill-height", "--exclude-r", "--exclude-z",
                       "--centre-fraction", "--critical-fraction"});

    cg->callback([o]()
    {
        guarded("cg", [&]()
        {
            CgSettings s = o->s;
            s.nr = static_cast<std::size_t>(o->nr);
            s.nz = static_cast<std::size_t>(o->nz);
            s.kernel = kernelTypeFromName(o->kernel);
            s.shearStress =
                shearStressFromName(o->shearStress, "--shear-stress");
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
                const std::string snap =
                    fileOrInFolder(run, "snapshots.h5", " (not a run folder)");
                const fs::path out = o->output.empty()
                    ? fs::path(snap).parent_path()/"cg.h5"
                    : fs::path(o->output);
                const CgResult res = coarseGrainRun
                (
                    snap, s, out.string(), !o->noCsv, o->wedgeDeg
                );
                const CgDecorrelation& d = *res.decorrelation;
                if (!res.steadyStateMessage.empty())
                    std::cout << "demCore cg: " << snap << ": "
                              << res.steadyStateMessage << "\n";
                std::cout << "demCore cg: " << snap << ": " << res.nSnapshots
                          << " snapshots (t = " << res.tFirst << " .. "
                          << res.tLast << " s), " << res.nr << " x " << res.nz
                          << " cells, " << res.nCentre << " band-centre / "
                          << res.nCritical << " critical-state cells, p_mean = "
                          << res.pMean << " Pa, Bo_g = "
                          << res.globalBondNumber << ", decorrelation time "
                          << d.seconds() << " s (" << d.tauSlices() << " of "
                          << res.slices.nSlices << " time slices) -> "
                          << out.string() << "\n";
                std::cout << "demCore cg: " << describeShearStresses(res)
                          << "\n";
            }
        });
    });
}

struct FitOptions
{
    std::vector<std::string> inputs;
    std::string outDir = ".";
    std::string dictionary = "granularCoefficients";
    bool noPlots = false;
    FitSettings s;
};

void addFit(CLI::App& app)
{
    auto o = std::make_shared<FitOptions>();
    CLI::App* fit = app.add_subcommand
    (
        "fit",
        "Fit the generalized rheology to coarse-grained runs; writes the "
        "OpenFOAM dictionary granularCoefficients, fit.h5, CSV tables, plots"
    );
    fit->add_option("inputs", o->inputs, "cg.h5 files or run folders")
        ->required();
    fit->add_option("-o,--output-dir", o->outDir, "output folder")
        ->default_val(".");
    fit->add_option("--dictionary", o->dictionary, "dictionary file name")
        ->default_val("granularCoefficients");
    fit->add_flag("--no-plots", o->noPlots, "do not draw the PNG plots");
    fit->add_option("--passes", o->s.nPasses,
                    "passes of the fit sequence (1: the paper's single pass)")
        ->default_val(3)
        ->check(CLI::Range(1, 100));
    fit->add_option("--pg-star-bulk", o->s.pgStarBulk,
                    "mu_I data: pg* at least")->default_val(10);
    fit->add_option("--p-star-creep-min", o->s.pStarCreepMin,
                    "f_q data: p* above")->default_val(0.003);
    fit->add_option("--p-star-large", o->s.pStarLarge,
                    "power law data: p* at least")->default_val(0.006);
    fit->add_option("--softness-span", o->s.softnessSpan,
                    "fit beta, pStar_o when max p* >= this x pStar_o")
        ->default_val(0.1);
    fit->add_option("--max-relative-error", o->s.maxRelativeError,
                    "accept a coefficient when its standard error is below "
                    "this x its value")->default_val(1.0);
    fit->add_option("--resamples", o->s.resamples,
                    "block-bootstrap resamples of the errors (0: naive "
                    "covariance errors only)")->default_val(200)
        ->check(CLI::Range(std::size_t(0), std::size_t(100000)));
    fit->add_option("--bootstrap-seed", o->s.bootstrapSeed,
                    "seed of the bootstrap's random blocks")
        ->default_val(20170413);
    fit->add_flag("--joint", o->s.jointFit,
                  "refine every fitted coefficient jointly after the "
                  "sequential stages (kept when all are determined)");
    fit->add_option("--protocol", o->s.protocol,
                    "sequential (default: the iterated sequence) or paper "
                    "(the paper's Sec. 4-5 steps, one I* per rotation rate)")
        ->default_val("sequential");
    requireFinite(fit, {"--pg-star-bulk", "--p-star-creep-min", "--p-star-large",
                        "--softness-span", "--max-relative-error"});

    fit->callback([o]()
    {
        guarded("fit", [&]()
        {
            const std::string bad = checkFitProtocol(o->s.protocol);
            if (!bad.empty())
            {
                throw std::runtime_error("--protocol " + bad);
            }
            std::vector<CgResult> runs;
            for (const std::string& in : o->inputs)
            {
                runs.push_back(readCgH5(fileOrInFolder
                (
                    in, "cg.h5", " (run demCore cg first)"
                )));
            }
            const FitReport rep = fitWithProtocol(runs, o->s);
            fs::create_directories(o->outDir);
            const fs::path dir(o->outDir);
            writeCoefficientDictionary(rep, (dir/o->dictionary).string());
            writeFitH5(rep, runs, (dir/"fit.h5").string());
            writeFitCsv(rep, dir.string());
            std::vector<std::string> names;
            for (const std::string& in : o->inputs) names.push_back(in);
            printFitSummary(std::cout, rep, names);
            std::cout << "demCore fit: wrote " << (dir/o->dictionary).string()
                      << ", fit.h5, coefficients.csv, points.csv, runs.csv, "
                         "shearBand.csv in " << dir.string() << "\n";
            if (!o->noPlots)
            {
                drawPlots((dir/"fit.h5").string(), dir.string());
            }
        });
    });
}

void addCalibrate(CLI::App& app)
{
    struct Options
    {
        std::string campaign;
        std::string output;
        std::int64_t seed = -1;
        std::vector<std::string> emit;
        CalibrateOptions o;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cal = app.add_subcommand
    (
        "calibrate",
        "Run a campaign (demCore/cases/quick.toml, paper.toml): the DEM runs "
        "(resumable, in parallel), then cg and fit, the dictionary and plots"
    );
    cal->add_option("campaign", o->campaign,
                    "campaign file, or the name of a shipped one (quick, "
                    "standard, paper: share/demCore/cases next to the "
                    "program)")
        ->required();
    cal->add_option("-o,--output", o->output,
                    "campaign folder (default: the campaign's 'output')");
    cal->add_flag("--dry-run", o->o.dryRun,
                  "write the run configurations and print one command per "
                  "run (for a scheduler); run nothing");
    cal->add_option("--emit", o->emit,
                    "write job scripts for a scheduler into DIR instead of "
                    "running (KIND: slurm; slurmScript.hpp)")
        ->expected(2)->type_name("KIND DIR")->excludes("--dry-run");
    cal->add_option("-j,--jobs", o->o.jobs,
                    "runs at a time (default: the campaign's, else cores / "
                    "threadsPerRun)");
    cal->add_option("--demcore", o->o.demCore,
                    "the engine's executable (default: this demCore)");
    cal->add_flag("--no-plots", o->o.noPlots, "do not draw the PNG plots");
    cal->add_option("--seed", o->seed,
                    "packing seed of replica 0 (default: the base's run.seed); "
                    "replica k uses seed + k")
        ->check(CLI::NonNegativeNumber);
    cal->callback([o]()
    {
        guarded("calibrate", [&]()
        {
            const std::string file = campaignFile(o->campaign);
            const Campaign c = loadCampaign(file, o->output,
                                            o->seed >= 0 ? &o->seed : nullptr);
            CalibrateOptions opt = o->o;
            if (!o->emit.empty())
            {
                opt.emitKind = o->emit[0];
                opt.emitDir = o->emit[1];
                checkEmitTarget(opt.emitKind, opt.emitDir);
            }
            if (opt.demCore.empty()) opt.demCore = engineExecutable();
            if (calibrate(c, opt) != 0) throw CLI::RuntimeError(1);
        });
    });
}

// ---------------------------------------------------------------------------
// bandfit: the erf fit of the shear band per height (Sec. 6.1) on a
// coarse-grained DEM run (cg.h5) or on a continuum table (CSV with the
// columns r, z, omega, as OpenFOAM's shearBandProfile writes), so the same
// fit runs on both.
// ---------------------------------------------------------------------------

struct BandfitOptions
{
    std::string input;
    std::string output = "bandfit.csv";
    std::vector<double> exclR, exclZ;
    double fillHeight = calibration::notSet;
};

void addBandfit(CLI::App& app)
{
    auto o = std::make_shared<BandfitOptions>();
    CLI::App* bf = app.add_subcommand
    (
        "bandfit",
        "erf fit omega(r) = A + B erf((r - R_c)/W) per height (Eq. (fit)) and "
        "W(z) = W_top [1 - (1 - z/H)^2]^beta (Eq. (width2)) on a cg.h5 (or "
        "run folder) or on a CSV table with columns r, z, omega"
    );
    bf->add_option("input", o->input, "cg.h5, run folder, or table .csv")
        ->required();
    bf->add_option("-o,--output", o->output,
                   "rows CSV (and <stem>_width.csv beside it)");
    bf->add_option("--exclude-r", o->exclR,
                   "analysis r range [m] (table default: all; cg: its own)")
        ->expected(2);
    bf->add_option("--exclude-z", o->exclZ,
                   "analysis z range [m] (table default: all; cg: its own)")
        ->expected(2);
    bf->add_option("--fill-height", o->fillHeight,
                   "fill height H [m] of the W(z) law (a table needs it)");
    requireFinite(bf, {"--exclude-r", "--exclude-z", "--fill-height"});
    bf->callback([o]()
    {
        guarded("bandfit", [&]()
        {
            ShearBandAnalysis a;
            if (fs::path(o->input).extension() == ".csv")
            {
                const ProfileTable t = readProfileTable(o->input);
                a = analyseProfilePoints(t.r, t.z, t.omega, o->exclR, o->exclZ,
                                         o->fillHeight);
            }
            else
            {
                CgResult cg = readCgH5(fileOrInFolder
                (
                    o->input, "cg.h5", " (run demCore cg first)"
                ));
                if (!std::isnan(o->fillHeight)) cg.fillHeight = o->fillHeight;
                if (!o->exclR.empty())
                {
                    cg.settings.excludeRBelow = o->exclR[0];
                    cg.settings.excludeRAbove = o->exclR[1];
                }
                if (!o->exclZ.empty())
                {
                    cg.settings.excludeZBelow = o->exclZ[0];
                    cg.settings.excludeZAbove = o->exclZ[1];
                }
                a = analyseShearBand(cg, granular::rheology::Coefficients());
            }
            writeBandfitCsv(a, o->output);
            std::cout << "demCore bandfit: " << a.rows.size()
                      << " heights fitted";
            if (a.widthFitted)
            {
                std::cout << "; W_top = " << a.Wtop << " +- " << a.seWtop
                          << " m, beta = " << a.beta << " +- " << a.seBeta;
            }
            std::cout << "; wrote " << o->output << "\n";
            if (!a.message.empty())
            {
                std::cout << "demCore bandfit: " << a.message << "\n";
            }
            if (a.rows.empty())
            {
                throw std::runtime_error("no height could be fitted");
            }
        });
    });
}

// ---------------------------------------------------------------------------
// paraview: VTK XML files of a run (time series) and of a cg.h5 (grid)
// ---------------------------------------------------------------------------

void addParaview(CLI::App& app)
{
    struct Options
    {
        std::vector<std::string> inputs;
        std::string output;
        ParaviewOptions o;
    };
    auto o = std::make_shared<Options>();
    CLI::App* pv = app.add_subcommand
    (
        "paraview",
        "ParaView files: a run's snapshots as a time series (run.pvd: .vtp "
        "particles, walls, contacts) and a cg.h5 as a structured grid "
        "(.vts); default output RUN/paraview"
    );
    pv->add_option("inputs", o->inputs,
                   "run folders, snapshots.h5 or cg.h5 files")->required();
    pv->add_option("-o,--output", o->output, "output folder");
    pv->add_flag("--contacts", o->o.contacts,
                 "also the contacts (lines with force, bridge)");
    pv->add_option("--every", o->o.every, "every n-th snapshot (n >= 1)")
        ->default_val(1);
    pv->callback([o]()
    {
        guarded("paraview", [&]()
        {
            for (const std::string& in : o->inputs)
            {
                writeParaview(in, o->output, o->o);
            }
        });
    });
}

} // namespace


void addCalibrationCommands(CLI::App& app)
{
    addCg(app);
    addFit(app);
    addCalibrate(app);
    addBandfit(app);
    addParaview(app);
}

} // namespace demcore
