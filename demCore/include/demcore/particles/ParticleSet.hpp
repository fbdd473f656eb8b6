#pragma once
// ParticleSet: the spheres of a simulation, structure-of-arrays. Index i is
// the stable particle id (written as /particles/id). Kinds follow the
// snapshot layout: 0 free, 1 fixed wall particle at rest, 2 fixed wall
// particle moving rigidly with the rotation rate about the z axis.
#include "demcore/core/Vec3.hpp"
#include <cstdint>
#include <vector>

namespace demcore
{

enum ParticleKind : std::int8_t { Free = 0, FixedAtRest = 1, FixedMoving = 2 };

struct ParticleSet
{
    std::vector<Vec3> x, v, w;       //!< position, velocity, angular velocity
    std::vector<Vec3> f, t;          //!< force, torque of the current step
    std::vector<double> radius, mass;
    std::vector<double> invMass, invInertia; //!< 0 for fixed particles
    std::vector<std::int8_t> kind;

    std::size_t size() const { return x.size(); }

    //- Append a sphere of radius r and density rho
    void add(const Vec3& pos, double r, double rho, ParticleKind k = Free);
    //- Set a particle's kind (fixed ones get zero inverse mass and inertia)
    void setKind(std::size_t i, ParticleKind k);
    //- Keep the particles where keep[i] is true (ids are renumbered)
    void keepOnly(const std::vector<bool>& keep);
    //- Renumber in layers: ascending (floor(z/h), floor(y/h), floor(x/h)),
    //  ties in the present order. Particles close in space then have close
    //  ids: a block of ids touches few others, and the engine's thread
    //  ranges (contiguous ids) meet at about one horizontal plane
    void sortInLayers(double h);
    //- Sum of m v^2/2 + I w^2/2 of the free particles [J]
    double kineticEnergy() const;
    std::size_t countKind(ParticleKind k) const;
};

} // namespace demcore
