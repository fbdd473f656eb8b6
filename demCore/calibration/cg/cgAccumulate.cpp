#include "cg/cgAccumulate.hpp"

#include <algorithm>
#include <cmath>

namespace demcore
{
namespace calibration
{

namespace
{

constexpr double pi = 3.14159265358979323846;

// Cylindrical basis at a point
struct Basis
{
    Eigen::Vector3d er, ephi;
    double r, z;
};

Basis basisAt(const Eigen::Vector3d& x)
{
    Basis b;
    b.r = std::hypot(x.x(), x.y());
    const double phi = std::atan2(x.y(), x.x());
    b.er = Eigen::Vector3d(std::cos(phi), std::sin(phi), 0);
    b.ephi = Eigen::Vector3d(-std::sin(phi), std::cos(phi), 0);
    b.z = x.z();
    return b;
}

Eigen::Vector3d toCylindrical(const Basis& b, const Eigen::Vector3d& v)
{
    return Eigen::Vector3d(v.dot(b.er), v.dot(b.ephi), v.z());
}

} // namespace


CgSums::CgSums(std::size_t cells)
:
    n(cells, 0), m(cells, 0), dmdr(cells, 0), dmdz(cells, 0),
    vol(cells, 0), w(cells, 0), dwdr(cells, 0), dwdz(cells, 0),
    j(cells, Eigen::Vector3d::Zero()),
    mvv(cells, Eigen::Matrix3d::Zero()),
    contact(cells, Eigen::Matrix3d::Zero())
{}

namespace
{
// the CgTimeSlices component order (coarseGraining.hpp)
constexpr int symRow[6] = {0, 0, 0, 1, 1, 2};
constexpr int symCol[6] = {0, 1, 2, 1, 2, 2};
} // namespace

void CgSums::add(const CgSums& o)
{
    for (std::size_t c = 0; c < cells(); ++c)
    {
        n[c] += o.n[c]; m[c] += o.m[c]; dmdr[c] += o.dmdr[c];
        dmdz[c] += o.dmdz[c]; vol[c] += o.vol[c]; w[c] += o.w[c];
        dwdr[c] += o.dwdr[c]; dwdz[c] += o.dwdz[c]; j[c] += o.j[c];
        mvv[c] += o.mvv[c]; contact[c] += o.contact[c];
    }
}

void CgSums::pack(std::vector<double>& out) const
{
    const std::size_t nc = cells();
    const std::size_t o = out.size();
    out.resize(o + CgTimeSlices::nComponents*nc);
    double* p = out.data() + o;
    for (const std::vector<double>* v :
         {&n, &m, &dmdr, &dmdz, &vol, &w, &dwdr, &dwdz})
    {
        std::copy(v->begin(), v->end(), p);
        p += nc;
    }
    for (int d = 0; d < 3; ++d, p += nc)
        for (std::size_t c = 0; c < nc; ++c) p[c] = j[c](d);
    for (int q = 0; q < 6; ++q, p += nc)
        for (std::size_t c = 0; c < nc; ++c)
            p[c] = mvv[c](symRow[q], symCol[q]);
    for (int q = 0; q < 6; ++q, p += nc)
        for (std::size_t c = 0; c < nc; ++c)
            p[c] = 0.5*(contact[c](symRow[q], symCol[q])
                      + contact[c](symCol[q], symRow[q]));
}

void CgSums::addPacked(const double* p, double weight)
{
    const std::size_t nc = cells();
    for (std::vector<double>* v : {&n, &m, &dmdr, &dmdz, &vol, &w, &dwdr,
                                   &dwdz})
    {
        for (std::size_t c = 0; c < nc; ++c) (*v)[c] += weight*p[c];
        p += nc;
    }
    for (int d = 0; d < 3; ++d, p += nc)
        for (std::size_t c = 0; c < nc; ++c) j[c](d) += weight*p[c];
    for (std::vector<Eigen::Matrix3d>* t : {&mvv, &contact})
    {
        for (int q = 0; q < 6; ++q, p += nc)
        {
            for (std::size_t c = 0; c < nc; ++c)
            {
                const double v = weight*p[c];
                (*t)[c](symRow[q], symCol[q]) += v;
                if (symRow[q] != symCol[q])
                    (*t)[c](symCol[q], symRow[q]) += v;
            }
        }
    }
}


void accumulateSnapshot
(
    const Snapshot& snap,
    const ParticleTable& particles,
    const CgGrid& grid,
    const CgKernel& kernel,
    double wedgeAngle,
    bool includeFixed,
    CgSums& sums
)
{
    const double c = kernel.cutoff();
    const double phiW = wedgeAngle;
    // particles
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (!includeFixed && !particles.isFree(i))
        {
            continue;
        }
        const Basis b = basisAt(snap.position[i]);
        if (!(b.r > 0))
        {
            continue;   // on the axis: no toroidal volume
        }
        const double m = particles.mass[i];
        const double vol = 4.0/3.0*pi*std::pow(particles.radius[i], 3);
        const Eigen::Vector3d v = toCylindrical(b, snap.velocity[i]);
        const double w = v.y()/b.r;
        const Eigen::Matrix3d vv = v*v.transpose();
        const double scale = 1.0/(phiW*b.r);
        const CellRange cr = grid.around(b.r, b.z, c);
        if (cr.empty())
        {
            continue;
        }
        for (std::size_t iz = cr.iz0; iz <= cr.iz1; ++iz)
        {
            for (std::size_t ir = cr.ir0; ir <= cr.ir1; ++ir)
            {
                double psi, dpr, dpz;
                kernel.valueAndGradient(grid.r(ir) - b.r,
                                        grid.z(iz) - b.z, psi, dpr, dpz);
                if (psi == 0)
                {
                    continue;
                }
                psi *= scale;
                dpr *= scale;
                dpz *= scale;
                const std::size_t ci = iz*grid.nr + ir;
                sums.n[ci] += psi;
                sums.m[ci] += m*psi;
                sums.dmdr[ci] += m*dpr;
                sums.dmdz[ci] += m*dpz;
                sums.vol[ci] += vol*psi;
                sums.w[ci] += m*w*psi;
                sums.dwdr[ci] += m*w*dpr;
                sums.dwdz[ci] += m*w*dpz;
                sums.j[ci] += (m*psi)*v;
                sums.mvv[ci] += (m*psi)*vv;
            }
        }
    }

