// demCore calibrate CAMPAIGN --emit slurm DIR, without Slurm (fast): the
// scripts' text (array range = number of runs, afterok dependencies, the
// campaign's threadsPerRun as --cpus-per-task and -t, absolute paths, bash
// syntax), a task's decision run with a stand-in engine (start, resume,
// start afresh after a changed config, skip a finished run; the packing job
// prepares once), and bad --emit values refused with the option, the value
// and what is allowed, before anything is written. The real cluster:
// testSlurmCampaign (label long).
#include "campaign/campaignTestSupport.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using campaignTest::count;
using campaignTest::shell;

namespace
{


// A campaign of three runs at three threads each, and a stand-in engine that
// prints its arguments (and writes the packing it is asked to prepare)
fs::path threeRunCampaign(const std::string& name,
                          const std::string& campaignKeys = "")
{
    const fs::path dir = fs::absolute(name);
    fs::remove_all(dir);
    campaignTest::writeSmokeCampaign(dir);
    std::ofstream(dir/"three.toml")
        << "[campaign]\nbase = \"smokeCell.toml\"\noutput = \"out\"\n"
           "threadsPerRun = 3\n" << campaignKeys <<
           "[[runs]]\nname = \"slow\"\n\"geometry.rotationRate\" = 0.5\n"
           "[[runs]]\nname = \"mid\"\n"
           "[[runs]]\nname = \"fast\"\n\"geometry.rotationRate\" = 2.0\n";
    std::ofstream(dir/"fakeDemCore")
        << "#!/bin/bash\necho \"FAKE $*\"\n"
           "if [ \"$1\" = prepare ]; then echo packing > \"$4\"; fi\n";
    fs::permissions(dir/"fakeDemCore", fs::perms::owner_all);
    return dir;
}

std::string emit(const fs::path& dir, const std::string& extra, int& rc)
{
    // relative paths on purpose: the scripts must hold absolute ones
    return shell("cd " + dir.string() + " && " DEMCORE_CALIBRATE_EXE
                 " calibrate three.toml --demcore ./fakeDemCore --emit slurm"
                 " slurm " + extra + " 2>&1", rc);
}

} // namespace


