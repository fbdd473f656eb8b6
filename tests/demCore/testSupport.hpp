#pragma once
// Helpers shared by the demCore suites: small systems built in code.
#include "demcore/Run.hpp"
#include "demcore/core/Error.hpp"
#include "demcore/geometry/PeriodicBox.hpp"
#include "demcore/io/Config.hpp"
#include "demcore/sim/System.hpp"
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <ostream>
#include <string>

namespace demcore::test
{

//- Law with the given normal part, optional friction (mu > 0) and bridge
inline ContactLaw makeLaw(double k, double gamma, double mu = 0.0, double kt = 0.0,
                          double gammat = 0.0)
{
    ContactLaw::Parts parts;
    parts.normal = NormalSpringDashpot(k, gamma);
    if (mu > 0.0) parts.tangential = TangentialCundallStrack(kt, gammat, mu);
    return ContactLaw(parts);
}

//- The paper's normal and tangential parts with friction mu and a Willett
//  bridge of surface tension sigma (theta = 20 deg, V_b = 75 nl)
inline ContactLaw makeWetLaw(double mu, double sigma)
{
    ContactLaw::Parts parts;
    parts.normal = NormalSpringDashpot(120.0, 0.5e-3);
    parts.tangential = TangentialCundallStrack(120.0, 0.5e-3, mu);
    parts.bridge = WillettBridge(sigma, 20.0*M_PI/180.0, 75e-12);
    return ContactLaw(parts);
}

inline System makeBoxSystem(ParticleSet p, const Vec3& L, bool bottomWall, const ContactLaw& law,
                            double dt, const Vec3& g, int threads = 1, double skin = 1e-4)
{
    System::Settings s;
    s.gravity = g;
    s.dt = dt;
    s.skin = skin;
    s.threads = threads;
    return System(std::move(p), std::make_shared<PeriodicBox>(L, bottomWall), law, law, s);
}

//- The ConfigError text of a configuration read as "bad.toml", or
//  "(accepted)"
inline std::string configError(const std::string& text)
{
    try
    {
        parseConfig(text, "bad.toml");
    }
    catch (const ConfigError& e)
    {
        return e.what();
    }
    return "(accepted)";
}

//- Does text hold every one of the parts?
inline bool mentionsAll(const std::string& text, std::initializer_list<const char*> parts)
{
    for (const char* part : parts)
        if (text.find(part) == std::string::npos) return false;
    return true;
}

//- runParameters into a fresh folder dir, its log into log, no progress
inline RunSummary runQuietly(const Parameters& p, const std::string& dir, std::ostream& log)
{
    std::filesystem::remove_all(dir);
    RunOptions o;
    o.out = &log;
    o.progress = -1;
    return runParameters(p, dir, o, ".");
}

} // namespace demcore::test
