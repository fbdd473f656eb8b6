#pragma once
// installLayout: where a demCore program finds what it ships (the campaign
// files of demCore/cases, the plot scripts) and which Python draws plots,
// at run time and relative to the executable, so that an installed tree
// (cmake --install, any prefix) runs after it is moved:
//
//     PREFIX/bin/demCore
//     PREFIX/share/demCore/cases/*.toml      (demCore/cases)
//     PREFIX/share/demCore/scripts/*.py      (demCore/calibration/scripts)
//
// The build tree has the same share/demCore folder (copied at each build)
// under its top, so a program there finds its own copy, never the sources.
#include <filesystem>
#include <string>

namespace demcore
{

//- The folder of the running executable (/proc/self/exe)
std::filesystem::path executableDir();

//- PREFIX/share/demCore/WHAT for the first of the executable's folder and
//  its parents (up to three levels) that holds it; a std::runtime_error
//  naming the places searched when none does
std::filesystem::path shippedDir(const std::string& what);

//- The engine's executable: this program when it is demCore, else a
//  demCore next to it (or one folder up), else demCore on PATH
std::string engineExecutable();

//- A campaign given to `demCore calibrate`: the file NAME when one is here
//  (a folder of that name, e.g. a campaign's output, is not), else the
//  shipped share/demCore/cases/NAME.toml when it exists, else NAME as it
//  is (loading it then names what is missing); a std::runtime_error when
//  there is no such file and no shipped folder to look in
std::string campaignFile(const std::string& name);

//- The Python interpreter for the plot scripts: the first of
//  $DEMCORE_PYTHON, the interpreter configured at build time
//  (DEMCORE_PYTHON, CMake) and python3 on PATH that imports numpy, h5py and
//  matplotlib. "" when none does; `why` then says what each one lacked.
std::string plotPython(std::string& why);

} // namespace demcore
