#include "cg/cgGrid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace demcore
{
namespace calibration
{

CellRange CgGrid::around(double rs, double zs, double c) const
{
    auto lo = [](double x, double x0, double h)
    {
        return std::max(0.0, std::ceil((x - x0)/h - 0.5));
    };
    auto hi = [](double x, double x0, double h, std::size_t n)
    {
        return std::min(double(n) - 1, std::floor((x - x0)/h - 0.5));
    };
    CellRange cr{1, 0, 1, 0};
    const double a0 = lo(rs - c, rLo, dr), a1 = hi(rs + c, rLo, dr, nr);
    const double b0 = lo(zs - c, zLo, dz), b1 = hi(zs + c, zLo, dz, nz);
    if (a1 < a0 || b1 < b0)
    {
        return cr;
    }
    cr.ir0 = static_cast<std::size_t>(a0);
    cr.ir1 = static_cast<std::size_t>(a1);
    cr.iz0 = static_cast<std::size_t>(b0);
    cr.iz1 = static_cast<std::size_t>(b1);
    return cr;
}


CgGrid gridOverParticles
(
    const SnapshotFile& file,
    const Snapshot& first,
    const CgSettings& settings
)
{
    const ParticleTable& pt = file.particles();
    double rmin = 1e300, rmax = -1e300, zmin = 1e300, zmax = -1e300;
    double maxR = 0;
    for (std::size_t i = 0; i < pt.size(); ++i)
    {
        if (!pt.isFree(i))
        {
            continue;
        }
        const Eigen::Vector3d& x = first.position[i];
        const double r = std::hypot(x.x(), x.y());
        rmin = std::min(rmin, r - pt.radius[i]);
        rmax = std::max(rmax, r + pt.radius[i]);
        zmin = std::min(zmin, x.z() - pt.radius[i]);
        zmax = std::max(zmax, x.z() + pt.radius[i]);
        maxR = std::max(maxR, pt.radius[i]);
    }
    const double rLo = std::isnan(settings.rLo) ? std::max(0.0, rmin)
                                                : settings.rLo;
    const double rHi = std::isnan(settings.rHi) ? rmax : settings.rHi;
    const double zLo = std::isnan(settings.zLo) ? zmin : settings.zLo;
    const double zHi = std::isnan(settings.zHi) ? zmax + maxR : settings.zHi;
    if (!(rHi > rLo) || !(zHi > zLo))
    {
        throw std::runtime_error
        (
            "snapshot file '" + file.path() + "': empty grid range"
        );
    }
    CgGrid grid;
    grid.rLo = rLo;
    grid.zLo = zLo;
    grid.nr = settings.nr;
    grid.nz = settings.nz;
    grid.dr = (rHi - rLo)/double(grid.nr);
    grid.dz = (zHi - zLo)/double(grid.nz);
    return grid;
}

} // namespace calibration
} // namespace demcore
