#include "demcore/geometry/RoughBed.hpp"
#include <algorithm>
#include <cmath>
#include <random>

namespace demcore
{

std::vector<BedSphere> roughBed(double L, double W, bool periodicX, double dMin, double dMax,
                                double coverage, std::uint64_t seed, long attempts)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<BedSphere> bed;
    // a cell grid over the floor (cells of at least dMax: a sphere's
    // neighbours lie in the 3 x 3 cells around it), periodic in y (and in x
    // when periodicX)
    const long nx = std::max(1L, long(L/dMax)), ny = std::max(1L, long(W/dMax));
    std::vector<std::vector<int>> cells(std::size_t(nx*ny));
    auto cellX = [&](double x) { return std::min(nx - 1, std::max(0L, long(x/L*double(nx)))); };
    auto cellY = [&](double y) { return std::min(ny - 1, std::max(0L, long(y/W*double(ny)))); };
    // fewer than 3 cells along a periodic axis: the 3 x 3 block would visit
    // a cell twice; the neighbours are then every sphere of the axis
    const long reachX = periodicX && nx < 3 ? 0 : 1, reachY = ny < 3 ? 0 : 1;
    const double area = L*W;
    double covered = 0.0;
    long failed = 0;
    while (covered < coverage*area && failed < attempts)
    {
        const double r = 0.5*(dMin + (dMax - dMin)*u(rng));
        const double x = periodicX ? L*u(rng) : r + (L - 2.0*r)*u(rng);
        const Vec3 c{x, W*u(rng), r};
        const long cx = cellX(c.x), cy = cellY(c.y);
        bool free = true;
        auto overlapsIn = [&](long ix, long iy)
        {
            for (int k : cells[std::size_t(ix*ny + iy)])
            {
                const BedSphere& b = bed[std::size_t(k)];
                double ddx = c.x - b.x.x, ddy = c.y - b.x.y;
                if (periodicX) ddx -= L*std::round(ddx/L);
                ddy -= W*std::round(ddy/W);
                const double s = r + b.radius;
                if (ddx*ddx + ddy*ddy < s*s) return true;
            }
            return false;
        };
        const long x0 = reachX ? cx - 1 : 0, x1 = reachX ? cx + 1 : nx - 1;
        const long y0 = reachY ? cy - 1 : 0, y1 = reachY ? cy + 1 : ny - 1;
        for (long ix = x0; ix <= x1 && free; ++ix)
        {
            long jx = ix;
            if (periodicX) jx = (ix % nx + nx) % nx;
            else if (ix < 0 || ix >= nx) continue;
            for (long iy = y0; iy <= y1 && free; ++iy)
                if (overlapsIn(jx, (iy % ny + ny) % ny)) free = false;
        }
        if (!free) { ++failed; continue; }
        failed = 0;
        cells[std::size_t(cx*ny + cy)].push_back(int(bed.size()));
        bed.push_back({c, r});
        covered += M_PI*r*r;
    }
    return bed;
}

} // namespace demcore
