#include "demcore/sim/Setup.hpp"
#include "demcore/geometry/CollapseSlab.hpp"
#include "demcore/geometry/PeriodicBox.hpp"
#include "demcore/geometry/SplitBottomWedge.hpp"
#include "demcore/geometry/SlotSilo.hpp"
#include "demcore/core/Error.hpp"
#include <cmath>
#include <sstream>

namespace demcore
{

double rotationRateRad(const Parameters& p)
{
    return p.geometry == "splitBottom" ? 2.0*M_PI*p.rotationRate : 0.0;
}

std::shared_ptr<Domain> makeDomain(const Parameters& p, bool still)
{
    if (p.geometry == "splitBottom")
        return std::make_shared<SplitBottomWedge>(p.innerRadius, p.outerRadius, p.splitRadius,
                                                  p.wedgeAngle*M_PI/180.0,
                                                  still ? 0.0 : rotationRateRad(p));
    if (p.geometry == "collapse") // the gate stands while the column settles
        return std::make_shared<CollapseSlab>(p.slabLength, p.slabDepth, p.columnLength, still);
    if (p.geometry == "silo") // the outlet is closed while the silo is filled and settles
        return std::make_shared<SlotSilo>(p.siloWidth, p.slabDepth, p.outletWidth, !still,
                                          p.removalDepth*p.meanDiameter, p.maxDiameter());
    if (p.geometry == "chute") // periodic in x and y, the floor at z = 0, tilted gravity (makeSystem)
        return std::make_shared<PeriodicBox>(Vec3{p.boxLengthX, p.boxLengthY, 1.0}, true);
    const double lz = p.boxBottomWall ? 1.0 : p.fillHeight;
    return std::make_shared<PeriodicBox>(Vec3{p.boxLengthX, p.boxLengthY, lz}, p.boxBottomWall);
}

namespace
{
ContactLaw lawWithFriction(const Parameters& p, double gamma, double mu)
{
    ContactLaw::Parts parts;
    parts.normal = NormalSpringDashpot(p.normalStiffness, gamma < 0.0 ? p.normalDissipation : gamma);
    if (mu > 0.0)
        parts.tangential = TangentialCundallStrack(p.tangentialStiffness, p.tangentialDissipation, mu);
    if (p.rollingFriction > 0.0)
        parts.rolling = RollingResistance(p.rollingStiffness, p.rollingDissipation, p.rollingFriction);
    if (p.torsionFriction > 0.0)
        parts.torsion = TorsionResistance(p.torsionStiffness, p.torsionDissipation, p.torsionFriction);
    if (p.adhesion == "willett")
        parts.bridge = WillettBridge(p.surfaceTension, p.contactAngle*M_PI/180.0, p.bridgeVolume);
    return ContactLaw(parts);
}
} // namespace

ContactLaw makeContactLaw(const Parameters& p, double gamma) { return lawWithFriction(p, gamma, p.friction); }
ContactLaw makeWallLaw(const Parameters& p, double gamma) { return lawWithFriction(p, gamma, p.wallFriction); }

double lightestMass(const Parameters& p)
{
    const double d = p.minDiameter();
    return p.density*M_PI/6.0*d*d*d;
}

TimeStepChoice timeStepFor(const Parameters& p)
{
    const double m = lightestMass(p);
    const TimeStepChoice c = chooseTimeStep(makeContactLaw(p), m, p.timeStepFraction, p.timeStep);
    // bound what would hang: a step so small that a simulated second costs
    // more than maxStepsPerSecond steps, or a settling of more than
    // maxSettlingSteps steps (both far beyond any useful run: the paper's
    // cell takes 1.4e5 steps per simulated second and 4e5 to settle)
    std::ostringstream why;
    why.precision(4);
    why << "the lightest pair (d_min = " << p.minDiameter() << " m, particles.density = " << p.density
        << " kg/m^3, m = " << m << " kg; contact.normalStiffness = " << p.normalStiffness
        << " N/m, contact.normalDissipation = " << p.normalDissipation << " kg/s) has contact duration t_c = "
        << c.contactTime << " s";
    const std::string key = p.timeStep > 0.0 ? "run.timeStep" : "run.timeStepFraction";
    const double value = p.timeStep;
    // the key named: density or stiffness, whichever is farther from its
    // default (the paper's value) on a log scale; the text names both
    const Parameters d;
    const bool densityOff = std::fabs(std::log10(p.density/d.density))
                            > std::fabs(std::log10(p.normalStiffness/d.normalStiffness));
    if (!(c.contactTime > 0.0) || !std::isfinite(c.contactTime))
        throw ConfigError(p.sourceFile, densityOff ? "particles.density" : "contact.normalStiffness",
                          numberText(densityOff ? p.density : p.normalStiffness),
                          why.str() + ": no finite contact duration (overdamped or overflowing: "
                          "the mass, stiffness and dissipation are out of scale)");
    if (!(c.dt >= 1.0/maxStepsPerSecond))
    {
        std::ostringstream os;
        os.precision(4);
        os << why.str() << ", so dt = " << c.dt << " s and a simulated second takes " << 1.0/c.dt
           << " steps: more than the limit " << maxStepsPerSecond << " (dt >= " << 1.0/maxStepsPerSecond
           << " s; the run would not advance); check particles.density, contact.normalStiffness and "
           << key;
        if (p.timeStep > 0.0) throw ConfigError(p.sourceFile, key, numberText(value), os.str());
        throw ConfigError(p.sourceFile, densityOff ? "particles.density" : "contact.normalStiffness",
                          numberText(densityOff ? p.density : p.normalStiffness), os.str());
    }
    if (p.settleMaxTime/c.dt > maxSettlingSteps)
    {
        std::ostringstream os;
        os.precision(4);
        os << "with dt = " << c.dt << " s the settling would take up to " << p.settleMaxTime/c.dt
           << " steps: more than the limit " << maxSettlingSteps << " (it could not finish); lower "
           "preparation.settleMaxTime or raise dt";
        throw ConfigError(p.sourceFile, "preparation.settleMaxTime", numberText(p.settleMaxTime), os.str());
    }
    return c;
}

System makeSystem(ParticleSet particles, const Parameters& p, bool settling)
{
    System::Settings s;
    // the chute's run: the bed inclined by theta, so gravity in the bed's
    // frame has a downslope part g sin(theta) along +x; the packing settles
    // under vertical gravity (tilted, it would flow instead of settling)
    const double theta = settling ? 0.0 : p.inclination*M_PI/180.0;
    s.gravity = {p.gravity*std::sin(theta), 0.0, -p.gravity*std::cos(theta)};
    s.dt = timeStepFor(p).dt;
    s.skin = p.skin*p.meanDiameter;
    s.rotationRate = settling ? 0.0 : rotationRateRad(p);
    s.threads = int(p.threads);
    const double gamma = settling ? p.settleDissipation : -1.0;
    return System(std::move(particles), makeDomain(p, settling), makeContactLaw(p, gamma),
                  makeWallLaw(p, gamma), s);
}

} // namespace demcore
