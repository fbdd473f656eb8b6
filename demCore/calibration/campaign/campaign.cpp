#include "campaign/campaign.hpp"
#include "io/cgOutput.hpp"
#include "io/coefficientDictionary.hpp"
#include "io/fitOutput.hpp"
#include "fit/uncertainty.hpp"
#include "campaign/slurmScript.hpp"
#include "fit/paperProtocol.hpp"

#include <toml.hpp>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace fs = std::filesystem;

namespace demcore
{
namespace calibration
{

namespace
{

[[noreturn]] void bad(const std::string& file, const std::string& what)
{
    throw std::runtime_error("campaign file '" + file + "': " + what);
}

void checkKeys
(
    const std::string& file,
    const toml::value& table,
    const std::string& section,
    const std::set<std::string>& allowed
)
{
    for (const auto& kv : table.as_table())
    {
        if (!allowed.count(kv.first))
        {
            std::string list;
            for (const std::string& a : allowed)
                list += (list.empty() ? "" : ", ") + a;
            bad(file, "unknown key '" + kv.first + "' in [" + section
                + "]: allowed " + list);
        }
    }
}

double number(const toml::value& v, const std::string& file,
              const std::string& key)
{
    if (v.is_floating()) return v.as_floating();
    if (v.is_integer()) return double(v.as_integer());
    bad(file, "key '" + key + "' must be a number");
}

std::string readText(const fs::path& p)
{
    std::ifstream in(p);
    std::ostringstream os;
    os << in.rdbuf();
    return os.str();
}

std::string quote(const std::string& s)
{
    if (s.find_first_of(" '\"\\$") == std::string::npos) return s;
    return shellWord(s);
}

std::string joinCmd(const std::vector<std::string>& argv)
{
    std::string s;
    for (const std::string& a : argv) s += (s.empty() ? "" : " ") + quote(a);
    return s;
}

// Spawn argv with stdout and stderr to log; returns the pid
pid_t spawnLogged(const std::vector<std::string>& argv, const fs::path& log)
{
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(),
                                     O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    pid_t pid = -1;
    const int rc = posix_spawnp(&pid, args[0], &fa, nullptr, args.data(),
                                environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0)
    {
        throw std::runtime_error("cannot start '" + argv[0] + "': "
                                 + std::string(std::strerror(rc)));
    }
    return pid;
}

int waitFor(pid_t pid)
{
    int status = 0;
    while (waitpid(pid, &status, 0) < 0)
    {
        if (errno != EINTR) return -1;
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string tail(const fs::path& log, std::size_t lines)
{
    std::ifstream in(log);
    std::vector<std::string> all;
    for (std::string l; std::getline(in, l);) all.push_back(l);
    std::string out;
    for (std::size_t k = all.size() > lines ? all.size() - lines : 0;
         k < all.size(); ++k)
        out += "    " + all[k] + "\n";
    return out;
}

// The base config with the run's overrides (and an absolute packing path)
std::string runConfigText
(
    const Campaign& c,
    const CampaignRun& r,
    const std::string& packing
)
{
    toml::value base = toml::parse(c.base);
    auto set = [&](const std::string& dotted, const toml::value& v)
    {
        const std::size_t dot = dotted.find('.');
        if (dot == std::string::npos)
        {
            bad(c.file, "run '" + r.name + "': override '" + dotted
                + "' must be 'section.key'");
        }
        const std::string sec = dotted.substr(0, dot);
        const std::string key = dotted.substr(dot + 1);
        if (!base.contains(sec))
        {
            base.as_table()[sec] = toml::table();
        }
        base.as_table()[sec].as_table()[key] = v;
    };
    const fs::path baseDir = fs::path(c.base).parent_path();
    if (base.contains("preparation")
     && base.at("preparation").contains("packing"))
    {
        const std::string p = base.at("preparation").at("packing").as_string().str;
        if (!p.empty() && fs::path(p).is_relative())
        {
            set("preparation.packing", toml::value((baseDir/p).string()));
        }
    }
    // the shared packing only where the run keeps the keys of the
    // engine's packing identity (geometry except rotationRate, particles,
    // physics, preparation, run.seed)
    bool own = false;
    for (const auto& ov : r.overrides)
    {
        const std::string& k = ov.first;
        own |= (k.rfind("geometry.", 0) == 0 && k != "geometry.rotationRate")
            || k.rfind("particles.", 0) == 0 || k.rfind("physics.", 0) == 0
            || k.rfind("preparation.", 0) == 0 || k == "run.seed";
    }
    if (!packing.empty() && !own)
    {
        set("preparation.packing", toml::value(packing));
    }
    // the replica's seed (the packing it shares was prepared with it)
    if (c.seedOverridden || r.replica > 0)
    {
        set("run.seed", toml::value(r.seed));
    }
    for (const auto& ov : r.overrides)
    {
        set(ov.first, ov.second);
    }
    std::ostringstream os;
    os << "# generated by demCore calibrate from " << c.file << ", run "
       << r.name << "\n" << base;
    return os.str();
}

} // namespace


std::string shellWord(const std::string& s)
{
    std::string q = "'";
    for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    return q + "'";
}


std::string packingPath(const Campaign& c, std::size_t replica)
{
    const std::string name = replica == 0 ? std::string("packing.h5")
        : "packing_r" + std::to_string(replica) + ".h5";
    return (fs::path(c.output)/name).string();
}


std::string packingConfig(const Campaign& c, std::size_t replica)
{
    if (replica == 0 && !c.seedOverridden)
    {
        return c.base;
    }
    CampaignRun pr;
    pr.name = "packing_r" + std::to_string(replica);
    pr.replica = replica;
    pr.seed = c.seed + std::int64_t(replica);
    const fs::path config = fs::path(c.output)/"configs"/(pr.name + ".toml");
    const std::string text = runConfigText(c, pr, std::string());
    if (!fs::exists(config) || readText(config) != text)
    {
        fs::create_directories(config.parent_path());
        std::ofstream(config) << text;
    }
    return config.string();
}


std::vector<std::int64_t> Campaign::replicaSeeds() const
{
    std::vector<std::int64_t> s;
    for (std::size_t k = 0; k < replicas; ++k)
    {
        s.push_back(seed + std::int64_t(k));
    }
    return s;
}


Campaign loadCampaign
(
    const std::string& path,
    const std::string& outputOverride,
    const std::int64_t* seedOverride
)
{
    if (!fs::exists(path))
    {
        throw std::runtime_error("campaign file '" + path + "' not found");
    }
    if (!fs::is_regular_file(path))
    {
        throw std::runtime_error("campaign file '" + path + "' is not a file (a folder?): give a campaign's TOML file");
    }
    toml::value t;
    try
    {
        t = toml::parse(path);
    }
    catch (const std::exception& e)
    {
        bad(path, std::string("not valid TOML: ") + e.what());
    }
    Campaign c;
    c.file = fs::weakly_canonical(fs::absolute(path)).string();
    const fs::path dir = fs::path(c.file).parent_path();
    checkKeys(path, t, "top level", {"campaign", "cg", "fit", "runs"});
    if (!t.contains("campaign")) bad(path, "no [campaign] table");
    const toml::value& cp = t.at("campaign");
    checkKeys(path, cp, "campaign", {"base", "output", "threadsPerRun", "jobs",
        "sharedPacking", "description", "estimatedWallHours", "replicas"});
    if (!cp.contains("base")) bad(path, "[campaign] needs 'base' (the engine "
                                        "configuration)");
    c.base = fs::weakly_canonical(dir/cp.at("base").as_string().str).string();
    if (!fs::exists(c.base))
    {
        bad(path, "base configuration '" + c.base + "' not found");
    }
    const std::string out = !outputOverride.empty() ? outputOverride
        : toml::find_or<std::string>(cp, "output",
                                     fs::path(path).stem().string());
    c.output = fs::absolute(out).string();
    c.threadsPerRun = static_cast<int>(
        toml::find_or<toml::integer>(cp, "threadsPerRun", 1));
    c.jobs = static_cast<int>(toml::find_or<toml::integer>(cp, "jobs", 0));
    c.sharedPacking = toml::find_or<bool>(cp, "sharedPacking", true);
    c.description = toml::find_or<std::string>(cp, "description", "");
    if (cp.contains("estimatedWallHours"))
        c.estimatedWallHours = number(cp.at("estimatedWallHours"), path,
                                      "estimatedWallHours");
    if (c.threadsPerRun < 1)
        bad(path, "threadsPerRun = " + std::to_string(c.threadsPerRun)
            + " is out of range: allowed >= 1");
    if (c.jobs < 0)
        bad(path, "jobs = " + std::to_string(c.jobs)
            + " is out of range: allowed >= 0 (0: cores / threadsPerRun)");
    if (cp.contains("replicas"))
    {
        const toml::value& rv = cp.at("replicas");
        if (!rv.is_integer() || rv.as_integer() < 1 || rv.as_integer() > 1000)
            bad(path, "[campaign] replicas = " + toml::format(rv)
                + " is out of range: allowed an integer 1 .. 1000");
        c.replicas = static_cast<std::size_t>(rv.as_integer());
    }
    {
        // the packing seed of replica 0: the base's run.seed (engine
        // default 1), or --seed
        const toml::value base = toml::parse(c.base);
        if (base.contains("run") && base.at("run").contains("seed")
         && base.at("run").at("seed").is_integer())
            c.seed = base.at("run").at("seed").as_integer();
        if (seedOverride)
        {
            if (*seedOverride < 0)
                bad(path, "--seed " + std::to_string(*seedOverride)
                    + " is out of range: allowed >= 0");
            c.seed = *seedOverride;
            c.seedOverridden = true;
        }
    }

    if (t.contains("cg"))
    {
        const toml::value& g = t.at("cg");
        checkKeys(path, g, "cg", {"tStart", "tEnd", "stride", "nr", "nz",
            "kernel", "width", "cutoff", "excludeR", "excludeZ",
            "maxTimeSlices", "shearStress"});
        CgSettings& s = c.cg;
        if (g.contains("tStart"))
        {
            const toml::value& v = g.at("tStart");
            if (v.is_string())
            {
                if (v.as_string().str != "auto")
                    bad(path, "[cg] tStart = '" + v.as_string().str
                        + "' is not allowed: a time [s] or \"auto\" (the "
                          "detected steady state)");
                s.steadyStart = true;
            }
            else
            {
                s.tStart = number(v, path, "tStart");
            }
        }
        if (g.contains("tEnd")) s.tEnd = number(g.at("tEnd"), path, "tEnd");
        if (g.contains("stride"))
            s.stride = static_cast<std::size_t>(g.at("stride").as_integer());
        // grid cells: bounded as cg's --nr/--nz (a negative count would
        // become a huge size_t and an allocation without bound)
        for (const char* key : {"nr", "nz"})
        {
            if (!g.contains(key)) continue;
            const toml::value& v = g.at(key);
            if (!v.is_integer() || v.as_integer() < 2 || v.as_integer() > 2000)
                bad(path, std::string("[cg] ") + key + " = " + toml::format(v)
                    + " is out of range: allowed an integer 2 to 2000");
            (std::string(key) == "nr" ? s.nr : s.nz) = static_cast<std::size_t>(v.as_integer());
        }
        if (g.contains("kernel"))
            s.kernel = kernelTypeFromName(g.at("kernel").as_string().str);
        if (g.contains("width")) s.width = number(g.at("width"), path, "width");
        if (g.contains("maxTimeSlices"))
        {
            const toml::value& v = g.at("maxTimeSlices");
            if (!v.is_integer() || v.as_integer() < 0)
                bad(path, "[cg] maxTimeSlices = " + toml::format(v)
                    + " is out of range: allowed an integer >= 0 (0: none)");
            s.maxTimeSlices = static_cast<std::size_t>(v.as_integer());
        }
        if (g.contains("cutoff"))
            s.cutoff = number(g.at("cutoff"), path, "cutoff");
        auto range = [&](const char* key, double& lo, double& hi)
        {
            if (!g.contains(key)) return;
            const auto& a = g.at(key).as_array();
            if (a.size() != 2) bad(path, std::string(key) + " needs 2 values");
            lo = number(a[0], path, key);
            hi = number(a[1], path, key);
        };
        range("excludeR", s.excludeRBelow, s.excludeRAbove);
        range("excludeZ", s.excludeZBelow, s.excludeZAbove);
        if (g.contains("shearStress"))
        {
            const toml::value& v = g.at("shearStress");
            if (!v.is_string())
            {
                std::ostringstream os;
                os << "[cg] key 'shearStress' = " << v << " is not a string: "
                      "allowed deviatoric, shearPlanes";
                bad(path, os.str());
            }
            try
            {
                s.shearStress = shearStressFromName(v.as_string().str,
                                                    "[cg] key 'shearStress'");
            }
            catch (const std::invalid_argument& e)
            {
                bad(path, e.what());
            }
        }
        const std::string m = validate(s);
        if (!m.empty()) bad(path, "[cg]: " + m);
    }
    if (t.contains("fit"))
    {
        const toml::value& f = t.at("fit");
        checkKeys(path, f, "fit", {"passes", "pgStarBulk", "pStarCreepMin",
            "pStarLarge", "softnessSpan", "maxRelativeError", "resamples",
            "jointFit", "bootstrapSeed", "protocol"});
        FitSettings& s = c.fit;
        if (f.contains("resamples"))
        {
            const toml::value& v = f.at("resamples");
            if (!v.is_integer() || v.as_integer() < 0
             || v.as_integer() > 100000)
                bad(path, "[fit] resamples = " + toml::format(v)
                    + " is out of range: allowed an integer 0 .. 100000 "
                      "(0: naive errors only)");
            s.resamples = static_cast<std::size_t>(v.as_integer());
        }
        if (f.contains("jointFit"))
        {
            if (!f.at("jointFit").is_boolean())
                bad(path, "[fit] jointFit must be true or false");
            s.jointFit = f.at("jointFit").as_boolean();
        }
        if (f.contains("bootstrapSeed"))
        {
            const toml::value& v = f.at("bootstrapSeed");
            if (!v.is_integer() || v.as_integer() < 0)
                bad(path, "[fit] bootstrapSeed = " + toml::format(v)
                    + " is out of range: allowed an integer >= 0");
            s.bootstrapSeed = static_cast<std::uint64_t>(v.as_integer());
        }
        if (f.contains("passes"))
        {
            const toml::value& v = f.at("passes");
            if (!v.is_integer() || v.as_integer() < 1 || v.as_integer() > 100)
                bad(path, "[fit] passes = " + toml::format(v)
                    + " is out of range: allowed an integer 1 to 100 (0 would write the start values)");
            s.nPasses = static_cast<int>(v.as_integer());
        }
        if (f.contains("pgStarBulk"))
            s.pgStarBulk = number(f.at("pgStarBulk"), path, "pgStarBulk");
        if (f.contains("pStarCreepMin"))
            s.pStarCreepMin = number(f.at("pStarCreepMin"), path, "pStarCreepMin");
        if (f.contains("pStarLarge"))
            s.pStarLarge = number(f.at("pStarLarge"), path, "pStarLarge");
        if (f.contains("softnessSpan"))
            s.softnessSpan = number(f.at("softnessSpan"), path, "softnessSpan");
        if (f.contains("maxRelativeError"))
            s.maxRelativeError = number(f.at("maxRelativeError"), path,
                                        "maxRelativeError");
        if (f.contains("protocol"))
        {
            if (!f.at("protocol").is_string())
                bad(path, "[fit] protocol must be a string");
            s.protocol = f.at("protocol").as_string().str;
            const std::string m = checkFitProtocol(s.protocol);
            if (!m.empty()) bad(path, "[fit] protocol = " + m);
        }
    }
    if (!t.contains("runs") || !t.at("runs").is_array()
     || t.at("runs").as_array().empty())
    {
        bad(path, "no [[runs]]: a campaign needs at least one run");
    }
    std::set<std::string> names;
    for (const toml::value& r : t.at("runs").as_array())
    {
        CampaignRun run;
        if (!r.contains("name")) bad(path, "a [[runs]] entry has no 'name'");
        run.name = r.at("name").as_string().str;
        if (run.name.empty() || run.name.find('/') != std::string::npos
         || !names.insert(run.name).second)
        {
            bad(path, "run name '" + run.name + "' is empty, has a '/', or "
                "is used twice");
        }
        for (const auto& kv : r.as_table())
        {
            if (kv.first == "name") continue;
            if (kv.first.find('.') == std::string::npos)
            {
                bad(path, "run '" + run.name + "': key '" + kv.first
                    + "' must be a quoted \"section.key\" of the engine "
                      "configuration");
            }
            run.overrides.emplace_back(kv.first, kv.second);
        }
        c.runs.push_back(run);
    }
    // replicas: every run again from the packing of replica k's seed
    const std::vector<CampaignRun> first = c.runs;
    for (const CampaignRun& run : first)
    {
        for (const auto& ov : run.overrides)
        {
            if (ov.first == "run.seed" && c.replicas > 1)
                bad(path, "run '" + run.name + "' overrides run.seed: "
                    "not allowed with replicas > 1 (replica k uses the "
                    "base seed + k)");
        }
    }
    c.runs.clear();
    for (std::size_t k = 0; k < c.replicas; ++k)
    {
        for (CampaignRun run : first)
        {
            run.replica = k;
            run.seed = c.seed + std::int64_t(k);
            if (k > 0) run.name += "_r" + std::to_string(k);
            if (k > 0 && names.count(run.name))
                bad(path, "run name '" + run.name + "' of replica "
                    + std::to_string(k) + " is used by another run");
            run.dir = (fs::path(c.output)/run.name).string();
            // the engine writes its resolved config.toml into the run
            // folder: the generated one lives next to it, in CAMPAIGN/configs
            run.config = (fs::path(c.output)/"configs"/(run.name + ".toml"))
                             .string();
            c.runs.push_back(run);
        }
    }
    return c;
}


int calibrate(const Campaign& c, const CalibrateOptions& o)
{
    const auto t0 = std::chrono::steady_clock::now();
    fs::create_directories(c.output);
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    int jobs = o.jobs > 0 ? o.jobs : c.jobs;
    if (jobs <= 0) jobs = std::max(1, int(cores)/c.threadsPerRun);
    const std::string exe = o.demCore.empty() ? "demCore" : o.demCore;
    auto packingOf = [&](std::size_t replica)
    {
        return c.sharedPacking ? packingPath(c, replica) : std::string();
    };

    std::cout << "demCore calibrate: " << c.file << " -> " << c.output << "\n"
              << "  " << c.runs.size() << " run(s), " << jobs
              << " at a time, " << c.threadsPerRun << " thread(s) each";
    if (c.estimatedWallHours > 0)
        std::cout << "; documented estimate " << c.estimatedWallHours
                  << " h wall on 2 cores";
    std::cout << "\n";

    // configurations (also for --dry-run)
    std::vector<bool> fresh(c.runs.size(), false), skip(c.runs.size(), false);
    fs::create_directories(fs::path(c.output)/"configs");
    for (std::size_t k = 0; k < c.runs.size(); ++k)
    {
        const CampaignRun& r = c.runs[k];
        fs::create_directories(r.dir);
        const std::string text = runConfigText(c, r, packingOf(r.replica));
        const bool exists = fs::exists(r.config);
        const bool same = exists && readText(r.config) == text;
        if (!same)
        {
            std::ofstream(r.config) << text;
            // a changed config: start over (the engine refuses to resume
            // a checkpoint of another configuration)
            fresh[k] = exists;
        }
        // the engine writes <run>/done at the end of a completed run
        skip[k] = same && fs::exists(fs::path(r.dir)/"done");
    }

    if (!o.emitKind.empty()) return emitScripts(c, o);

    // each replica's packing is prepared once, before the runs: with every
    // core, from the base (with the replica's seed when it is not the
    // base's own: a generated configs/packing_r<k>.toml)
    auto prepCmd = [&](std::size_t replica)
    {
        return std::vector<std::string>{exe, "prepare",
            packingConfig(c, replica), "-o", packingOf(replica), "-t",
            std::to_string(cores)};
    };
    auto runCmd = [&](std::size_t k)
    {
        std::vector<std::string> a = {exe, "run", c.runs[k].config, "-d",
            c.runs[k].dir, "-t", std::to_string(c.threadsPerRun), "--log"};
        if (fresh[k]) a.push_back("--fresh");
        return a;
    };
    const fs::path fitDir = fs::path(c.output)/"fit";
    if (o.dryRun)
    {
        std::cout << "# 1. the shared packing (once per replica)\n";
        if (c.sharedPacking)
            for (std::size_t k = 0; k < c.replicas; ++k)
                std::cout << joinCmd(prepCmd(k)) << "\n";
        std::cout << "# 2. the runs (independent; after 1)\n";
        for (std::size_t k = 0; k < c.runs.size(); ++k)
            std::cout << joinCmd(runCmd(k)) << "\n";
        std::cout << "# 3. coarse-graining and fit (after 2)\n";
        std::cout << quote(exe) << " calibrate " << quote(c.file) << " -o "
                  << quote(c.output) << "   # skips finished runs\n";
        return 0;
    }

    // 1. packings
    for (std::size_t k = 0; c.sharedPacking && k < c.replicas; ++k)
    {
        const std::string packing = packingOf(k);
        if (fs::exists(packing)) continue;
        const fs::path log = fs::path(c.output)/(k == 0
            ? std::string("log.prepare")
            : "log.prepare_r" + std::to_string(k));
        const std::vector<std::string> cmd = prepCmd(k);
        std::cout << "  preparing the shared packing (seed "
                  << c.seed + std::int64_t(k) << "): " << joinCmd(cmd)
                  << "\n" << std::flush;
        const int rc = waitFor(spawnLogged(cmd, log));
        if (rc != 0 || !fs::exists(packing))
        {
            std::cerr << "demCore calibrate: packing preparation failed (exit "
                      << rc << "), log " << log.string() << ":\n"
                      << tail(log, 15);
            return 1;
        }
    }

    // 2. runs, jobs at a time
    std::map<pid_t, std::size_t> running;
    std::size_t next = 0, failed = 0;
    auto finish = [&](pid_t pid, int rc)
    {
        const std::size_t k = running.at(pid);
        running.erase(pid);
        const fs::path log = fs::path(c.runs[k].dir)/"log.calibrate";
        if (rc == 0)
        {
            std::cout << "  run " << c.runs[k].name << ": finished\n"
                      << std::flush;
        }
        else
        {
            ++failed;
            std::cerr << "  run " << c.runs[k].name << ": FAILED (exit " << rc
                      << "), log " << log.string() << ":\n" << tail(log, 15);
        }
    };
    while (next < c.runs.size() || !running.empty())
    {
        while (next < c.runs.size() && int(running.size()) < jobs)
        {
            const std::size_t k = next++;
            if (skip[k])
            {
                std::cout << "  run " << c.runs[k].name
                          << ": already finished, not redone\n";
                continue;
            }
            const auto a = runCmd(k);
            std::cout << "  run " << c.runs[k].name << ": " << joinCmd(a)
                      << "\n" << std::flush;
            running[spawnLogged(a, fs::path(c.runs[k].dir)/"log.calibrate")] = k;
        }
        if (running.empty()) break;
        int status = 0;
        const pid_t pid = waitpid(-1, &status, 0);
        if (pid < 0)
        {
            if (errno == EINTR) continue;
            break;
        }
        if (!running.count(pid)) continue;
        finish(pid, WIFEXITED(status) ? WEXITSTATUS(status)
                                      : 128 + WTERMSIG(status));
    }
    if (failed > 0)
    {
        std::cerr << "demCore calibrate: " << failed << " run(s) failed; "
                  << "rerun the same command to resume them\n";
        return 1;
    }

    // 3. coarse-graining
    std::vector<CgResult> cgs;
    for (const CampaignRun& r : c.runs)
    {
        CgResult res = coarseGrainRun
        (
            (fs::path(r.dir)/"snapshots.h5").string(), c.cg,
            (fs::path(r.dir)/"cg.h5").string(), true
        );
        const CgDecorrelation d = *res.decorrelation;
        if (!res.steadyStateMessage.empty())
            std::cout << "  cg " << r.name << ": " << res.steadyStateMessage
                      << "\n";
        std::cout << "  cg " << r.name << ": " << res.nSnapshots
                  << " snapshots, " << res.nCentre << " centre / "
                  << res.nCritical << " critical cells; decorrelation time "
                  << d.seconds() << " s (" << d.tauSlices() << " of "
                  << res.slices.nSlices << " slices)\n    "
                  << describeShearStresses(res) << "\n" << std::flush;
        cgs.push_back(std::move(res));
    }

    // 4. fit (all replicas pooled), the spread between replicas, outputs
    FitReport rep = fitWithProtocol(cgs, c.fit);
    for (std::int64_t sd : c.replicaSeeds()) rep.seeds.push_back(std::uint64_t(sd));
    rep.replicas = c.replicas;
    if (c.replicas > 1)
    {
        FitSettings alone = c.fit;
        alone.resamples = 0;     // the values only
        std::vector<FitReport> each;
        for (std::size_t k = 0; k < c.replicas; ++k)
        {
            std::vector<CgResult> part;
            for (std::size_t q = 0; q < c.runs.size(); ++q)
                if (c.runs[q].replica == k) part.push_back(cgs[q]);
            each.push_back(fitWithProtocol(part, alone));
        }
        addReplicaSpread(rep, each);
        std::cout << "  replicas: the coefficients of each realization "
                     "(seed):\n";
        for (std::size_t q = 0; q < rh::nCoefficientKeys; ++q)
        {
            if (!rep.estimates[q].fitted) continue;
            std::cout << "    " << std::left << std::setw(9)
                      << rh::coefficientKeys()[q].key;
            for (std::size_t k = 0; k < each.size(); ++k)
                std::cout << " " << std::setw(11)
                          << each[k].coefficients.*(rh::coefficientKeys()[q].member);
            std::cout << "\n";
        }
    }
    fs::create_directories(fitDir);
    writeCoefficientDictionary(rep, (fitDir/"granularCoefficients").string());
    writeFitH5(rep, cgs, (fitDir/"fit.h5").string());
    writeFitCsv(rep, fitDir.string());
    if (!o.noPlots)
    {
        drawPlots((fitDir/"fit.h5").string(), fitDir.string());
    }
    std::vector<std::string> names;
    for (const CampaignRun& r : c.runs) names.push_back(r.name);
    std::cout << "\n";
    printFitSummary(std::cout, rep, names);
    const double wall = std::chrono::duration<double>(
        std::chrono::steady_clock::now() - t0).count();
    std::cout << "\ndemCore calibrate: done in " << std::setprecision(4) << wall
              << " s wall; dictionary " << (fitDir/"granularCoefficients").string()
              << "\n";
    return 0;
}

} // namespace calibration
} // namespace demcore