TEST(SlurmScript, ArrayRangeDependenciesCpusAndAbsolutePaths)
{
    const fs::path dir = threeRunCampaign("slurmText");
    int rc = 0;
    const std::string out = emit(dir, "", rc);
    ASSERT_EQ(rc, 0) << out;
    const fs::path s = dir/"slurm";
    const std::string exe = "'" + (dir/"fakeDemCore").string() + "'";
    // what was written and the one command to submit
    for (const char* f : {"packing.sbatch", "runs.sbatch", "fit.sbatch",
                          "submit.sh"})
    {
        EXPECT_TRUE(fs::exists(s/f)) << f;
        EXPECT_NE(out.find(f), std::string::npos) << f << "\n" << out;
    }
    EXPECT_TRUE(fs::is_directory(s/"logs"));
    EXPECT_NE(out.find("submit with:\n    '" + (s/"submit.sh").string()
                       + "'"), std::string::npos) << out;

    const std::string runs = campaignTest::readText(s/"runs.sbatch");
    EXPECT_EQ(count(runs, "\n#SBATCH --array=0-2\n"), 1u) << runs;
    EXPECT_EQ(count(runs, "\n#SBATCH --cpus-per-task=3\n"), 1u) << runs;
    EXPECT_EQ(count(runs, " -t 3 --log "), 2u) << runs;   // echo and exec
    EXPECT_NE(runs.find("\ndemCore=" + exe + "\n"), std::string::npos) << runs;
    EXPECT_NE(runs.find("names=('slow' 'mid' 'fast')"), std::string::npos);
    for (const char* r : {"slow", "mid", "fast"})
    {
        const fs::path config = dir/"out"/"configs"/(std::string(r) + ".toml");
        EXPECT_TRUE(fs::exists(config)) << config;
        EXPECT_EQ(count(runs, "'" + config.string() + "'"), 1u) << runs;
        EXPECT_EQ(count(runs, "'" + (dir/"out"/r).string() + "'"), 1u) << runs;
    }
    EXPECT_NE(runs.find("#SBATCH --output=" + (s/"logs").string()
                        + "/runs-%A_%a.out\n"), std::string::npos) << runs;

    const std::string packing = campaignTest::readText(s/"packing.sbatch");
    EXPECT_EQ(count(packing, "\n#SBATCH --cpus-per-task=3\n"), 1u) << packing;
    EXPECT_NE(packing.find("'" + (dir/"smokeCell.toml").string() + "'"),
              std::string::npos) << packing;
    EXPECT_NE(packing.find("'" + (dir/"out"/"packing.h5").string() + "'"),
              std::string::npos) << packing;

    const std::string fit = campaignTest::readText(s/"fit.sbatch");
    EXPECT_NE(fit.find(exe + " calibrate '" + (dir/"three.toml").string()
                       + "' -o '" + (dir/"out").string() + "' --demcore "
                       + exe), std::string::npos) << fit;
    EXPECT_EQ(count(fit, "\n#SBATCH --cpus-per-task=3\n"), 1u) << fit;

    const std::string submit = campaignTest::readText(s/"submit.sh");
    EXPECT_NE(submit.find("\nhere='" + s.string() + "'\n"), std::string::npos)
        << submit;
    EXPECT_NE(submit.find("packing=$(jobId \"$@\" \"$here/packing.sbatch\")"),
              std::string::npos) << submit;
    EXPECT_NE(submit.find("--dependency=afterok:$packing \"$here/runs.sbatch\""),
              std::string::npos) << submit;
    EXPECT_NE(submit.find("--dependency=afterok:$runs \"$here/fit.sbatch\""),
              std::string::npos) << submit;

    for (const char* f : {"packing.sbatch", "runs.sbatch", "fit.sbatch",
                          "submit.sh"})
    {
        const std::string check = shell("bash -n " + (s/f).string() + " 2>&1",
                                        rc);
        EXPECT_EQ(rc, 0) << f << ": " << check;
    }

    // -j (or the campaign's jobs) throttles the array; no shared packing:
    // no packing job, the array first
    std::string again = emit(dir, "-j 2", rc);
    ASSERT_EQ(rc, 0) << again;
    EXPECT_EQ(count(campaignTest::readText(s/"runs.sbatch"), "\n#SBATCH --array=0-2%2\n"),
              1u);
    const fs::path own = threeRunCampaign("slurmOwnPacking",
        "jobs = 1\nsharedPacking = false\n");
    again = emit(own, "", rc);
    ASSERT_EQ(rc, 0) << again;
    EXPECT_FALSE(fs::exists(own/"slurm"/"packing.sbatch"));
    EXPECT_EQ(count(campaignTest::readText(own/"slurm"/"runs.sbatch"),
                    "\n#SBATCH --array=0-2%1\n"), 1u);
    const std::string ownSubmit = campaignTest::readText(own/"slurm"/"submit.sh");
    EXPECT_EQ(count(ownSubmit, "afterok"), 1u) << ownSubmit;
    EXPECT_NE(ownSubmit.find("runs=$(jobId \"$@\" \"$here/runs.sbatch\")"),
              std::string::npos) << ownSubmit;
}


