#include "campaign/slurmScript.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <vector>
#include <unistd.h>

namespace fs = std::filesystem;

namespace demcore
{
namespace calibration
{

namespace
{

[[noreturn]] void badEmit(const std::string& value, const std::string& what)
{
    throw std::runtime_error("--emit " + value + ": " + what);
}


// A bash array literal of the words
std::string wordArray(const std::vector<std::string>& v)
{
    std::string s = "(";
    for (const std::string& w : v) s += (s.size() > 1 ? " " : "") + shellWord(w);
    return s + ")";
}

// The engine's executable as an absolute path: a name without '/' is looked
// up on PATH (as posix_spawnp would), a relative path is taken from here
std::string absoluteExecutable(const std::string& exe)
{
    fs::path found;
    if (exe.find('/') != std::string::npos)
    {
        found = fs::absolute(exe);
    }
    else if (const char* path = std::getenv("PATH"))
    {
        std::stringstream ss(path);
        for (std::string d; std::getline(ss, d, ':');)
        {
            const fs::path p = fs::path(d.empty() ? "." : d)/exe;
            if (fs::is_regular_file(p) && access(p.c_str(), X_OK) == 0)
            {
                found = fs::absolute(p);
                break;
            }
        }
    }
    if (found.empty() || !fs::is_regular_file(found)
     || access(found.c_str(), X_OK) != 0)
    {
        throw std::runtime_error("--demcore '" + exe + "': not an executable "
            "file (nor found on PATH): the scripts need the engine's "
            "absolute path");
    }
    return fs::weakly_canonical(found).string();
}

// An absolute folder without a trailing '/'
fs::path absoluteFolder(const std::string& dir)
{
    fs::path d = fs::absolute(dir).lexically_normal();
    return d.filename().empty() ? d.parent_path() : d;
}

void writeScript(const fs::path& p, const std::string& text)
{
    std::ofstream os(p);
    os << text;
    os.close();
    if (!os)
    {
        throw std::runtime_error("cannot write '" + p.string() + "'");
    }
    fs::permissions(p, fs::perms::owner_exec | fs::perms::group_exec
                     | fs::perms::others_exec, fs::perm_options::add);
}

} // namespace


void checkEmitTarget(const std::string& kind, const std::string& dir)
{
    if (kind != "slurm")
    {
        badEmit(kind + " " + dir, "kind '" + kind + "' is not known: allowed "
                + emitKindsAllowed);
    }
    if (dir.empty())
    {
        badEmit(kind + " ''", "DIR is empty: give the folder for the scripts");
    }
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir))
    {
        badEmit(kind + " " + dir, "cannot make the folder '" + dir + "' ("
                + (ec ? ec.message() : std::string("not a folder"))
                + "): allowed an existing writable folder or one that can "
                  "be created");
    }
    // CHOICE: a trial file, not access(W_OK): root passes access() on a
    // read-only file system, and a folder's mode says nothing of an ACL
    const fs::path probe = fs::path(dir)/".demCore-emit-probe";
    {
        std::ofstream os(probe);
        os << "probe\n";
        os.close();
        if (!os)
        {
            badEmit(kind + " " + dir, "the folder '" + dir + "' is not "
                    "writable: allowed a folder this user can write to");
        }
    }
    fs::remove(probe, ec);
}


