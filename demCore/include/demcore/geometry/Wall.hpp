#pragma once
// Wall: a smooth geometric wall, axisymmetric about z or a horizontal plane:
//   BottomPlane    z = position, particles above it,
//   InnerCylinder  r = position, particles outside it (r > R),
//   OuterCylinder  r = position, particles inside it (r < R),
//   PlaneLowX      x = position, particles beyond it (x > position),
//   PlaneHighX     x = position, particles before it (x < position)
//                  (the back wall, gate and end wall of the collapse slab),
//   SlotFloor      the sheet z = position without the slot |x - c| < w/2
//                  (the open floor of the slot silo, Wall::slotFloor): a
//                  particle over the sheet touches the plane (either side),
//                  one over the slot the nearer of the slot's two edges,
//                  the lines (x = c -+ w/2, z = position) along y.
// The wall surface moves rigidly with the rotation rate about z (rad/s),
// a bottom plane only where r > splitRadius (split-bottom cell).
#include "demcore/core/Vec3.hpp"
#include <cmath>
#include <string>

namespace demcore
{

class Wall
{
public:
    enum Type { BottomPlane, InnerCylinder, OuterCylinder, PlaneLowX, PlaneHighX, SlotFloor };

    Wall(std::string name, Type type, double position, double rotationRate = 0.0,
         double splitRadius = 0.0)
        : name_(std::move(name)), type_(type), pos_(position), omega_(rotationRate),
          split_(splitRadius)
    {}

    //- The slot silo's open floor: the plane z = position less the slot
    //  |x - slotCentre| < slotWidth/2
    static Wall slotFloor(std::string name, double position, double slotCentre, double slotWidth)
    {
        Wall w(std::move(name), SlotFloor, position);
        w.slotCentre_ = slotCentre;
        w.slotHalf_ = 0.5*slotWidth;
        return w;
    }

    const std::string& name() const { return name_; }
    Type type() const { return type_; }
    double position() const { return pos_; }
    double rotationRate() const { return omega_; }

    //- Distance from x to the wall surface (positive on the particle side)
    //  and the unit normal pointing from the wall to x
    double distance(const Vec3& x, Vec3& n) const
    {
        if (type_ == BottomPlane) { n = {0, 0, 1}; return x.z - pos_; }
        if (type_ == PlaneLowX) { n = {1, 0, 0}; return x.x - pos_; }
        if (type_ == PlaneHighX) { n = {-1, 0, 0}; return pos_ - x.x; }
        if (type_ == SlotFloor) return slotDistance(x, n);
        const double r = std::sqrt(x.x*x.x + x.y*x.y);
        const Vec3 er = r > 0.0 ? Vec3{x.x/r, x.y/r, 0.0} : Vec3{1, 0, 0};
        if (type_ == InnerCylinder) { n = er; return r - pos_; }
        n = -er;
        return pos_ - r;
    }

    //- Velocity of the wall surface at point p
    Vec3 velocity(const Vec3& p) const
    {
        if (omega_ == 0.0) return {};
        if (type_ == BottomPlane && p.x*p.x + p.y*p.y <= split_*split_) return {};
        return {-omega_*p.y, omega_*p.x, 0.0};
    }
    //- Angular velocity of the wall at point p
    Vec3 angularVelocity(const Vec3& p) const
    {
        return velocity(p).x == 0.0 && velocity(p).y == 0.0 ? Vec3{} : Vec3{0.0, 0.0, omega_};
    }

private:
    //- Distance to the slotted sheet: over the sheet |z - position|, over
    //  the slot the distance to the nearer edge line, normal from the
    //  nearest point to x (continuous where the two meet: there the edge's
    //  normal is the plane's)
    double slotDistance(const Vec3& x, Vec3& n) const
    {
        const double dz = x.z - pos_, u = x.x - slotCentre_;
        const double beyond = std::fabs(u) - slotHalf_; // >= 0: over the sheet
        if (beyond >= 0.0)
        {
            n = {0.0, 0.0, dz < 0.0 ? -1.0 : 1.0};
            return std::fabs(dz);
        }
        const double dx = u < 0.0 ? -beyond : beyond; // from the nearer edge, into the slot
        const double dist = std::sqrt(dx*dx + dz*dz);
        n = dist > 0.0 ? Vec3{dx/dist, 0.0, dz/dist} : Vec3{0.0, 0.0, 1.0};
        return dist;
    }

    std::string name_;
    Type type_;
    double pos_, omega_, split_;
    double slotCentre_ = 0.0, slotHalf_ = 0.0; //!< SlotFloor only
};

} // namespace demcore
