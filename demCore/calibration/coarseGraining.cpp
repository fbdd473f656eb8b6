#include "coarseGraining.hpp"
#include "steadyState.hpp"
#include "timeSeries.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace demcore
{
namespace calibration
{

namespace rh = granular::rheology;

namespace
{

constexpr double pi = 3.14159265358979323846;

std::string bad(const char* key, double v, const std::string& allowed)
{
    std::ostringstream os;
    os.precision(10);
    os << "cg setting '" << key << "' = " << v << " is out of range: allowed "
       << allowed;
    return os.str();
}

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

// The accumulated sums on the grid (over snapshots)
struct Sums
{
    std::vector<double> n, m, dmdr, dmdz, vol, w, dwdr, dwdz;
    std::vector<Eigen::Vector3d> j;
    std::vector<Eigen::Matrix3d> mvv, contact;

    explicit Sums(std::size_t cells)
    :
        n(cells, 0), m(cells, 0), dmdr(cells, 0), dmdz(cells, 0),
        vol(cells, 0), w(cells, 0), dwdr(cells, 0), dwdz(cells, 0),
        j(cells, Eigen::Vector3d::Zero()),
        mvv(cells, Eigen::Matrix3d::Zero()),
        contact(cells, Eigen::Matrix3d::Zero())
    {}

    std::size_t cells() const { return n.size(); }

    void clear()
    {
        *this = Sums(cells());
    }

    void add(const Sums& o)
    {
        for (std::size_t c = 0; c < cells(); ++c)
        {
            n[c] += o.n[c]; m[c] += o.m[c]; dmdr[c] += o.dmdr[c];
            dmdz[c] += o.dmdz[c]; vol[c] += o.vol[c]; w[c] += o.w[c];
            dwdr[c] += o.dwdr[c]; dwdz[c] += o.dwdz[c]; j[c] += o.j[c];
            mvv[c] += o.mvv[c]; contact[c] += o.contact[c];
        }
    }

    // the CgTimeSlices component order (coarseGraining.hpp)
    static constexpr int symRow[6] = {0, 0, 0, 1, 1, 2};
    static constexpr int symCol[6] = {0, 1, 2, 1, 2, 2};

    //- Append this slice to out.sums ([component][cell])
    void pack(std::vector<double>& out) const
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

    //- Add weight times a packed slice
    void addPacked(const double* p, double weight)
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
};

constexpr int Sums::symRow[6];
constexpr int Sums::symCol[6];

// The time-averaged fields of res from the sums of nSnapshots snapshots
void fieldsFromSums(const Sums& S, double nSnapshots, CgResult& res)
{
    const std::size_t cells = S.cells();
    const double inv = 1.0/nSnapshots;
    res.numberDensity.resize(cells);
    res.density.resize(cells);
    res.solidFraction.resize(cells);
    res.velocity.assign(cells, Eigen::Vector3d::Zero());
    res.angularVelocity.assign(cells, 0);
    res.dOmegaDr.assign(cells, 0);
    res.dOmegaDz.assign(cells, 0);
    res.stressKinetic.assign(cells, Eigen::Matrix3d::Zero());
    res.stressContact.resize(cells);
    res.stress.resize(cells);
    for (std::size_t ci = 0; ci < cells; ++ci)
    {
        res.numberDensity[ci] = S.n[ci]*inv;
        const double rho = S.m[ci]*inv;
        res.density[ci] = rho;
        res.solidFraction[ci] = S.vol[ci]*inv;
        if (rho > 0)
        {
            const Eigen::Vector3d u = S.j[ci]*inv/rho;
            res.velocity[ci] = u;
            const double w = S.w[ci]/S.m[ci];
            res.angularVelocity[ci] = w;
            res.dOmegaDr[ci] = (S.dwdr[ci] - w*S.dmdr[ci])/S.m[ci];
            res.dOmegaDz[ci] = (S.dwdz[ci] - w*S.dmdz[ci])/S.m[ci];
            res.stressKinetic[ci] = S.mvv[ci]*inv - rho*u*u.transpose();
        }
        res.stressContact[ci] = S.contact[ci]*inv;
        res.stress[ci] = res.stressKinetic[ci] + res.stressContact[ci];
    }
}

// Cells whose centre lies within the cut-off of (r, z)
struct CellRange
{
    std::size_t ir0, ir1, iz0, iz1;   // inclusive; empty when ir0 > ir1
    bool empty() const { return ir0 > ir1 || iz0 > iz1; }
};

class Grid
{
public:
    double rLo, zLo, dr, dz;
    std::size_t nr, nz;

    double r(std::size_t ir) const { return rLo + (ir + 0.5)*dr; }
    double z(std::size_t iz) const { return zLo + (iz + 0.5)*dz; }

    CellRange around(double rs, double zs, double c) const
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
};

// Wedge angle: /parameters, else 2 pi / round(2 pi / phi-extent)
double findWedgeAngle
(
    const SnapshotFile& f,
    const Snapshot& first,
    std::string& how
)
{
    double v = 0;
    std::string name;
    if (f.parameter({"geometry.wedgeAngle"}, v, &name))
    {
        how = "parameters attribute '" + name + "' [deg]";
        return v*pi/180;
    }
    if (f.parameter({"wedgeAngle"}, v, &name))
    {
        how = "parameters attribute '" + name + "' [rad]";
        return v;
    }
    double lo = 1e300, hi = -1e300;
    const ParticleTable& pt = f.particles();
    for (std::size_t i = 0; i < pt.size(); ++i)
    {
        const double phi = std::atan2(first.position[i].y(),
                                      first.position[i].x());
        lo = std::min(lo, phi);
        hi = std::max(hi, phi);
    }
    const double extent = hi - lo;
    if (!(extent > 0))
    {
        throw std::runtime_error
        (
            "snapshot file '" + f.path() + "': cannot estimate the wedge "
            "angle (no /parameters attribute 'wedgeAngle' and the particles "
            "span no angle): give --wedge-angle"
        );
    }
    const double copies = std::max(1.0, std::round(2*pi/extent));
    how = "estimated from the particles' angular extent ("
        + std::to_string(extent*180/pi) + " deg)";
    return 2*pi/copies;
}

double requireParameter
(
    const SnapshotFile& f,
    double given,
    std::initializer_list<const char*> names,
    const char* option,
    double fallback,
    bool hasFallback
)
{
    if (!std::isnan(given))
    {
        return given;
    }
    double v = 0;
    if (f.parameter(names, v))
    {
        return v;
    }
    if (hasFallback)
    {
        return fallback;
    }
    std::string list;
    for (const char* n : names)
    {
        list += std::string(list.empty() ? "" : ", ") + n;
    }
    throw std::runtime_error
    (
        "snapshot file '" + f.path() + "': none of the /parameters attributes "
        + list + " is present: give " + option
    );
}

} // namespace


std::string validate(const CgSettings& s)
{
    if (s.nr < 2) return bad("nr", double(s.nr), ">= 2");
    if (s.nz < 2) return bad("nz", double(s.nz), ">= 2");
    if (!std::isnan(s.rLo) && !(s.rLo >= 0)) return bad("rLo", s.rLo, ">= 0");
    if (!std::isnan(s.rLo) && !std::isnan(s.rHi) && !(s.rHi > s.rLo))
        return bad("rHi", s.rHi, "> rLo");
    if (!std::isnan(s.zLo) && !std::isnan(s.zHi) && !(s.zHi > s.zLo))
        return bad("zHi", s.zHi, "> zLo");
    if (!std::isnan(s.width) && !(s.width > 0))
        return bad("width", s.width, "> 0");
    if (!std::isnan(s.cutoff) && !(s.cutoff > 0))
        return bad("cutoff", s.cutoff, "> 0");
    if (!(s.tEnd >= s.tStart)) return bad("tEnd", s.tEnd, ">= tStart");
    if (s.stride < 1) return bad("stride", double(s.stride), ">= 1");
    if (!std::isnan(s.wedgeAngle) && !(s.wedgeAngle > 0
                                       && s.wedgeAngle <= 2*pi + 1e-12))
        return bad("wedgeAngle", s.wedgeAngle, "0 < wedgeAngle <= 2 pi");
    if (!(s.centreFraction > 0 && s.centreFraction < 1))
        return bad("centreFraction", s.centreFraction, "0 < value < 1");
    if (!(s.criticalFraction > 0 && s.criticalFraction <= s.centreFraction))
        return bad("criticalFraction", s.criticalFraction,
                   "0 < value <= centreFraction");
    if (!std::isnan(s.excludeRAbove) && !std::isnan(s.excludeRBelow)
     && !(s.excludeRAbove > s.excludeRBelow))
        return bad("excludeRAbove", s.excludeRAbove, "> excludeRBelow");
    if (!std::isnan(s.excludeZAbove) && !std::isnan(s.excludeZBelow)
     && !(s.excludeZAbove > s.excludeZBelow))
        return bad("excludeZAbove", s.excludeZAbove, "> excludeZBelow");
    return std::string();
}


ShearStress shearStressFromName(const std::string& name, const std::string& what)
{
    if (name == "deviatoric")
    {
        return ShearStress::deviatoric;
    }
    if (name == "shearPlanes")
    {
        return ShearStress::shearPlanes;
    }
    throw std::invalid_argument
    (
        what + " = '" + name + "' is not known: allowed deviatoric, "
        "shearPlanes"
    );
}


std::string shearStressName(ShearStress s)
{
    return s == ShearStress::deviatoric ? "deviatoric" : "shearPlanes";
}


double deviatoricShearStress(const Eigen::Matrix3d& sigma)
{
    const Eigen::Matrix3d sym = 0.5*(sigma + sigma.transpose());
    const Eigen::Matrix3d dev =
        sym - (sym.trace()/3)*Eigen::Matrix3d::Identity();
    return std::sqrt(0.5*(dev.array()*dev.array()).sum());
}


double shearPlaneStress(const Eigen::Matrix3d& sigma)
{
    return std::hypot(0.5*(sigma(0, 1) + sigma(1, 0)),
                      0.5*(sigma(2, 1) + sigma(1, 2)));
}


CgResult coarseGrain(const SnapshotFile& file, const CgSettings& settings)
{
    const std::string msg = validate(settings);
    if (!msg.empty())
    {
        throw std::invalid_argument(msg);
    }
    double tStart = settings.tStart;
    std::string steadyMessage;
    if (settings.steadyStart)
    {
        const SteadyState st = detectSteadyState(file);
        steadyMessage = st.message;
        if (!st.found)
        {
            throw std::runtime_error("snapshot file '" + file.path()
                + "': tStart = auto: " + st.message + "; give tStart");
        }
        tStart = std::max(tStart, st.tStart);
    }
    const std::vector<SnapshotEntry> all = file.window(tStart, settings.tEnd);
    std::vector<SnapshotEntry> use;
    for (std::size_t k = 0; k < all.size(); k += settings.stride)
    {
        use.push_back(all[k]);
    }
    if (use.empty())
    {
        std::ostringstream os;
        os << "snapshot file '" << file.path() << "': no snapshot in the time "
           << "window [" << settings.tStart << ", " << settings.tEnd << "] s ("
           << file.entries().size() << " snapshots";
        if (!file.entries().empty())
        {
            os << " from t = " << file.entries().front().time << " to "
               << file.entries().back().time << " s";
        }
        os << ")";
        throw std::runtime_error(os.str());
    }

    const ParticleTable& pt = file.particles();
    const Snapshot first = file.read(use.front());

    // material from the particle table and the parameters
    double sumR = 0, sumM = 0, sumV = 0, maxR = 0;
    std::size_t nFree = 0;
    for (std::size_t i = 0; i < pt.size(); ++i)
    {
        if (!pt.isFree(i))
        {
            continue;
        }
        ++nFree;
        sumR += pt.radius[i];
        sumM += pt.mass[i];
        sumV += 4.0/3.0*pi*std::pow(pt.radius[i], 3);
        maxR = std::max(maxR, pt.radius[i]);
    }
    if (nFree == 0)
    {
        throw std::runtime_error
        (
            "snapshot file '" + file.path() + "': no free particles (kind 0)"
        );
    }

    CgResult res;
    res.settings = settings;
    res.source = file.path();
    res.creatorVersion = file.creatorVersion();
    res.config = file.configText();
    res.nSnapshots = use.size();
    res.tFirst = use.front().time;
    res.tLast = use.back().time;
    res.includeFixed = settings.includeFixed;

    rh::MaterialProperties& mat = res.material;
    mat.d = 2*sumR/double(nFree);    // paper: d_p = <d>
    mat.rho = sumM/sumV;
    // the engine's /parameters names (demCore run, SI except the angles in
    // degrees), then short names (synthetic files)
    mat.k = requireParameter(file, settings.stiffness,
        {"contact.normalStiffness", "k"}, "--stiffness", 0, false);
    mat.g = requireParameter(file, settings.gravity,
        {"physics.gravity", "g"}, "--gravity", 0, false);
    res.surfaceTension = requireParameter(file, settings.surfaceTension,
        {"liquidBridge.surfaceTension", "sigma"}, "--sigma", 0, true);
    if (std::isnan(settings.surfaceTension)
     && file.stringParameter("contact.adhesion") == "none")
    {
        res.surfaceTension = 0;     // no liquid bridges in this run
    }
    if (!std::isnan(settings.contactAngle))
    {
        res.contactAngle = settings.contactAngle;
    }
    else
    {
        double deg = 20;
        res.contactAngle = file.parameter({"liquidBridge.contactAngle"}, deg)
            ? deg*pi/180
            : requireParameter(file, notSet, {"theta"}, "", 20*pi/180, true);
    }
    res.rotationRate = requireParameter(file, settings.rotationRate,
        {"geometry.rotationRate", "Omega"}, "--omega", 0, true);
    res.fillHeight = requireParameter(file, settings.fillHeight,
        {"geometry.fillHeight", "fillHeight"}, "--fill-height", 0, true);

    // the analysis region (see CgSettings)
    {
        CgSettings& rs = res.settings;
        double Ri = 0, Ro = 0;
        const bool geo = file.parameter({"geometry.innerRadius"}, Ri)
                      && file.parameter({"geometry.outerRadius"}, Ro)
                      && res.fillHeight > 0 && Ro > Ri;
        const double d = mat.d;
        const double fr = (0.045 - 0.0147)/(0.110 - 0.0147);
        if (std::isnan(rs.excludeRBelow))
            rs.excludeRBelow = geo ? Ri + fr*(Ro - Ri) : 0.045;
        if (std::isnan(rs.excludeRAbove))
            rs.excludeRAbove = geo ? Ro - (5.0/2.2)*d : 0.105;
        if (std::isnan(rs.excludeZBelow))
            rs.excludeZBelow = geo ? (4.0/2.2)*d : 0.004;
        if (std::isnan(rs.excludeZAbove))
            rs.excludeZAbove = geo ? res.fillHeight - (5.0/2.2)*d : 0.035;
        const std::string m = validate(rs);
        if (!m.empty())
        {
            throw std::invalid_argument
            (
                "snapshot file '" + file.path() + "': " + m
              + (geo ? " (the paper's analysis region scaled to this cell: "
                       "give --exclude-r / --exclude-z, or excludeR / "
                       "excludeZ in a campaign's [cg])" : "")
            );
        }
    }
    mat.capillaryForceMax = rh::maximumCapillaryForce
    (
        res.surfaceTension, res.contactAngle, 0.5*mat.d
    );
    const std::string mmsg = rh::validate(mat);
    if (!mmsg.empty())
    {
        throw std::runtime_error
        (
            "snapshot file '" + file.path() + "': material: " + mmsg
        );
    }

    std::string how;
    res.wedgeAngle = std::isnan(settings.wedgeAngle)
                   ? findWedgeAngle(file, first, how) : settings.wedgeAngle;

    res.width = std::isnan(settings.width) ? sumR/double(nFree)
                                           : settings.width;
    res.cutoff = std::isnan(settings.cutoff) ? 3*res.width : settings.cutoff;
    res.kernel = settings.kernel;
    const CgKernel kernel(settings.kernel, res.width, res.cutoff);

    // grid range: the free particles of the first snapshot
    double rmin = 1e300, rmax = -1e300, zmin = 1e300, zmax = -1e300;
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
    }
    Grid grid;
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
    grid.rLo = rLo;
    grid.zLo = zLo;
    grid.nr = settings.nr;
    grid.nz = settings.nz;
    grid.dr = (rHi - rLo)/double(grid.nr);
    grid.dz = (zHi - zLo)/double(grid.nz);
    res.nr = grid.nr;
    res.nz = grid.nz;
    for (std::size_t ir = 0; ir < grid.nr; ++ir) res.r.push_back(grid.r(ir));
    for (std::size_t iz = 0; iz < grid.nz; ++iz) res.z.push_back(grid.z(iz));

    const std::size_t cells = grid.nr*grid.nz;
    Sums S(cells);
    const double c = kernel.cutoff();
    const double phiW = res.wedgeAngle;

    // time slices: snapshot k belongs to slice k nSlices / nSnapshots
    const std::size_t nSlices = settings.maxTimeSlices == 0 ? 0
        : std::min(use.size(), settings.maxTimeSlices);
    auto sliceOf = [&](std::size_t k)
    {
        return nSlices == 0 ? 0 : k*nSlices/use.size();
    };
    CgTimeSlices& TS = res.slices;
    TS.nSlices = nSlices;
    TS.cells = cells;
    Sums T(cells);    // the current slice (all snapshots when none kept)
    double tSliceFirst = use.front().time;
    std::size_t inSlice = 0;

    for (std::size_t k = 0; k < use.size(); ++k)
    {
        const Snapshot snap = k == 0 ? first : file.read(use[k]);

        // particles
        for (std::size_t i = 0; i < pt.size(); ++i)
        {
            if (!settings.includeFixed && !pt.isFree(i))
            {
                continue;
            }
            const Basis b = basisAt(snap.position[i]);
            if (!(b.r > 0))
            {
                continue;   // on the axis: no toroidal volume
            }
            const double m = pt.mass[i];
            const double vol = 4.0/3.0*pi*std::pow(pt.radius[i], 3);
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
                    T.n[ci] += psi;
                    T.m[ci] += m*psi;
                    T.dmdr[ci] += m*dpr;
                    T.dmdz[ci] += m*dpz;
                    T.vol[ci] += vol*psi;
                    T.w[ci] += m*w*psi;
                    T.dwdr[ci] += m*w*dpr;
                    T.dwdz[ci] += m*w*dpz;
                    T.j[ci] += (m*psi)*v;
                    T.mvv[ci] += (m*psi)*vv;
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
                            T.contact[iz*grid.nr + ir] += psi*fb;
                        }
                    }
                }
            }
        }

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

    // time averages and the fields
    res.steadyStateMessage = steadyMessage;
    fieldsFromSums(S, double(use.size()), res);
    deriveRheology(res);
    return res;
}