    // contacts: f (x) b spread along the branch line
    const double step = c/12;
    for (std::size_t q = 0; q < snap.contactI.size(); ++q)
    {
        const Eigen::Vector3d& f = snap.contactForce[q];
        const Eigen::Vector3d& bvec = snap.contactBranch[q];
        const Eigen::Vector3d& xi =
            snap.position[static_cast<std::size_t>(snap.contactI[q])];
        const std::size_t nSeg = std::max<std::size_t>
        (
            1, static_cast<std::size_t>(std::ceil(bvec.norm()/step))
        );
        for (std::size_t s = 0; s < nSeg; ++s)
        {
            const double t = (s + 0.5)/double(nSeg);
            const Eigen::Vector3d x = xi - t*bvec;
            const Basis b = basisAt(x);
            if (!(b.r > 0))
            {
                continue;
            }
            const CellRange cr = grid.around(b.r, b.z, c);
            if (cr.empty())
            {
                continue;
            }
            const Eigen::Matrix3d fb =
                toCylindrical(b, f)*toCylindrical(b, bvec).transpose()
              /(double(nSeg)*phiW*b.r);
            for (std::size_t iz = cr.iz0; iz <= cr.iz1; ++iz)
            {
                for (std::size_t ir = cr.ir0; ir <= cr.ir1; ++ir)
                {
                    const double psi =
                        kernel.value(grid.r(ir) - b.r, grid.z(iz) - b.z);
                    if (psi != 0)
                    {
                        sums.contact[iz*grid.nr + ir] += psi*fb;
                    }
                }
            }
        }
    }
}


CgSums accumulateWindow
(
    const SnapshotFile& file,
    const std::vector<SnapshotEntry>& use,
    const Snapshot& first,
    const CgGrid& grid,
    const CgKernel& kernel,
    double wedgeAngle,
    const CgSettings& settings,
    CgTimeSlices& TS
)
{
    const std::size_t cells = grid.cells();
    CgSums S(cells);

    // time slices: snapshot k belongs to slice k nSlices / nSnapshots
    const std::size_t nSlices = settings.maxTimeSlices == 0 ? 0
        : std::min(use.size(), settings.maxTimeSlices);
    auto sliceOf = [&](std::size_t k)
    {
        return nSlices == 0 ? 0 : k*nSlices/use.size();
    };
    TS.nSlices = nSlices;
    TS.cells = cells;
    CgSums T(cells);    // the current slice (all snapshots when none kept)
    double tSliceFirst = use.front().time;
    std::size_t inSlice = 0;

    for (std::size_t k = 0; k < use.size(); ++k)
    {
        const Snapshot snap = k == 0 ? first : file.read(use[k]);
        accumulateSnapshot(snap, file.particles(), grid, kernel, wedgeAngle,
                           settings.includeFixed, T);

        // the slice ends with its last snapshot
        ++inSlice;
        if (k + 1 == use.size() || sliceOf(k + 1) != sliceOf(k))
        {
            S.add(T);
            if (nSlices > 0)
            {
                T.pack(TS.sums);
                TS.nSnapshots.push_back(double(inSlice));
                TS.tFirst.push_back(tSliceFirst);
                TS.tLast.push_back(use[k].time);
            }
            T.clear();
            inSlice = 0;
            if (k + 1 < use.size()) tSliceFirst = use[k + 1].time;
        }
    }
    return S;
}

} // namespace calibration
} // namespace demcore
