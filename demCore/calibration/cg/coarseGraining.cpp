#include "cg/coarseGraining.hpp"
#include "cg/cgAccumulate.hpp"
#include "cg/cgDerive.hpp"
#include "cg/cgGrid.hpp"
#include "cg/cgWindow.hpp"
#include "cg/timeSeries.hpp"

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


void checkCoarseGrainingApplies(const SnapshotFile& file, double wedgeDeg)
{
    const std::string type = file.stringParameter("geometry.type");
    if (type == "periodicBox" || type == "chute")
    {
        throw std::runtime_error
        (
            "snapshot file '" + file.path() + "': the run is a periodic box "
            "(geometry.type = \"" + type + "\"); cg coarse-grains the "
            "split-bottom cell in (r, z) around its axis, and a box has no "
            "axis (--exclude-r/-z, --wedge-angle do not apply); nothing written"
        );
    }
    double runWedge = 0;
    if (!std::isnan(wedgeDeg)
     && file.parameter({"geometry.wedgeAngle"}, runWedge)
     && std::fabs(runWedge - wedgeDeg) > 1e-9*std::max(1.0, runWedge))
    {
        std::ostringstream os;
        os  << "--wedge-angle " << wedgeDeg << " differs from the run's "
            << "geometry.wedgeAngle = " << runWedge << " deg (in '"
            << file.path() << "'): every density and stress would be "
            << runWedge/wedgeDeg << " times wrong; omit --wedge-angle (it is "
            << "for snapshot files without the parameter); nothing written";
        throw std::runtime_error(os.str());
    }
}


CgResult coarseGrain(const SnapshotFile& file, const CgSettings& settings)
{
    const std::string msg = validate(settings);
    if (!msg.empty())
    {
        throw std::invalid_argument(msg);
    }
    // 1. the window
    const CgWindow win = selectWindow(file, settings);
    const std::vector<SnapshotEntry>& use = win.snapshots;

    const ParticleTable& pt = file.particles();
    const Snapshot first = file.read(use.front());

    // material from the particle table and the parameters
    double sumR = 0, sumM = 0, sumV = 0;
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

    // 2. the grid
    const CgGrid grid = gridOverParticles(file, first, settings);
    res.nr = grid.nr;
    res.nz = grid.nz;
    for (std::size_t ir = 0; ir < grid.nr; ++ir) res.r.push_back(grid.r(ir));
    for (std::size_t iz = 0; iz < grid.nz; ++iz) res.z.push_back(grid.z(iz));

    // 3. the sums over the window's snapshots
    const CgSums S = accumulateWindow(file, use, first, grid, kernel,
                                      res.wedgeAngle, settings, res.slices);

    // 4. time averages, the fields and what derives from them
    res.steadyStateMessage = win.steadyStateMessage;
    fieldsFromSums(S, double(use.size()), res);
    deriveRheology(res);
    return res;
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
    CgSums S(TS.cells);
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
