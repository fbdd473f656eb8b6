// demCore calibrate --emit slurm on a real Slurm (label long, ./Alltest
// --full): localSlurm.sh installs Debian 12's slurmctld, slurmd,
// slurm-client and munge if missing and starts a single-node cluster on
// localhost with every file in the test's folder; the smoke campaign
// (campaignTestSupport.hpp) is emitted and submitted with its submit.sh:
// packing job -> array of the two runs -> cg and fit. The dictionary
// granularCoefficients must appear and OpenFOAM's foamDictionary must read
// the ten coefficient keys with finite values; every job must end
// COMPLETED. A second submission skips both runs. The daemons started here
// are stopped at the end, also on failure.
#include "campaign/campaignTestSupport.hpp"

#include "coefficients.H"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;
namespace rh = granular::rheology;
using campaignTest::count;
using campaignTest::shell;

namespace
{

const std::string localSlurm = GRANULAR_PROJECT_DIR
    "/tests/demCore/calibration/campaign/localSlurm.sh";

// The cluster of this test: started in the constructor, stopped (only the
// daemons it started, by their pid files) in the destructor
struct LocalSlurm
{
    fs::path state;
    std::string startOutput;
    int startRc = -1;

    explicit LocalSlurm(const fs::path& s) : state(s)
    {
        startOutput = shell(localSlurm + " start " + state.string() + " 2>&1",
                            startRc);
    }
    ~LocalSlurm()
    {
        int rc = 0;
        std::printf("%s", shell(localSlurm + " stop " + state.string()
                                + " 2>&1", rc).c_str());
    }
    std::string conf() const { return (state/"slurm.conf").string(); }
    std::string run(const std::string& cmd, int& rc) const
    {
        return shell("SLURM_CONF=" + conf() + " " + cmd + " 2>&1", rc);
    }
};

// Submit with submit.sh; the job ids from its line "submitted: packing job
// P, runs array job R (2 task(s)), fit job F"
std::vector<std::string> submit(const LocalSlurm& slurm, const fs::path& dir,
                                std::string& out)
{
    int rc = 0;
    out = slurm.run((dir/"submit.sh").string(), rc);
    std::smatch m;
    const std::regex line("submitted: packing job ([0-9]+), runs array job "
                          "([0-9]+) \\(2 task\\(s\\)\\), fit job ([0-9]+)");
    if (rc != 0 || !std::regex_search(out, m, line)) return {};
    return {m[1], m[2], m[3]};
}

// The states of a job's records (an array: one per task), "" once Slurm
// has forgotten it
std::vector<std::string> states(const LocalSlurm& slurm, const std::string& id)
{
    int rc = 0;
    const std::string out = slurm.run("scontrol -o show job " + id, rc);
    std::vector<std::string> s;
    const std::regex state("JobState=([A-Z_]+)");
    for (std::sregex_iterator it(out.begin(), out.end(), state), end;
         it != end; ++it)
        s.push_back((*it)[1]);
    return s;
}

bool finished(const std::vector<std::string>& s)
{
    for (const std::string& x : s)
        if (x == "PENDING" || x == "RUNNING" || x == "CONFIGURING"
         || x == "COMPLETING")
            return false;
    return true;
}

// Wait for the fit job (the last); its state and the wall time
std::string waitFor(const LocalSlurm& slurm, const std::string& fit,
                    double timeout, double& wall)
{
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::string> s;
    do
    {
        std::this_thread::sleep_for(std::chrono::seconds(2));
        s = states(slurm, fit);
        wall = std::chrono::duration<double>(
            std::chrono::steady_clock::now() - t0).count();
    } while (!finished(s) && wall < timeout);
    return s.empty() ? "" : s[0];
}

std::string logs(const fs::path& dir)
{
    std::string all;
    for (const auto& e : fs::directory_iterator(dir))
    {
        std::ifstream in(e.path());
        std::ostringstream os;
        os << in.rdbuf();
        all += "---- " + e.path().string() + "\n" + os.str();
    }
    return all;
}

} // namespace


