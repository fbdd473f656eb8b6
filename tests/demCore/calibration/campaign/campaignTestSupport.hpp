// Test helpers of the campaign suites: a shell command's output (also in
// the OpenFOAM environment, for foamDictionary), the count
// of a text in it, and the tiny smoke campaign (a split-bottom cell of a few
// hundred particles, 0.03 s, a dry and a wet run) that testSmokeCampaign
// runs on this machine and testSlurmCampaign through Slurm.
#pragma once

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace campaignTest
{

//- Run a shell command, return its stdout; its status through rc
inline std::string shell(const std::string& cmd, int& rc)
{
    std::string out;
    FILE* p = popen(cmd.c_str(), "r");
    std::array<char, 4096> buf;
    std::size_t n;
    while (p && (n = std::fread(buf.data(), 1, buf.size(), p)) > 0)
        out.append(buf.data(), n);
    rc = p ? pclose(p) : -1;
    return out;
}

//- A command in the project's OpenFOAM environment (etc/bashrc), stdout
//  and stderr; the command must not hold single quotes
inline std::string foam(const std::string& args, int& rc)
{
    return shell("bash -c '. \"" GRANULAR_PROJECT_DIR "/etc/bashrc\" && "
                 + args + "' 2>&1", rc);
}

//- A file's whole text ("" when it cannot be read)
inline std::string readText(const std::filesystem::path& p)
{
    std::ifstream in(p);
    std::string text((std::istreambuf_iterator<char>(in)),
                     std::istreambuf_iterator<char>());
    return text;
}

//- How often what stands in text
inline std::size_t count(const std::string& text, const std::string& what)
{
    std::size_t n = 0;
    for (std::size_t p = text.find(what); p != std::string::npos;
         p = text.find(what, p + 1))
        ++n;
    return n;
}

//- The smoke campaign in dir: dir/smokeCell.toml (the engine's
//  configuration) and dir/smoke.toml (the campaign, output dir/out)
inline void writeSmokeCampaign(const std::filesystem::path& dir)
{
    std::filesystem::create_directories(dir);
    std::ofstream(dir/"smokeCell.toml")
        << "[run]\nduration = 0.03\nsnapshotInterval = 0.005\n"
           "snapshotStart = 0.005\ncheckpointInterval = 0.01\n"
           "logInterval = 30.0\n"
           "[geometry]\ninnerRadius = 0.0147\nsplitRadius = 0.024\n"
           "outerRadius = 0.032\nfillHeight = 0.008\nrotationRate = 1.0\n"
           "[preparation]\nsettleMaxTime = 0.3\nsettleEnergyRatio = 1e-3\n";
    std::ofstream(dir/"smoke.toml")
        << "[campaign]\nbase = \"smokeCell.toml\"\noutput = \"out\"\n"
           "threadsPerRun = 1\n"
           "[cg]\ntStart = 0.0\nnr = 20\nnz = 12\n"
           "excludeR = [0.016, 0.031]\nexcludeZ = [0.001, 0.007]\n"
           "[[runs]]\nname = \"dry\"\n"
           "[[runs]]\nname = \"wet\"\n\"contact.adhesion\" = \"willett\"\n"
           "\"liquidBridge.surfaceTension\" = 0.1\n";
}

} // namespace campaignTest
