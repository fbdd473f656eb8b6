#pragma once
// Preparation of a packing (paper Sec. 2: fill, settle, then shear):
//  1. insert N particles on a loose lattice (spacing 1.05 d_max, random
//     diameters uniform in [d_min, d_max], small random velocities), N from
//     the fill height: N = 1.05 phi V(H) / <V_p> (phi = packingFraction),
//     or particles.count;
//  2. settle under gravity with the normal dissipation raised to
//     preparation.settleDissipation, all walls at rest, until
//     E_kin < settleEnergyRatio N m g d (mean m, d) (checked every 200 steps);
//  3. remove the particles reaching above the fill height (z + r > H) and
//     settle again (not when particles.count is given);
//  4. rough walls: particles whose centre lies within wallLayerThickness
//     mean diameters of a backing wall (inner and outer cylinder, bottom)
//     become fixed: kind 2 (moving with Omega) where r > R_s, kind 1 else.
// The collapse slab (geometry.type = "collapse"): before step 1 its rough
// bed (CollapseSlab::roughBed, kind 1) is placed on the floor and the
// lattice starts above it; steps 1-3 fill the column behind the closed gate
// (x <= columnLength); step 4 does not apply. The run's domain has no gate.
// The slot silo (geometry.type = "silo"): the same, with the bed less the
// spheres over the slot (SlotSilo::roughFloor), filled over the closed
// outlet (the whole floor); the run's domain has the slot open.
// The packing file (HDF5) keeps positions, radii and kinds, with the keys
// that made it; it can be reused by runs that share those keys.
#include "demcore/io/Config.hpp"
#include "demcore/particles/ParticleSet.hpp"
#include <functional>
#include <string>

namespace demcore
{

struct PreparationReport
{
    std::size_t inserted = 0, kept = 0, fixedAtRest = 0, fixedMoving = 0;
    double settleTime = 0.0;   //!< simulated [s]
    double height = 0.0;       //!< top of the packing, max(z + r) [m]
    double wallSeconds = 0.0;
    bool settled = true;       //!< false when settleMaxTime was reached
};

using LogFunction = std::function<void(const std::string&)>;

ParticleSet insertParticles(const Parameters& p);
ParticleSet preparePacking(const Parameters& p, PreparationReport& report, const LogFunction& log);

//- The keys a packing depends on, as text (geometry except rotationRate,
//  particles, physics, preparation except packing, run.seed)
std::string packingIdentity(const Parameters& p);
void savePacking(const std::string& path, const ParticleSet& particles, const Parameters& p);
//- Load; throws ConfigError (key preparation.packing) when it was made
//  with other keys, IoError when unreadable
ParticleSet loadPacking(const std::string& path, const Parameters& p);

} // namespace demcore