void deriveRheology(CgResult& res)
{
    const CgSettings& s = res.settings;
    const std::size_t cells = res.nr*res.nz;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const rh::MaterialProperties& mat = res.material;

    for (auto* v : {&res.gammaDot, &res.p, &res.tau, &res.mu, &res.I,
                    &res.pStar, &res.pgStar, &res.Bo, &res.etaStar,
                    &res.tauShearPlanes, &res.muShearPlanes})
    {
        v->assign(cells, nan);
    }
    res.included.assign(cells, 0);
    res.bandCentre.assign(cells, 0);
    res.criticalState.assign(cells, 0);
    res.gammaDotMax.assign(res.nz, 0);

    double pw = 0, w = 0;
    for (std::size_t iz = 0; iz < res.nz; ++iz)
    {
        for (std::size_t ir = 0; ir < res.nr; ++ir)
        {
            const std::size_t ci = res.index(iz, ir);
            const double r = res.r[ir];
            const Eigen::Matrix3d sig =
                0.5*(res.stress[ci] + res.stress[ci].transpose());
            const double p = sig.trace()/3;
            if (res.solidFraction[ci] >= s.bedSolidFraction)
            {
                pw += p*r;
                w += r;
            }
            if (res.solidFraction[ci] < s.emptySolidFraction)
            {
                continue;
            }
            const double tau = deviatoricShearStress(sig);
            const double tauSp = shearPlaneStress(sig);
            const double tauMu =
                s.shearStress == ShearStress::shearPlanes ? tauSp : tau;
            const double gd = 0.5*r*std::hypot(res.dOmegaDr[ci],
                                               res.dOmegaDz[ci]);
            const rh::ShearRate rate = rh::ShearRate::fromPaperDefinition(gd);
            res.gammaDot[ci] = gd;
            res.p[ci] = p;
            res.tau[ci] = tau;
            res.tauShearPlanes[ci] = tauSp;
            if (p > 0)
            {
                res.mu[ci] = tauMu/p;
                res.muShearPlanes[ci] = tauSp/p;
                res.I[ci] = rh::inertialNumber(rate, p, mat);
                res.pStar[ci] = rh::pressureStiffness(p, mat);
                res.pgStar[ci] = rh::pressureGravity(p, mat);
                res.Bo[ci] = rh::bondNumber(p, mat);
                if (gd > 0)
                {
                    res.etaStar[ci] = rh::dimensionlessViscosity
                    (
                        rh::apparentViscosity(tauMu, rate), mat
                    );
                }
            }
            const double z = res.z[iz];
            const bool inside = r >= s.excludeRBelow && r <= s.excludeRAbove
                             && z >= s.excludeZBelow && z <= s.excludeZAbove;
            if (inside && p > 0 && gd > 0)
            {
                res.included[ci] = 1;
                res.gammaDotMax[iz] = std::max(res.gammaDotMax[iz], gd);
            }
        }
    }
    res.pMean = w > 0 ? pw/w : 0;
    res.globalBondNumber = res.pMean > 0 ? rh::bondNumber(res.pMean, mat) : 0;

    res.nCentre = res.nCritical = res.nIncluded = 0;
    for (std::size_t iz = 0; iz < res.nz; ++iz)
    {
        for (std::size_t ir = 0; ir < res.nr; ++ir)
        {
            const std::size_t ci = res.index(iz, ir);
            if (!res.included[ci])
            {
                continue;
            }
            ++res.nIncluded;
            const double gd = res.gammaDot[ci];
            if (gd > s.criticalFraction*res.gammaDotMax[iz])
            {
                res.criticalState[ci] = 1;
                ++res.nCritical;
            }
            if (gd > s.centreFraction*res.gammaDotMax[iz])
            {
                res.bandCentre[ci] = 1;
                ++res.nCentre;
            }
        }
    }
}


