#include "demcore/Run.hpp"
#include "demcore/core/Error.hpp"
#include "demcore/io/Checkpoint.hpp"
#include "demcore/io/Progress.hpp"
#include "demcore/io/SnapshotWriter.hpp"
#include "demcore/io/VtkWriter.hpp"
#include "demcore/sim/Preparation.hpp"
#include "demcore/sim/Setup.hpp"
#include <chrono>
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

class Log
{
public:
    Log(const std::string& path, std::ostream& out) : file_(path, std::ios::app), out_(out) {}
    void operator()(const std::string& s)
    {
        file_ << s << std::endl;
        out_ << "demCore: " << s << std::endl;
    }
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
    fs::create_directories(runDir);
    const fs::path dir(runDir);
    Log log((dir/"log.txt").string(), *o.out);
    RunSummary sum;
    sum.runDir = runDir;
    const TimeStepChoice ts = timeStepFor(p);
    sum.dt = ts.dt;
    fs::remove(dir/"done");
    {
        std::ofstream c(dir/"config.toml");
        c << toToml(p);
    }

    const std::string checkpoint = (dir/"checkpoint.h5").string();
    const bool resume = !o.fresh && fs::exists(checkpoint);

    // the packing: reused, loaded from the run folder, or prepared
    ParticleSet particles;
    const fs::path ownPacking = dir/"packing.h5";
    if (!p.packing.empty())
    {
        fs::path pk(p.packing);
        if (pk.is_relative()) pk = fs::path(baseDir)/pk;
        if (!fs::exists(pk))
            throw ConfigError(p.sourceFile, "preparation.packing", "\"" + p.packing + "\"",
                              "must name an existing packing file (looked for " + pk.string() + ")");
        particles = loadPacking(pk.string(), p);
        log("packing reused from " + pk.string() + " (" + std::to_string(particles.size()) + " particles)");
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
        Parameters old = parseConfig(stored, checkpoint + " (config)");
        if (resumeIdentity(old) != resumeIdentity(p))
            throw SetupError("the checkpoint " + checkpoint + " was written with another configuration "
                             "(only run.duration, run.threads and run.logInterval may change on a resume); "
                             "use --fresh to start over");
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
           << sys.domain().describe() << "; " << sys.law().describe() << "; dt = " << ts.dt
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
    auto outputs = [&]()
    {
        if (sys.time() >= clock.nextSnapshotTime - eps)
        {
            snaps.write(sys);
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
    auto checkpointNow = [&]()
    {
        writeCheckpoint(checkpoint, sys, clock, config);
        sys.requestRebuild(); // the resumed run rebuilds here too
    };
    if (!resume) outputs();

    std::int64_t stepsHere = 0;
    bool killed = false;
    while (sys.time() < p.duration - eps)
    {
        sys.step();
        ++stepsHere;
        outputs();
        if (sys.time() >= clock.nextCheckpointTime - eps)
        {
            clock.nextCheckpointTime += p.checkpointInterval;
            checkpointNow();
        }
        if (progressMode >= 0 && (stepsHere & 63) == 0) progress.update(sys);
        if (o.stopAfterSteps >= 0 && stepsHere >= o.stopAfterSteps) { killed = true; break; }
        if (stopRequested)
        {
            checkpointNow();
            log("stopped by a signal: checkpoint written, resume with the same command");
            break;
        }
    }
    std::signal(SIGINT, oldInt);
    std::signal(SIGTERM, oldTerm);
    progress.finish(sys);
    sum.completed = !killed && !stopRequested;
    if (sum.completed)
    {
        checkpointNow();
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
