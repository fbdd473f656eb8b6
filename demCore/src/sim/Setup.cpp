#include "demcore/sim/Setup.hpp"
#include "demcore/geometry/PeriodicBox.hpp"
#include "demcore/geometry/SplitBottomWedge.hpp"
#include <cmath>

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
    return chooseTimeStep(makeContactLaw(p), lightestMass(p), p.timeStepFraction, p.timeStep);
}

System makeSystem(ParticleSet particles, const Parameters& p, bool settling)
{
    System::Settings s;
    s.gravity = {0.0, 0.0, -p.gravity};
    s.dt = timeStepFor(p).dt;
    s.skin = p.skin*p.meanDiameter;
    s.rotationRate = settling ? 0.0 : rotationRateRad(p);
    s.threads = int(p.threads);
    const double gamma = settling ? p.settleDissipation : -1.0;
    return System(std::move(particles), makeDomain(p, settling), makeContactLaw(p, gamma),
                  makeWallLaw(p, gamma), s);
}

} // namespace demcore