SlurmScripts slurmScripts
(
    const Campaign& c,
    const CalibrateOptions& o,
    const std::string& dirIn
)
{
    const std::string dir = absoluteFolder(dirIn).string();
    const std::string exe = absoluteExecutable(o.demCore.empty() ? "demCore"
                                                                 : o.demCore);
    const std::string name = fs::path(c.file).stem().string();
    const std::string logs = (fs::path(dir)/"logs").string();
    const std::string threads = std::to_string(c.threadsPerRun);
    const int throttle = o.jobs > 0 ? o.jobs : c.jobs;
    const std::size_t n = c.runs.size();

    auto header = [&](const std::string& job, const std::string& what)
    {
        std::ostringstream os;
        os << "#!/bin/bash\n"
           << "# " << what << "\n"
           << "# campaign " << c.file << ", folder " << c.output << "\n"
           << "# written by demCore calibrate --emit slurm; submit all with "
           << (fs::path(dir)/"submit.sh").string() << "\n"
           << "#SBATCH --job-name=" << name << "-" << job << "\n"
           << "#SBATCH --ntasks=1\n"
           << "#SBATCH --cpus-per-task=" << threads << "\n"
           << "#SBATCH --chdir=" << c.output << "\n";
        return os.str();
    };

    SlurmScripts s;
    // CHOICE: the shared packing is a job of its own that the array depends
    // on (afterok), not task 0 preparing it under a lock: a lock on a
    // shared file system (flock over NFS) is not reliable, and the other
    // tasks would hold their allocations while they wait. It is prepared
    // into a temporary file and renamed, so a killed preparation leaves no
    // half file that a later submission would take for the packing.
    if (c.sharedPacking)
    {
        std::ostringstream os;
        os << header("packing", "the shared packing of every run (demCore "
                                "prepare); nothing to do when it exists")
           << "#SBATCH --output=" << logs << "/packing-%j.out\n"
           << "set -euo pipefail\n"
           << "demCore=" << shellWord(exe) << "\n";
        // one packing per replica (its own seed), one after the other
        for (std::size_t k = 0; k < c.replicas; ++k)
        {
            os << "packing=" << shellWord(packingPath(c, k)) << "\n"
               << "if [ -f \"$packing\" ]; then\n"
               << "    echo \"shared packing present: $packing\"\n"
               << "else\n"
               << "    \"$demCore\" prepare " << shellWord(packingConfig(c, k))
               << " -o \"$packing.part\" -t " << threads << "\n"
               << "    mv -f \"$packing.part\" \"$packing\"\n"
               << "fi\n";
        }
        s.packing = os.str();
    }
    {
        std::vector<std::string> names, configs, dirs;
        for (const CampaignRun& r : c.runs)
        {
            names.push_back(r.name);
            configs.push_back(r.config);
            dirs.push_back(r.dir);
        }
        std::ostringstream os;
        os << header("runs", "the DEM runs, one array task per run (task K: "
                             "run K)")
           << "#SBATCH --array=0-" << n - 1;
        // CHOICE: the campaign's `jobs` (or -j) is "runs at a time": here
        // the array's throttle (%N); 0 leaves it to the scheduler
        if (throttle > 0) os << "%" << throttle;
        os << "\n"
           << "#SBATCH --output=" << logs << "/runs-%A_%a.out\n"
           << "#SBATCH --kill-on-invalid-dep=yes\n"
           << "set -euo pipefail\n"
           << "demCore=" << shellWord(exe) << "\n"
           << "names=" << wordArray(names) << "\n"
           << "configs=" << wordArray(configs) << "\n"
           << "dirs=" << wordArray(dirs) << "\n"
           << "k=${SLURM_ARRAY_TASK_ID:?a task of the job array (sbatch "
              "runs.sbatch), or set SLURM_ARRAY_TASK_ID=K, 0 .. "
           << n - 1 << "}\n"
           << "name=${names[$k]} config=${configs[$k]} dir=${dirs[$k]}\n"
           // CHOICE: calibrate's rules, told by modification times, so that
           // a resubmission of the same scripts still follows them:
           // calibrate rewrites configs/<run>.toml only when its text
           // changes, the engine writes <run>/done at the end of a complete
           // run and a checkpoint every run.checkpointInterval. done newer
           // than the config: finished with it, skipped; a checkpoint older
           // than the config: written with another one, start afresh
           // (--fresh; once a checkpoint of this config exists, a later
           // submission resumes it); else the engine resumes its checkpoint
           // or starts. Needs one clock for the folder (a shared file
           // system's server sets the times).
           << "# done newer than the config: finished with it; a checkpoint "
              "older than the config: of\n"
           << "# another configuration (start afresh); else the engine "
              "resumes its checkpoint, if any\n"
           << "if [ -f \"$dir/done\" ] && [ \"$dir/done\" -nt \"$config\" ]; "
              "then\n"
           << "    echo \"run $name: already finished, not redone\"\n"
           << "    exit 0\n"
           << "fi\n"
           << "fresh=()\n"
           << "if [ -f \"$dir/checkpoint.h5\" ] && [ \"$config\" -nt "
              "\"$dir/checkpoint.h5\" ]; then\n"
           << "    fresh=(--fresh)\n"
           << "fi\n"
           << "echo \"run $name: $demCore run $config -d $dir -t " << threads
           << " --log ${fresh[*]}\"\n"
           << "exec \"$demCore\" run \"$config\" -d \"$dir\" -t " << threads
           << " --log \"${fresh[@]}\"\n";
        s.runs = os.str();
    }
    {
        std::ostringstream os;
        os << header("fit", "coarse-graining and fit of every run (after the "
                            "array): writes the coefficient dictionary")
           << "#SBATCH --output=" << logs << "/fit-%j.out\n"
           << "#SBATCH --kill-on-invalid-dep=yes\n"
           << "set -euo pipefail\n"
           // every run is finished (afterok), so calibrate skips them all
           // and goes on with cg and fit; -j 1 keeps it to its allocation
           // should a run be missing after all
           << shellWord(exe) << " calibrate " << shellWord(c.file) << " -o "
           << shellWord(c.output) << " --demcore " << shellWord(exe) << " -j 1"
           << (o.noPlots ? " --no-plots" : "") << "\n"
           << "test -f " << shellWord((fs::path(c.output)/"fit"/
                                  "granularCoefficients").string()) << "\n";
        s.fit = os.str();
    }
    {
        std::ostringstream os;
        os << "#!/bin/bash\n"
           << "# Submits the campaign " << c.file << " to Slurm:\n";
        if (c.sharedPacking) os << "# the packing, then ";
        else os << "# ";
        os << "the array of " << n << " run(s), then the fit, each after the "
              "one before succeeded.\n"
           << "# Resumable: submit again after a failure or a time limit; "
              "finished runs are skipped,\n"
           << "# interrupted ones resume from their checkpoints. Arguments "
              "go to every sbatch\n"
           << "# (e.g. --partition=P --time=H:MM:SS --account=A).\n"
           << "set -euo pipefail\n"
           << "here=" << shellWord(dir) << "\n"
           << "jobId() { local id; id=$(sbatch --parsable \"$@\"); "
              "echo \"${id%%;*}\"; }\n";
        std::string after;
        if (c.sharedPacking)
        {
            os << "packing=$(jobId \"$@\" \"$here/packing.sbatch\")\n";
            after = " --dependency=afterok:$packing";
        }
        os << "runs=$(jobId \"$@\"" << after << " \"$here/runs.sbatch\")\n"
           << "fit=$(jobId \"$@\" --dependency=afterok:$runs "
              "\"$here/fit.sbatch\")\n"
           << "echo \"submitted:"
           << (c.sharedPacking ? " packing job $packing," : "")
           << " runs array job $runs (" << n << " task(s)), fit job $fit\"\n"
           << "echo \"follow: squeue -j "
           << (c.sharedPacking ? "$packing," : "") << "$runs,$fit; logs in "
           << logs << "\"\n"
           << "echo \"dictionary when done: "
           << (fs::path(c.output)/"fit"/"granularCoefficients").string()
           << "\"\n";
        s.submit = os.str();
    }
    return s;
}