CgResult resampleInTime(const CgResult& res, const std::vector<double>& weight)
{
    const CgTimeSlices& TS = res.slices;
    if (TS.empty())
    {
        throw std::invalid_argument
        (
            "coarse-grained run '" + res.source + "' has no time slices "
            "(coarse-grained with maxTimeSlices = 0, or by an older demCore "
            "cg): rerun demCore cg to resample it"
        );
    }
    if (weight.size() != TS.nSlices)
    {
        throw std::invalid_argument
        (
            "resampleInTime: " + std::to_string(weight.size())
          + " weights for " + std::to_string(TS.nSlices) + " slices"
        );
    }
    Sums S(TS.cells);
    double nSnap = 0;
    const std::size_t stride = CgTimeSlices::nComponents*TS.cells;
    for (std::size_t q = 0; q < TS.nSlices; ++q)
    {
        if (weight[q] < 0 || !std::isfinite(weight[q]))
        {
            throw std::invalid_argument("resampleInTime: weight of slice "
                + std::to_string(q) + " is not finite and >= 0");
        }
        if (weight[q] == 0) continue;
        S.addPacked(TS.sums.data() + q*stride, weight[q]);
        nSnap += weight[q]*TS.nSnapshots[q];
    }
    if (!(nSnap > 0))
    {
        throw std::invalid_argument("resampleInTime: all weights are zero");
    }
    CgResult out;
    // everything but the slices and the fields
    out.r = res.r; out.z = res.z; out.nr = res.nr; out.nz = res.nz;
    out.source = res.source; out.creatorVersion = res.creatorVersion;
    out.nSnapshots = static_cast<std::size_t>(std::lround(nSnap));
    out.tFirst = res.tFirst; out.tLast = res.tLast;
    out.kernel = res.kernel; out.width = res.width; out.cutoff = res.cutoff;
    out.wedgeAngle = res.wedgeAngle; out.material = res.material;
    out.surfaceTension = res.surfaceTension;
    out.contactAngle = res.contactAngle; out.rotationRate = res.rotationRate;
    out.fillHeight = res.fillHeight; out.includeFixed = res.includeFixed;
    out.settings = res.settings;
    fieldsFromSums(S, nSnap, out);
    deriveRheology(out);
    return out;
}