TEST(SlurmScript, TasksStartResumeStartAfreshOrSkipAsCalibrateDoes)
{
    const fs::path dir = threeRunCampaign("slurmTasks");
    int rc = 0;
    std::string out = emit(dir, "", rc);
    ASSERT_EQ(rc, 0) << out;
    const fs::path s = dir/"slurm";
    const fs::path run = dir/"out"/"mid";
    const fs::path config = dir/"out"/"configs"/"mid.toml";
    auto task = [&](int k)
    {
        return shell("SLURM_ARRAY_TASK_ID=" + std::to_string(k) + " bash "
                     + (s/"runs.sbatch").string() + " 2>&1", rc);
    };
    const std::string want = "FAKE run " + config.string() + " -d "
                           + run.string() + " -t 3 --log";
    // nothing there: the engine starts
    out = task(1);
    EXPECT_EQ(rc, 0) << out;
    EXPECT_NE(out.find(want + "\n"), std::string::npos) << out;
    // a checkpoint of this config: resumed (the engine's default)
    std::ofstream(run/"checkpoint.h5") << "x";
    out = task(1);
    EXPECT_NE(out.find(want + "\n"), std::string::npos) << out;
    // a checkpoint older than the config: of another config, --fresh
    const auto now = fs::last_write_time(config);
    fs::last_write_time(run/"checkpoint.h5", now - std::chrono::hours(1));
    out = task(1);
    EXPECT_NE(out.find(want + " --fresh\n"), std::string::npos) << out;
    // done after the config: not redone; done before it: run again
    std::ofstream(run/"done") << "0.03\n";
    out = task(1);
    EXPECT_EQ(rc, 0) << out;
    EXPECT_NE(out.find("run mid: already finished, not redone"),
              std::string::npos) << out;
    EXPECT_EQ(out.find("FAKE"), std::string::npos) << out;
    fs::last_write_time(run/"done", now - std::chrono::hours(1));
    out = task(1);
    EXPECT_NE(out.find(want + " --fresh\n"), std::string::npos) << out;
    // an unchanged campaign emitted again keeps the configs (and so the
    // decisions); task 2 is the third run
    std::ofstream(run/"done") << "0.03\n";
    out = emit(dir, "", rc);
    ASSERT_EQ(rc, 0) << out;
    EXPECT_NE(task(1).find("already finished"), std::string::npos);
    out = task(2);
    EXPECT_NE(out.find("FAKE run " + (dir/"out"/"configs"/"fast.toml").string()),
              std::string::npos) << out;
    // not an array task
    out = shell("bash " + (s/"runs.sbatch").string() + " 2>&1", rc);
    EXPECT_NE(rc, 0);
    EXPECT_NE(out.find("SLURM_ARRAY_TASK_ID"), std::string::npos) << out;

    // the packing job: prepares once (into a temporary file, renamed)
    const fs::path packing = dir/"out"/"packing.h5";
    out = shell("bash " + (s/"packing.sbatch").string() + " 2>&1", rc);
    EXPECT_EQ(rc, 0) << out;
    EXPECT_NE(out.find("FAKE prepare " + (dir/"smokeCell.toml").string()
                       + " -o " + packing.string() + ".part -t 3"),
              std::string::npos) << out;
    EXPECT_TRUE(fs::exists(packing));
    EXPECT_FALSE(fs::exists(packing.string() + ".part"));
    out = shell("bash " + (s/"packing.sbatch").string() + " 2>&1", rc);
    EXPECT_EQ(rc, 0) << out;
    EXPECT_EQ(out.find("FAKE"), std::string::npos) << out;
    EXPECT_NE(out.find("shared packing present"), std::string::npos) << out;
}


TEST(SlurmScript, BadEmitValuesNameTheOptionTheValueAndWhatIsAllowed)
{
    const fs::path dir = threeRunCampaign("slurmBad");
    int rc = 0;
    const std::string base = "cd " + dir.string() + " && " DEMCORE_CALIBRATE_EXE
                             " calibrate three.toml --demcore ./fakeDemCore ";
    std::string out = shell(base + "--emit pbs jobs 2>&1", rc);
    EXPECT_NE(rc, 0);
    EXPECT_NE(out.find("--emit pbs jobs: kind 'pbs' is not known: allowed "
                       "slurm"), std::string::npos) << out;
    // refused before anything is written
    EXPECT_FALSE(fs::exists(dir/"out"));
    EXPECT_FALSE(fs::exists(dir/"jobs"));

    // DIR under a file: cannot be made (as root, too)
    std::ofstream(dir/"aFile") << "x";
    out = shell(base + "--emit slurm aFile/jobs 2>&1", rc);
    EXPECT_NE(rc, 0);
    EXPECT_NE(out.find("--emit slurm aFile/jobs: cannot make the folder "
                       "'aFile/jobs'"), std::string::npos) << out;
    EXPECT_NE(out.find("allowed an existing writable folder"),
              std::string::npos) << out;
    EXPECT_FALSE(fs::exists(dir/"out"));

    // the missing DIR, with --dry-run, an engine that is not there
    out = shell(base + "--emit slurm 2>&1", rc);
    EXPECT_NE(rc, 0);
    EXPECT_NE(out.find("--emit"), std::string::npos) << out;
    out = shell(base + "--emit slurm jobs --dry-run 2>&1", rc);
    EXPECT_NE(rc, 0);
    EXPECT_NE(out.find("--dry-run"), std::string::npos) << out;
    out = shell("cd " + dir.string() + " && " DEMCORE_CALIBRATE_EXE
                " calibrate three.toml --demcore no/such/demCore --emit slurm"
                " jobs 2>&1", rc);
    EXPECT_NE(rc, 0);
    EXPECT_NE(out.find("--demcore 'no/such/demCore': not an executable file"),
              std::string::npos) << out;
}