int emitScripts(const Campaign& c, const CalibrateOptions& o)
{
    checkEmitTarget(o.emitKind, o.emitDir);
    const fs::path dir = absoluteFolder(o.emitDir);
    const SlurmScripts s = slurmScripts(c, o, dir.string());
    fs::create_directories(dir/"logs");
    const std::string threads = std::to_string(c.threadsPerRun);
    std::cout << "demCore calibrate: Slurm scripts for " << c.runs.size()
              << " run(s) written to " << dir.string() << "\n";
    if (!s.packing.empty())
    {
        writeScript(dir/"packing.sbatch", s.packing);
        std::cout << "  packing.sbatch  the shared packing, 1 task of "
                  << threads << " CPU(s)\n";
    }
    writeScript(dir/"runs.sbatch", s.runs);
    writeScript(dir/"fit.sbatch", s.fit);
    writeScript(dir/"submit.sh", s.submit);
    std::cout << "  runs.sbatch     job array 0-" << c.runs.size() - 1
              << ", one task per run, " << threads << " CPU(s) each"
              << (s.packing.empty() ? "" : ", after the packing") << "\n"
              << "  fit.sbatch      cg and fit after every run: "
              << (fs::path(c.output)/"fit"/"granularCoefficients").string()
              << "\n"
              << "  submit.sh       submits them with the dependencies "
                 "(afterok); output in logs/\n"
              << "submit with:\n    " << shellWord((dir/"submit.sh").string())
              << "\n";
    return 0;
}

} // namespace calibration
} // namespace demcore
