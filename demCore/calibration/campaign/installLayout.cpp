#include "campaign/installLayout.hpp"
#include "campaign/campaign.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <sys/wait.h>
#include <vector>

#ifndef DEMCORE_CONFIGURED_PYTHON
#define DEMCORE_CONFIGURED_PYTHON "python3"
#endif

namespace fs = std::filesystem;

namespace demcore
{

fs::path executableDir()
{
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (ec)
    {
        throw std::runtime_error("cannot find the running executable"
                                 " (/proc/self/exe: " + ec.message() + ")");
    }
    return self.parent_path();
}


fs::path shippedDir(const std::string& what)
{
    fs::path dir = executableDir();
    std::string searched;
    for (int level = 0; level <= 3; ++level)
    {
        const fs::path candidate = dir/"share"/"demCore"/what;
        if (fs::is_directory(candidate)) return candidate;
        searched += "\n  " + candidate.string();
        if (!dir.has_parent_path() || dir.parent_path() == dir) break;
        dir = dir.parent_path();
    }
    throw std::runtime_error("the shipped folder share/demCore/" + what
                             + " is not next to this executable; searched:"
                             + searched + "\n  (install with cmake --install"
                             " BUILD --prefix PREFIX, or run the build"
                             " tree's demCore)");
}


std::string engineExecutable()
{
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (!ec)
    {
        if (self.filename() == "demCore") return self.string();
        for (const fs::path& p : {self.parent_path()/"demCore",
                                  self.parent_path().parent_path()/"demCore"})
        {
            if (fs::exists(p)) return p.string();
        }
    }
    return "demCore";
}

std::string campaignFile(const std::string& name)
{
    if (fs::is_regular_file(name))
    {
        return name;
    }
    fs::path shipped;
    try { shipped = shippedDir("cases")/(name + ".toml"); }
    catch (const std::runtime_error& e)
    {
        throw std::runtime_error("no campaign file '" + name
                                 + "' here, and no shipped one: "
                                 + e.what());
    }
    return fs::exists(shipped) ? shipped.string() : name;
}

namespace
{

// Run a shell command, its stderr joined to stdout; the output and the
// exit status
std::string capture(const std::string& cmd, int& status)
{
    std::string out;
    FILE* pipe = ::popen((cmd + " 2>&1").c_str(), "r");
    if (!pipe)
    {
        status = -1;
        return "cannot start a shell";
    }
    std::array<char, 512> buf{};
    while (std::fgets(buf.data(), buf.size(), pipe)) out += buf.data();
    const int rc = ::pclose(pipe);
    status = (rc != -1 && WIFEXITED(rc)) ? WEXITSTATUS(rc) : -1;
    return out;
}

// The last line of a Python error ("ModuleNotFoundError: No module named
// 'h5py'"), or the whole text when short
std::string lastLine(std::string s)
{
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    const auto nl = s.rfind('\n');
    return nl == std::string::npos ? s : s.substr(nl + 1);
}

} // namespace


std::string plotPython(std::string& why)
{
    std::vector<std::pair<std::string, std::string>> candidates;
    if (const char* env = std::getenv("DEMCORE_PYTHON"); env && *env)
    {
        candidates.emplace_back(env, "$DEMCORE_PYTHON");
    }
    candidates.emplace_back(DEMCORE_CONFIGURED_PYTHON, "configured at build");
    candidates.emplace_back("python3", "on PATH");

    why.clear();
    for (const auto& [python, source] : candidates)
    {
        int status = 0;
        const std::string out = capture
        (
            calibration::shellWord(python) + " -c 'import numpy, h5py, matplotlib'", status
        );
        if (status == 0) return python;
        why += "\n  " + python + " (" + source + "): "
             + (status == 127 ? std::string("not found") : lastLine(out));
    }
    why = "no Python with numpy, h5py and matplotlib:" + why
        + "\n  install them (Debian: apt-get install python3-numpy"
          " python3-h5py python3-matplotlib) or set DEMCORE_PYTHON to an"
          " interpreter that has them";
    return "";
}

} // namespace demcore