CgDecorrelation decorrelationTime(const CgResult& res)
{
    CgDecorrelation d;
    const CgTimeSlices& TS = res.slices;
    const std::size_t T = TS.nSlices;
    if (T < 4 || res.criticalState.size() != TS.cells)
    {
        return d;
    }
    d.sliceDuration = (TS.tLast.back() + TS.tFirst.back()
                     - TS.tLast.front() - TS.tFirst.front())/(2.0*(T - 1));
    std::vector<std::size_t> cellsUsed;
    for (std::size_t c = 0; c < TS.cells; ++c)
    {
        if (res.criticalState[c]) cellsUsed.push_back(c);
    }
    // the slices' own fields at those cells
    std::vector<std::vector<double>> mu(cellsUsed.size()),
                                     gd(cellsUsed.size());
    std::vector<double> w(T, 0.0);
    for (std::size_t q = 0; q < T; ++q)
    {
        w.assign(T, 0.0);
        w[q] = 1;
        const CgResult one = resampleInTime(res, w);
        for (std::size_t k = 0; k < cellsUsed.size(); ++k)
        {
            mu[k].push_back(one.mu[cellsUsed[k]]);
            gd[k].push_back(one.gammaDot[cellsUsed[k]]);
        }
    }
    auto finiteSeries = [](std::vector<std::vector<double>>& all)
    {
        std::vector<std::vector<double>> keep;
        for (std::vector<double>& x : all)
        {
            bool ok = true;
            for (double v : x) ok = ok && std::isfinite(v);
            if (ok) keep.push_back(std::move(x));
        }
        return keep;
    };
    std::size_t window = 0;
    const std::vector<std::vector<double>> muOk = finiteSeries(mu);
    const std::vector<std::vector<double>> gdOk = finiteSeries(gd);
    d.tauMu = integratedAutocorrelationTime(muOk, &window);
    d.window = window;
    d.tauGammaDot = integratedAutocorrelationTime(gdOk, &window);
    d.window = std::max(d.window, window);
    d.cells = std::min(muOk.size(), gdOk.size());
    return d;
}


