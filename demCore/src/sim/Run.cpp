#include "demcore/Run.hpp"
#include "demcore/core/Error.hpp"
#include "demcore/io/Checkpoint.hpp"
#include "demcore/io/Hdf5.hpp"
#include "demcore/io/Progress.hpp"
#include "demcore/io/SnapshotWriter.hpp"
#include "demcore/io/VtkWriter.hpp"
#include "demcore/geometry/SlotSilo.hpp"
#include "demcore/sim/Preparation.hpp"
#include "demcore/sim/Setup.hpp"
#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace fs = std::filesystem;

namespace demcore
{

namespace
{
volatile std::sig_atomic_t stopRequested = 0;
extern "C" void onSignal(int) { stopRequested = 1; }

//- The resolved text without the keys that may change on a resume
std::string resumeIdentity(Parameters p)
{
    p.duration = 0.0;
    p.threads = 1;
    p.logInterval = 1.0;
    return toToml(p);
}

//- A resume appends to snapshots.h5: it must hold every snapshot written
//  before the checkpoint (a deleted or truncated file would leave a gap
//  and renumber the rest)
void checkSnapshotsForResume(const std::string& path, const CheckpointHeader& h)
{
    if (h.nextSnapshotIndex <= 0) return;
    auto refuse = [&](const std::string& why)
    {
        std::ostringstream os;
        os << "cannot resume: " << why << ", but the checkpoint (t = " << h.time << " s) follows "
           << h.nextSnapshotIndex << " snapshots written to it; restore the file, or start over with --fresh "
           "(nothing in the run folder was changed)";
        throw SetupError(os.str());
    };
    if (!fs::exists(path)) refuse(path + " is missing");
    std::int64_t have = 0;
    try
    {
        h5::Handle f = h5::openFile(path, false);
        h5::Handle snaps = h5::openGroup(f, "snapshots");
        for (const auto& name : h5::children(snaps))
        {
            char* end = nullptr;
            const long long k = std::strtoll(name.c_str(), &end, 10);
            if (end && *end == '\0' && k >= 0 && k < h.nextSnapshotIndex) ++have;
        }
    }
    catch (const IoError& e)
    {
        refuse(path + " cannot be read (" + std::string(e.what()) + ")");
    }
    if (have != h.nextSnapshotIndex)
        refuse(path + " holds " + std::to_string(have) + " of the snapshots 0.." + std::to_string(h.nextSnapshotIndex - 1));
}

//- Stop before a non-finite state is written over a good checkpoint
void checkFinite(const System& sys, double lastCheckpoint)
{
    const double e = sys.kineticEnergy();
    if (std::isfinite(e)) return;
    std::ostringstream os;
    os << "the particle state is not finite at t = " << sys.time() << " s (step " << sys.stepCount()
       << ", kinetic energy " << e << "): the time step is too large for the contact stiffness and the "
       "particle mass, or a force overflowed; ";
    if (lastCheckpoint >= 0.0) os << "the checkpoint at t = " << lastCheckpoint << " s is kept";
    else os << "no checkpoint was written";
    throw SetupError(os.str());
}

class Log
{
public:
    Log(const std::string& path, std::ostream& out) : file_(path, std::ios::app), out_(out) {}
    void operator()(const std::string& s)
    {
        file_ << s << std::endl;
        out_ << "demCore: " << s << std::endl;
    }
    //- Into log.txt only (an error: the terminal gets it once, from main)
    void fileOnly(const std::string& s) { file_ << s << std::endl; }
private:
    std::ofstream file_;
    std::ostream& out_;
};
} // namespace

Parameters resolvedParameters(const std::string& configPath) { return loadConfig(configPath); }

RunSummary runConfigFile(const std::string& configPath, const std::string& runDir, const RunOptions& o)
{
    const Parameters p = loadConfig(configPath);
    const std::string base = configPath.empty() ? "." : fs::path(configPath).parent_path().string();
    return runParameters(p, runDir, o, base.empty() ? "." : base);
}

RunSummary runParameters(const Parameters& pIn, const std::string& runDir, const RunOptions& o,
                         const std::string& baseDir)
{
    const auto start = std::chrono::steady_clock::now();
    Parameters p = pIn;
    if (o.threads > 0) p.threads = o.threads;
    const fs::path dir(runDir);
    RunSummary sum;
    sum.runDir = runDir;
    // 1. everything that can refuse the run, before the run folder changes
    //    (a refused resume leaves done, config.toml and log.txt as they were)
    const TimeStepChoice ts = timeStepFor(p);
    sum.dt = ts.dt;
    const std::string checkpoint = (dir/"checkpoint.h5").string();
    const bool resume = !o.fresh && fs::exists(checkpoint);
    CheckpointHeader header;
    if (resume)
    {
        header = readCheckpointHeader(checkpoint);
        Parameters old = parseConfig(header.config, checkpoint + " (config)");
        if (resumeIdentity(old) != resumeIdentity(p))
            throw SetupError("the checkpoint " + checkpoint + " was written with another configuration "
                             "(only run.duration, run.threads and run.logInterval may change on a resume); "
                             "use --fresh to start over (nothing in the run folder was changed)");
        checkSnapshotsForResume((dir/"snapshots.h5").string(), header);
    }
    fs::path givenPacking;
    if (!p.packing.empty())
    {
        givenPacking = p.packing;
        if (givenPacking.is_relative()) givenPacking = fs::path(baseDir)/givenPacking;
        if (!fs::exists(givenPacking))
            throw ConfigError(p.sourceFile, "preparation.packing", "\"" + p.packing + "\"",
                              "must name an existing packing file (looked for " + givenPacking.string() + ")");
    }

    // 2. the run folder
    fs::create_directories(runDir);
    Log log((dir/"log.txt").string(), *o.out);
    // done and config.toml change once the run can go on: a resume first
    // reads its checkpoint whole (a damaged one is refused, the folder as it was)
    auto startRun = [&]()
    {
        fs::remove(dir/"done");
        std::ofstream c(dir/"config.toml");
        c << toToml(p);
    };
    if (!resume) startRun();

    // the packing: reused, loaded from the run folder, or prepared
    ParticleSet particles;
    const fs::path ownPacking = dir/"packing.h5";
    if (!givenPacking.empty())
    {
        particles = loadPacking(givenPacking.string(), p);
        log("packing reused from " + givenPacking.string() + " (" + std::to_string(particles.size()) + " particles)");
    }
    else
    {
        bool have = false;
        if (fs::exists(ownPacking))
        {
            try
            {
                particles = loadPacking(ownPacking.string(), p);
                have = true;
                log("packing reused from " + ownPacking.string());
            }
            catch (const ConfigError&)
            {
                if (resume) throw;
                log("packing in the run folder was made with other keys: preparing a new one");
            }
        }
        if (!have)
        {
            PreparationReport rep;
            particles = preparePacking(p, rep, std::ref(log));
            savePacking(ownPacking.string(), particles, p);
        }
    }

    System sys = makeSystem(std::move(particles), p, false);
    RunClock clock;
    const std::string config = toToml(p);
    if (resume)
    {
        std::string stored;
        clock = readCheckpoint(checkpoint, sys, stored);
        startRun();
        sum.resumed = true;
        std::ostringstream os;
        os << "resumed from " << checkpoint << " at t = " << sys.time() << " s, step " << sys.stepCount();
        log(os.str());
    }
    else
    {
        sys.initialise();
        clock.nextSnapshotTime = p.snapshotStart;
        clock.nextCheckpointTime = p.checkpointInterval;
        clock.nextVtkTime = 0.0;
    }
    {
        std::ostringstream os;
        os << sys.particles().size() << " particles (" << sys.particles().countKind(Free) << " free), "
           << sys.domain().describe();
        if (p.geometry == "chute") // the box's own text does not know the tilt
            os << ", a chute: gravity tilted by " << p.inclination << " deg, g = ("
               << sys.settings().gravity.x << ", 0, " << sys.settings().gravity.z << ") m/s^2";
        os << "; " << sys.law().describe() << "; dt = " << ts.dt
           << " s (t_c = " << ts.contactTime << " s), threads " << p.threads;
        log(os.str());
    }

    std::map<std::string, double> derived{
        {"derived.timeStep", ts.dt}, {"derived.contactDuration", ts.contactTime},
        {"derived.timeStepLimit", ts.limit}, {"derived.rotationRateRad", rotationRateRad(p)},
        {"derived.minDiameter", p.minDiameter()}, {"derived.maxDiameter", p.maxDiameter()},
        {"derived.particleCount", double(sys.particles().size())},
        {"derived.ruptureDistance", sys.law().interactionRange()}};
    SnapshotWriter snaps((dir/"snapshots.h5").string(), p, sys, derived, resume ? clock.nextSnapshotIndex : 0);
    if (p.vtkInterval > 0.0) fs::create_directories(dir/"vtk");

    const int progressMode = o.progress >= 0 ? o.progress : (Progress::stdoutIsTerminal() ? 1 : 0);
    Progress progress(p.duration, p.logInterval, progressMode == 1, *o.out);
    stopRequested = 0;
    auto oldInt = std::signal(SIGINT, onSignal);
    auto oldTerm = std::signal(SIGTERM, onSignal);

    const double dt = ts.dt, eps = 0.5*dt;
    double lastCheckpoint = resume ? sys.time() : -1.0; //!< time of the newest checkpoint on disk
    // a failed write (disk full, a file-size limit, ...) stops the run with
    // one message (log.txt and, through main, the terminal): the checkpoint
    // on disk is kept (a new one is written whole, then renamed)
    auto writeFailed = [&](const char* what, const std::string& why)
    {
        std::ostringstream os;
        os << "cannot write " << what << " at t = " << sys.time() << " s: " << why << "; ";
        if (lastCheckpoint >= 0.0)
            os << "the previous checkpoint (t = " << lastCheckpoint << " s) is kept: free space and run "
               "the same command to resume from it";
        else
            os << "there is no checkpoint yet: free space and run the same command";
        log.fileOnly(os.str());
        throw IoError(os.str());
    };
    auto outputs = [&]()
    {
        if (sys.time() >= clock.nextSnapshotTime - eps)
        {
            checkFinite(sys, lastCheckpoint);
            errno = 0;
            try
            {
                snaps.write(sys);
            }
            catch (const IoError& e)
            {
                const int err = errno;
                writeFailed("the snapshot", std::string(e.what()) + " (" + (dir/"snapshots.h5").string() + ")"
                            + (err != 0 ? std::string(": ") + std::strerror(err) : std::string()));
            }
            clock.nextSnapshotIndex = snaps.next();
            clock.nextSnapshotTime += p.snapshotInterval;
        }
        if (p.vtkInterval > 0.0 && sys.time() >= clock.nextVtkTime - eps)
        {
            char name[64];
            std::snprintf(name, sizeof(name), "particles_%06lld.vtk", static_cast<long long>(clock.nextVtkIndex++));
            writeVtk((dir/"vtk"/name).string(), sys);
            clock.nextVtkTime += p.vtkInterval;
        }
    };
    // a checkpoint is written only from a finite state
    auto checkpointNow = [&]()
    {
        checkFinite(sys, lastCheckpoint);
        try
        {
            writeCheckpoint(checkpoint, sys, clock, config);
        }
        catch (const IoError& e)
        {
            writeFailed("the checkpoint", e.what());
        }
        lastCheckpoint = sys.time();
    };
    if (!resume) outputs();

    std::int64_t stepsHere = 0;
    bool killed = false;
    // the slot silo parks its discharged particles every 50 steps (on the
    // global step count: a resumed run parks on the same steps)
    const auto* silo = dynamic_cast<const SlotSilo*>(&sys.domain());
    while (sys.time() < p.duration - eps)
    {
        sys.step();
        ++stepsHere;
        if (silo && sys.stepCount() % 50 == 0 && silo->parkDischarged(sys.particles()) > 0)
            sys.requestRebuild();
        outputs();
        if (sys.time() >= clock.nextCheckpointTime - eps)
        {
            clock.nextCheckpointTime += p.checkpointInterval;
            // the list is built at the next step on the checkpoint grid (as
            // in every version: a run that never resumes keeps its bits)
            sys.requestRebuild();
            checkpointNow();
        }
        if (progressMode >= 0 && (stepsHere & 63) == 0) progress.update(sys);
        if (o.stopAfterSteps >= 0 && stepsHere >= o.stopAfterSteps) { killed = true; break; }
        if (stopRequested)
        {
            // a checkpoint of this very step: it holds the list and its
            // reference positions, so the resumed run goes on without a
            // build of its own and equals the uninterrupted run bit for bit
            if (lastCheckpoint != sys.time()) checkpointNow();
            log("stopped by a signal at t = " + std::to_string(sys.time())
                + " s: checkpoint written, resume with the same command");
            break;
        }
    }
    std::signal(SIGINT, oldInt);
    std::signal(SIGTERM, oldTerm);
    progress.finish(sys);
    sum.completed = !killed && sys.time() >= p.duration - eps;
    if (sum.completed)
    {
        if (lastCheckpoint != sys.time()) checkpointNow();
        std::ofstream(dir/"done") << sys.time() << "\n";
    }
    sum.time = sys.time();
    sum.steps = sys.stepCount();
    sum.particles = sys.particles().size();
    sum.snapshots = snaps.next();
    sum.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::ostringstream os;
    os << (sum.completed ? "completed" : "stopped") << " at t = " << sum.time << " s, " << sum.steps
       << " steps, " << sum.snapshots << " snapshots, " << sum.wallSeconds << " s wall";
    log(os.str());
    return sum;
}

} // namespace demcore
