#pragma once
// Image: a periodic copy transform x' = R_z(angle) x + t (a rotation about
// the cell axis z followed by a translation). The periodic box uses pure
// translations, the periodic wedge pure rotations. Velocities, angular
// velocities, forces and torques transform with R only.
#include "demcore/core/Vec3.hpp"
#include <cmath>

namespace demcore
{

struct Image
{
    double c = 1.0, s = 0.0; //!< cos and sin of the rotation angle
    Vec3 t;                  //!< translation

    static Image rotation(double angle) { Image m; m.c = std::cos(angle); m.s = std::sin(angle); return m; }
    static Image translation(const Vec3& shift) { Image m; m.t = shift; return m; }

    Vec3 rotate(const Vec3& a) const { return {c*a.x - s*a.y, s*a.x + c*a.y, a.z}; }
    Vec3 rotateBack(const Vec3& a) const { return {c*a.x + s*a.y, -s*a.x + c*a.y, a.z}; }
    Vec3 apply(const Vec3& a) const { return rotate(a) + t; }
    bool identity() const { return c == 1.0 && s == 0.0 && t.x == 0.0 && t.y == 0.0 && t.z == 0.0; }
    bool pureTranslation() const { return c == 1.0 && s == 0.0; }
};

} // namespace demcore