ShearStressComparison compareShearStresses(const CgResult& res)
{
    ShearStressComparison out;
    struct Acc
    {
        std::size_t n = 0;
        double d = 0, dd = 0, dev = 0, sp = 0;
    } centre, outside;
    const std::size_t cells = res.nr*res.nz;
    for (std::size_t ci = 0; ci < cells; ++ci)
    {
        if (!res.included[ci] || !(res.p[ci] > 0))
        {
            continue;
        }
        const double muDev = res.tau[ci]/res.p[ci];
        const double muSp = res.muShearPlanes[ci];
        Acc& a = res.bandCentre[ci] ? centre : outside;
        ++a.n;
        a.d += muDev - muSp;
        a.dd += (muDev - muSp)*(muDev - muSp);
        a.dev += muDev;
        a.sp += muSp;
    }
    auto finish = [](const Acc& a)
    {
        MuDifference m;
        m.n = a.n;
        if (a.n > 0)
        {
            const double n = double(a.n);
            m.mean = a.d/n;
            m.spread = std::sqrt(std::max(0.0, a.dd/n - m.mean*m.mean));
            m.meanDeviatoric = a.dev/n;
            m.meanShearPlanes = a.sp/n;
        }
        return m;
    };
    out.centre = finish(centre);
    out.outside = finish(outside);
    return out;
}


std::string describeShearStresses(const CgResult& res)
{
    const ShearStressComparison c = compareShearStresses(res);
    std::ostringstream os;
    os.precision(3);
    os << "mu uses the " << shearStressName(res.settings.shearStress)
       << " shear stress; mu(deviatoric) - mu(shear planes):";
    auto part = [&os](const char* name, const MuDifference& m)
    {
        os << " " << name << " ";
        if (m.n == 0)
        {
            os << "no cells";
            return;
        }
        os << m.mean << " +- " << m.spread << " (mean " << m.meanDeviatoric
           << " vs " << m.meanShearPlanes << ", " << m.n << " cells)";
    };
    part("band centre", c.centre);
    os << ";";
    part("outside it", c.outside);
    return os.str();
}

} // namespace calibration
} // namespace demcore