TEST(SlurmCampaign, SubmitScriptRunsTheSmokeCampaignAndWritesTheDictionary)
{
    const fs::path dir = fs::absolute("slurmCampaign");
    fs::remove_all(dir);
    // the daemons' files (sockets, pid files) in a short path
    // (daemons a killed earlier run left are stopped through their pid files)
    const fs::path state = fs::temp_directory_path()/"demCoreTestSlurm";
    int rc = 0;
    shell(localSlurm + " stop " + state.string() + " 2>&1", rc);
    fs::remove_all(state);
    const auto t0 = std::chrono::steady_clock::now();
    LocalSlurm slurm(state);
    ASSERT_EQ(slurm.startRc, 0) << "the local Slurm did not start:\n"
                                << slurm.startOutput;
    const double startWall = std::chrono::duration<double>(
        std::chrono::steady_clock::now() - t0).count();

    campaignTest::writeSmokeCampaign(dir);
    std::string out = shell("cd " + dir.string() + " && " DEMCORE_EXE
                            " calibrate smoke.toml --emit slurm slurm"
                            " --no-plots 2>&1", rc);
    ASSERT_EQ(rc, 0) << out;
    EXPECT_NE(out.find("submit with:"), std::string::npos) << out;

    std::vector<std::string> id = submit(slurm, dir/"slurm", out);
    ASSERT_EQ(id.size(), 3u) << out;
    double wall = 0;
    std::string fitState = waitFor(slurm, id[2], 600, wall);
    std::printf("slurm campaign: daemons up in %.1f s, jobs done in %.1f s\n",
                startWall, wall);
    const std::string why = "jobs " + id[0] + " " + id[1] + " " + id[2]
        + "\n" + logs(dir/"slurm"/"logs") + "---- slurmctld.log (tail)\n"
        + shell("tail -20 " + (state/"slurmctld.log").string(), rc);
    ASSERT_EQ(fitState, "COMPLETED") << why;
    for (const std::string& j : {id[0], id[1]})
    {
        for (const std::string& s : states(slurm, j))
            EXPECT_EQ(s, "COMPLETED") << "job " << j << "\n" << why;
    }
    EXPECT_EQ(states(slurm, id[1]).size(), 2u) << why;   // one task per run
    for (const char* f : {"dry/done", "wet/done", "packing.h5",
                          "fit/fit.h5", "fit/granularCoefficients"})
        EXPECT_TRUE(fs::exists(dir/"out"/f)) << f << "\n" << why;

    // OpenFOAM reads the dictionary: the ten keys, finite values
    const std::string dict = (dir/"out"/"fit"/"granularCoefficients").string();
    std::string script = "foamDictionary " + dict + " -keywords; echo SEP;";
    for (std::size_t k = 0; k < rh::nCoefficientKeys; ++k)
        script += "foamDictionary " + dict + " -entry "
                + rh::coefficientKeys()[k].key + " -value;";
    out = campaignTest::foam(script, rc);
    ASSERT_EQ(rc, 0) << out;
    std::istringstream is(out);
    std::vector<std::string> keys;
    for (std::string w; is >> w && w != "SEP";) keys.push_back(w);
    ASSERT_EQ(keys.size(), rh::nCoefficientKeys + 1) << out;
    for (std::size_t k = 0; k < rh::nCoefficientKeys; ++k)
    {
        const std::string key = rh::coefficientKeys()[k].key;
        EXPECT_EQ(keys[k + 1], key) << out;
        std::string w;
        ASSERT_TRUE(static_cast<bool>(is >> w)) << key << "\n" << out;
        EXPECT_TRUE(std::isfinite(std::stod(w))) << key << " = " << w;
    }

    // submitted again: the packing is there, both runs are skipped, the fit
    // is redone
    id = submit(slurm, dir/"slurm", out);
    ASSERT_EQ(id.size(), 3u) << out;
    fitState = waitFor(slurm, id[2], 300, wall);
    const fs::path l = dir/"slurm"/"logs";
    ASSERT_EQ(fitState, "COMPLETED") << logs(l);
    std::printf("slurm campaign: resubmission done in %.1f s\n", wall);
    int rc2 = 0;
    const std::string tasks = shell("cat " + (l/("runs-" + id[1])).string()
                                    + "_*.out", rc2);
    EXPECT_EQ(count(tasks, "already finished, not redone"), 2u) << logs(l);
    EXPECT_EQ(tasks.find("FAILED"), std::string::npos) << logs(l);
    const std::string prep = shell("cat " + (l/("packing-" + id[0]
                                   + ".out")).string(), rc2);
    EXPECT_NE(prep.find("shared packing present"), std::string::npos)
        << logs(l);
}
