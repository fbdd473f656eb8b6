#pragma once
// Domain: the simulated region. It knows its periodic images (index 0 is the
// identity), wraps a particle that left through a periodic face back in (and
// says which transform it applied), tells which periodic copies of a point
// lie within a range of the domain (the ghosts of the neighbour search),
// and owns the smooth walls.
#include "demcore/geometry/Image.hpp"
#include "demcore/geometry/Wall.hpp"
#include <string>
#include <vector>

namespace demcore
{

class Domain
{
public:
    virtual ~Domain() = default;

    //- The periodic transforms; images()[0] is the identity
    const std::vector<Image>& images() const { return images_; }
    const std::vector<Wall>& walls() const { return walls_; }
    std::vector<Wall>& walls() { return walls_; }

    //- Bring x back into the domain; returns the transform applied (the
    //  identity when x was inside). Velocities rotate with it.
    virtual Image wrap(Vec3& x) const = 0;

    //- Append the indices of the images m (m > 0) with images()[m].apply(x)
    //  within distance range of the domain
    virtual void ghostImages(const Vec3& x, double range, std::vector<int>& out) const = 0;

    //- Check the domain is large enough for an interaction range (each
    //  particle sees at most one copy of another); throws SetupError
    virtual void checkRange(double range) const = 0;

    //- Volume of the region up to height h [m^3]
    virtual double volume(double h) const = 0;
    //- Is a sphere of radius r at x fully inside (off walls and faces)?
    virtual bool insideWithMargin(const Vec3& x, double margin) const = 0;
    //- Bounding box of the region up to height h
    virtual void bounds(double h, Vec3& lo, Vec3& hi) const = 0;

    virtual std::string describe() const = 0;

protected:
    std::vector<Image> images_{Image{}};
    std::vector<Wall> walls_;
};

} // namespace demcore
