#pragma once
// Setup: turn resolved Parameters into the engine's parts (domain, contact
// laws, time step, System).
#include "demcore/integrate/TimeStep.hpp"
#include "demcore/io/Config.hpp"
#include "demcore/sim/System.hpp"
#include <memory>

namespace demcore
{

//- The domain; `still` = the preparation's: no rotation, the collapse's gate closed
std::shared_ptr<Domain> makeDomain(const Parameters& p, bool still);
//- The particle-particle law; normalDissipation < 0: the configured gamma_o
ContactLaw makeContactLaw(const Parameters& p, double normalDissipation = -1.0);
//- The particle-wall law (backing or smooth walls): friction = geometry.wallFriction
ContactLaw makeWallLaw(const Parameters& p, double normalDissipation = -1.0);
//- Mass of the lightest particle of the distribution (d_min)
double lightestMass(const Parameters& p);
//- Most steps per simulated second (dt >= 1e-8 s) and most settling steps
//  (settleMaxTime/dt) a configuration may ask for: beyond them a run hangs
constexpr double maxStepsPerSecond = 1e8;
constexpr double maxSettlingSteps = 1e9;
//- The time step of a configuration (SetupError when an override is too
//  large; ConfigError, naming the keys, when the contact has no finite
//  duration or the step is beyond the bounds above)
TimeStepChoice timeStepFor(const Parameters& p);
//- Omega of the configuration in rad/s (0 for a box)
double rotationRateRad(const Parameters& p);
//- A System for the particles; `settling` uses preparation.settleDissipation
//  and no rotation
System makeSystem(ParticleSet particles, const Parameters& p, bool settling);

} // namespace demcore
