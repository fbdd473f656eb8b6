// The relocatable install (issue 16, item 4): `cmake --install` into a
// prefix, the prefix moved, and the moved tree runs: a shipped campaign
// found by name in PREFIX/share/demCore/cases, the smoke campaign end to end
// with its plots drawn by PREFIX/share/demCore/scripts, and no path of the
// source or build tree inside the installed program. Label `smoke`.
#include "campaign/campaignTestSupport.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace fs = std::filesystem;

using campaignTest::count;
using campaignTest::readText;
using campaignTest::shell;

TEST(Install, MovedPrefixRunsTheSmokeCampaign)
{
    const fs::path dir = fs::absolute("installMoved");
    fs::remove_all(dir);
    fs::create_directories(dir);
    int rc = 0;
    std::string out = shell(std::string("'" CMAKE_COMMAND_EXE "' --install '")
                            + DEMCORE_BUILD_DIR + "' --prefix '"
                            + (dir/"staged").string() + "' 2>&1", rc);
    ASSERT_EQ(rc, 0) << out;
    fs::rename(dir/"staged", dir/"moved");
    const fs::path prefix = dir/"moved";
    const std::string exe = (prefix/"bin/demCore").string();
    for (const char* f : {"bin/demCore", "share/demCore/cases/quick.toml",
                          "share/demCore/cases/quickCell.toml",
                          "share/demCore/cases/paper.toml",
                          "share/demCore/scripts/plotCalibration.py",
                          "share/demCore/scripts/compareMuIWithPaper.py"})
    {
        EXPECT_TRUE(fs::exists(prefix/f)) << f;
    }

    // Nothing of the source or build tree is compiled into the program
    const std::string binary = readText(exe);
    ASSERT_GT(binary.size(), 100000u);
    const std::string src = fs::canonical(GRANULAR_PROJECT_DIR).string();
    EXPECT_EQ(binary.find(src + "/demCore/cases"), std::string::npos);
    EXPECT_EQ(binary.find(src + "/demCore/calibration/scripts"),
              std::string::npos);
    EXPECT_EQ(binary.find(std::string(DEMCORE_BUILD_DIR) + "/share"),
              std::string::npos);

    // A shipped campaign by name: read from the moved prefix
    out = shell("cd '" + dir.string() + "' && '" + exe
                + "' calibrate quick --dry-run -o quickOut 2>&1", rc);
    ASSERT_EQ(rc, 0) << out;
    EXPECT_GE(count(out, (prefix/"share/demCore/cases/quickCell.toml")
                             .string()), 1u) << out;

    // The smoke campaign with plots, from the moved tree
    campaignTest::writeSmokeCampaign(dir/"smoke");
    out = shell("cd '" + (dir/"smoke").string() + "' && '" + exe
                + "' calibrate smoke.toml -o out 2>&1", rc);
    ASSERT_EQ(rc, 0) << out;
    for (const char* f : {"fit/granularCoefficients", "fit/fit.h5",
                          "dry/done", "wet/done", "fit/muI.png"})
    {
        EXPECT_TRUE(fs::exists(dir/"smoke/out"/f)) << f << "\n" << out;
    }
    EXPECT_EQ(count(out, "warning: the plots"), 0u) << out;
}

TEST(Install, PlotScriptNamesTheMissingModules)
{
    // python3 -S: without site-packages numpy, h5py and matplotlib are
    // missing; the script says so instead of a traceback
    int rc = 0;
    const std::string out = shell("python3 -S '" CALIBRATION_SCRIPTS
                                  "/plotCalibration.py' x.h5 . 2>&1", rc);
    EXPECT_NE(rc, 0);
    EXPECT_NE(out.find("plotCalibration.py: needs numpy, h5py and matplotlib"),
              std::string::npos) << out;
    EXPECT_NE(out.find("No module named"), std::string::npos) << out;
    EXPECT_EQ(out.find("Traceback"), std::string::npos) << out;
}
