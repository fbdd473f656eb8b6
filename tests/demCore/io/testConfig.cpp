// Configuration validation: bad input is rejected before a run with the
// file, the key, the value and the allowed range in the message.
#include "demcore/core/Error.hpp"
#include "demcore/io/Config.hpp"
#include "demcore/sim/Setup.hpp"
#include <gtest/gtest.h>
#include <cmath>

using namespace demcore;

namespace
{
// Expect a ConfigError whose message holds all the given fragments
void expectRejected(const std::string& toml, const std::string& key,
                    const std::vector<std::string>& fragments)
{
    try
    {
        parseConfig(toml, "bad.toml");
        FAIL() << "accepted: " << toml;
    }
    catch (const ConfigError& e)
    {
        const std::string m = e.what();
        EXPECT_EQ(e.key(), key) << m;
        EXPECT_NE(m.find("bad.toml"), std::string::npos) << m;
        for (const auto& f : fragments) EXPECT_NE(m.find(f), std::string::npos) << "'" << f << "' missing in: " << m;
    }
}
} // namespace

TEST(Config, DefaultsAreThePapersValues)
{
    const Parameters p = parseConfig("", "empty.toml");
    EXPECT_EQ(p.innerRadius, 0.0147);
    EXPECT_EQ(p.outerRadius, 0.110);
    EXPECT_EQ(p.splitRadius, 0.085);
    EXPECT_EQ(p.fillHeight, 0.040);
    EXPECT_EQ(p.wedgeAngle, 30.0);
    EXPECT_EQ(p.rotationRate, 0.01);
    EXPECT_EQ(p.meanDiameter, 2.2e-3);
    EXPECT_NEAR(p.minDiameter(), 1.4667e-3, 1e-7);   // d_min/d_max = 1/2 about 2.2 mm
    EXPECT_NEAR(p.maxDiameter(), 2.9333e-3, 1e-7);
    EXPECT_EQ(p.density, 2000.0);
    EXPECT_EQ(p.normalStiffness, 120.0);
    EXPECT_EQ(p.normalDissipation, 0.5e-3);
    EXPECT_EQ(p.friction, 0.01);
    EXPECT_EQ(p.contactAngle, 20.0);
    EXPECT_EQ(p.bridgeVolume, 75e-12);
    EXPECT_EQ(p.gravity, 9.81);
    EXPECT_EQ(p.walls, "rough");
    EXPECT_NEAR(timeStepFor(p).dt, 3.6866e-4/50.0, 1e-9);
}

TEST(Config, ResolvedTextRoundTrips)
{
    const Parameters p = parseConfig("[geometry]\nwedgeAngle = 10\n[contact]\nadhesion = \"willett\"\n"
                                     "[liquidBridge]\nsurfaceTension = 0.3\n", "a.toml");
    const Parameters q = parseConfig(toToml(p), "b.toml");
    EXPECT_EQ(toToml(p), toToml(q));
    EXPECT_EQ(q.wedgeAngle, 10.0);
    EXPECT_EQ(q.surfaceTension, 0.3);
}

TEST(Config, UnknownKeyAndSection)
{
    expectRejected("[contact]\nstiffness = 100\n", "contact.stiffness", {"unknown key", "normalStiffness"});
    expectRejected("[contacts]\nfriction = 0.1\n", "contacts", {"unknown section", "contact"});
}

TEST(Config, WrongType)
{
    expectRejected("[contact]\nfriction = \"high\"\n", "contact.friction", {"must be a number", "\"high\""});
    expectRejected("[run]\nthreads = 1.5\n", "run.threads", {"must be an integer", "1.5"});
    expectRejected("[geometry]\nboxBottomWall = 1\n", "geometry.boxBottomWall", {"true or false"});
}

TEST(Config, OutOfRange)
{
    expectRejected("[contact]\nnormalStiffness = -120\n", "contact.normalStiffness", {"-120", "(0, inf) N/m"});
    expectRejected("[contact]\nadhesion = \"glue\"\n", "contact.adhesion", {"none|willett", "glue"});
    expectRejected("[liquidBridge]\ncontactAngle = 95\n", "liquidBridge.contactAngle", {"95", "[0, 90) deg"});
}

TEST(Config, CrossKeyChecks)
{
    expectRejected("[geometry]\nwedgeAngle = 25\n", "geometry.wedgeAngle", {"25", "divide 360"});
    expectRejected("[geometry]\ninnerRadius = 0.09\n", "geometry.innerRadius", {"0.09", "geometry.splitRadius = 0.085"});
    expectRejected("[geometry]\nsplitRadius = 0.12\n", "geometry.splitRadius", {"0.12", "geometry.outerRadius"});
    expectRejected("[contact]\nadhesion = \"willett\"\n", "liquidBridge.surfaceTension", {"must be > 0"});
}

TEST(Config, UnstableTimeStepOverrideIsRejectedWithReason)
{
    const Parameters p = parseConfig("[run]\ntimeStep = 1e-4\n", "dt.toml");
    try
    {
        timeStepFor(p);
        FAIL() << "a step of 1e-4 s (about t_c/4) must be rejected";
    }
    catch (const SetupError& e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find("run.timeStep = 0.0001"), std::string::npos) << m;
        EXPECT_NE(m.find("contact duration"), std::string::npos) << m;
    }
    EXPECT_NO_THROW(timeStepFor(parseConfig("[run]\ntimeStep = 5e-6\n", "ok.toml")));
}

TEST(Config, UnreadableTomlNamesTheFile)
{
    try { parseConfig("[run\nduration = 1\n", "broken.toml"); FAIL(); }
    catch (const ConfigError& e) { EXPECT_NE(std::string(e.what()).find("broken.toml"), std::string::npos); }
}
