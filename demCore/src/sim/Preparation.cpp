#include "demcore/sim/Preparation.hpp"
#include "demcore/core/Error.hpp"
#include "demcore/geometry/CollapseSlab.hpp"
#include "demcore/geometry/RoughBed.hpp"
#include "demcore/io/Hdf5.hpp"
#include "demcore/sim/Setup.hpp"
#include <chrono>
#include <cmath>
#include <random>
#include <sstream>

namespace demcore
{

namespace
{
double meanCubedDiameter(const Parameters& p)
{
    const double a = p.minDiameter(), b = p.maxDiameter();
    return (b*b*b*b - a*a*a*a)/(4.0*(b - a));
}

// The cells of the numbering of a packing (ParticleSet::sortInLayers):
// half the largest diameter (measured: ranges of the 2-thread bench bed in
// such layers ran 4-5 % faster than in the order the settling left)
double layerHeight(const Parameters& p) { return 0.5*p.maxDiameter(); }

double topOfPacking(const ParticleSet& s)
{
    double h = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) h = std::max(h, s.x[i].z + s.radius[i]);
    return h;
}

// Settle until E_kin < ratio N m g d or the time limit; returns settled time
double settle(System& sys, const Parameters& p, bool& settled, const LogFunction& log)
{
    const double mMean = p.density*M_PI/6.0*meanCubedDiameter(p);
    const double t0 = sys.time();
    settled = false;
    sys.initialise();
    const double nFree = double(sys.particles().countKind(Free));
    const double threshold = p.settleEnergyRatio*nFree*mMean*p.gravity*p.meanDiameter;
    auto lastLog = std::chrono::steady_clock::now();
    while (sys.time() - t0 < p.settleMaxTime)
    {
        for (int k = 0; k < 200; ++k) sys.step();
        const double e = sys.kineticEnergy();
        if (sys.time() - t0 > 0.02 && e < threshold) { settled = true; break; }
        const auto now = std::chrono::steady_clock::now();
        if (std::chrono::duration<double>(now - lastLog).count() > p.logInterval)
        {
            lastLog = now;
            std::ostringstream os;
            os << "settling: t = " << sys.time() - t0 << " s, E_kin/threshold = " << e/threshold
               << ", contacts " << sys.contacts();
            log(os.str());
        }
    }
    // the state the settling ends in: with liquid bridges (adhesion =
    // "willett") the bridges that act now, touching or within the rupture
    // distance; the run starts from positions only, so there a bridge forms
    // again only where the particles touch (contact.adhesion's hysteresis)
    std::ostringstream os;
    os << "settling ended: t = " << sys.time() - t0 << " s, E_kin/threshold = " << sys.kineticEnergy()/threshold
       << ", contacts " << sys.contacts() << ", liquid bridges " << sys.bridges();
    log(os.str());
    return sys.time() - t0;
}
} // namespace

ParticleSet insertParticles(const Parameters& p)
{
    const auto domain = makeDomain(p, true);
    const double dmax = p.maxDiameter(), dmin = p.minDiameter();
    std::size_t n = std::size_t(p.count);
    if (n == 0)
    {
        const double vMean = M_PI/6.0*meanCubedDiameter(p);
        n = std::size_t(std::ceil(1.05*p.packingFraction*domain->volume(p.fillHeight)/vMean));
    }
    std::mt19937_64 rng(std::uint64_t(p.seed));
    std::uniform_real_distribution<double> u(0.0, 1.0);
    ParticleSet s;
    const double a = 1.05*dmax;
    Vec3 lo, hi;
    domain->bounds(p.fillHeight, lo, hi);
    const bool box = p.geometry == "periodicBox" || p.geometry == "chute";
    // the collapse's rough bed: fixed spheres on the floor, the column's
    // lattice above them (the silo's: the same bed less the spheres over
    // its slot, SlotSilo::roughFloor overrides CollapseSlab's)
    double zStart = 0.5*a;
    if ((p.geometry == "collapse" || p.geometry == "silo") && p.walls == "rough")
    {
        const auto& slab = dynamic_cast<const CollapseSlab&>(*domain);
        for (const auto& b : slab.roughFloor(dmin, dmax, 0.5, rng()))
            s.add(b.x, b.radius, p.density, FixedAtRest);
        zStart += dmax;
    }
    if (p.geometry == "chute" && p.walls == "rough") // the same bed, periodic in x too
    {
        for (const auto& b : roughBed(p.boxLengthX, p.boxLengthY, true, dmin, dmax, 0.5, rng()))
            s.add(b.x, b.radius, p.density, FixedAtRest);
        zStart += dmax;
    }
    // lattice counts; in a periodic box the spacing fills the length exactly
    const long nx = box ? long(std::floor((hi.x - lo.x)/a)) : long((hi.x - lo.x)/a) + 1;
    const long ny = box ? long(std::floor((hi.y - lo.y)/a)) : long((hi.y - lo.y)/a) + 1;
    const double ax = box ? (hi.x - lo.x)/double(nx) : a, ay = box ? (hi.y - lo.y)/double(ny) : a;
    const bool periodicZ = box && !p.boxBottomWall;
    const double zTop = periodicZ ? p.fillHeight : 1e300;
    std::size_t layer = 0;
    const std::size_t nBed = s.size();
    for (double z = zStart; s.size() < n + nBed; z += a, ++layer)
    {
        if (z > zTop - 0.5*a)
            throw SetupError("preparation: " + std::to_string(n) + " particles do not fit into the periodic box");
        if (layer > 100000) throw SetupError("preparation: cannot place the particles (domain too small?)");
        for (long iy = 0; iy < ny && s.size() < n + nBed; ++iy)
            for (long ix = 0; ix < nx && s.size() < n + nBed; ++ix)
            {
                const Vec3 x{lo.x + (ix + 0.5)*ax, lo.y + (iy + 0.5)*ay, z};
                if (!box && !domain->insideWithMargin(x, 0.5*a)) continue;
                const double d = dmin + (dmax - dmin)*u(rng);
                s.add(x, 0.5*d, p.density);
                s.v.back() = {0.02*(u(rng) - 0.5), 0.02*(u(rng) - 0.5), -0.02*u(rng)};
            }
    }
    return s;
}

ParticleSet preparePacking(const Parameters& p, PreparationReport& r, const LogFunction& log)
{
    const auto start = std::chrono::steady_clock::now();
    ParticleSet s = insertParticles(p);
    r.inserted = s.size();
    {
        std::ostringstream os;
        os << "preparation: inserted " << s.size() << " particles; settling (gamma = "
           << p.settleDissipation << " kg/s, criterion E_kin < " << p.settleEnergyRatio << " N m g d)";
        log(os.str());
    }
    bool ok1 = true, ok2 = true;
    {
        System sys = makeSystem(std::move(s), p, true);
        r.settleTime = settle(sys, p, ok1, log);
        s = sys.particles();
    }
    if (p.count == 0 && !(p.geometry == "periodicBox" && !p.boxBottomWall))
    {
        std::vector<bool> keep(s.size());
        std::size_t removed = 0;
        for (std::size_t i = 0; i < s.size(); ++i)
        {
            keep[i] = s.x[i].z + s.radius[i] <= p.fillHeight;
            removed += !keep[i];
        }
        const double top = topOfPacking(s);
        if (top < p.fillHeight)
        {
            std::ostringstream os;
            os << "preparation: warning: the packing reaches only " << top << " m < fill height "
               << p.fillHeight << " m; raise preparation.packingFraction (now " << p.packingFraction << ")";
            log(os.str());
        }
        if (removed > 0)
        {
            s.keepOnly(keep);
            for (auto& v : s.v) v = {};
            for (auto& w : s.w) w = {};
            std::ostringstream os;
            os << "preparation: removed " << removed << " particles above the fill height; settling again";
            log(os.str());
            System sys = makeSystem(std::move(s), p, true);
            r.settleTime += settle(sys, p, ok2, log);
            s = sys.particles();
        }
    }
    r.settled = ok1 && ok2;
    if (!r.settled) log("preparation: warning: preparation.settleMaxTime reached before the kinetic energy criterion");
    for (auto& v : s.v) v = {};
    for (auto& w : s.w) w = {};
    for (auto& f : s.f) f = {};
    for (auto& t : s.t) t = {};
    if (p.geometry == "splitBottom" && p.walls == "rough")
    {
        const double t = p.wallLayerThickness*p.meanDiameter;
        for (std::size_t i = 0; i < s.size(); ++i)
        {
            const double rr = std::hypot(s.x[i].x, s.x[i].y);
            const bool layer = rr < p.innerRadius + t || rr > p.outerRadius - t || s.x[i].z < t;
            if (!layer) continue;
            s.setKind(i, rr > p.splitRadius ? FixedMoving : FixedAtRest);
        }
    }
    s.sortInLayers(layerHeight(p));
    r.kept = s.size();
    r.fixedAtRest = s.countKind(FixedAtRest);
    r.fixedMoving = s.countKind(FixedMoving);
    r.height = topOfPacking(s);
    r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::ostringstream os;
    os << "preparation: " << r.kept << " particles (" << r.fixedAtRest << " fixed at rest, "
       << r.fixedMoving << " fixed moving), height " << r.height << " m, settled in "
       << r.settleTime << " s simulated, " << r.wallSeconds << " s wall";
    log(os.str());
    return s;
}

std::string packingIdentity(const Parameters& p)
{
    std::ostringstream os;
    for (const auto& k : configKeys())
    {
        const std::string sec = k.section, key = k.key;
        const bool use = (sec == "geometry" && key != "rotationRate") || sec == "particles"
                      || sec == "physics" || (sec == "preparation" && key != "packing")
                      || (sec == "run" && key == "seed");
        if (use) os << sec << "." << key << " = " << valueText(p, k) << "\n";
    }
    return os.str();
}

void savePacking(const std::string& path, const ParticleSet& s, const Parameters& p)
{
    {
        h5::Handle f = h5::createMemoryFile(path + " (in memory)");
        h5::attribute(f, "layout", std::string("demCore-packing"));
        h5::attribute(f, "layoutVersion", std::int64_t(1));
        h5::attribute(f, "identity", packingIdentity(p));
        h5::write(f, "position", s.x);
        h5::write(f, "radius", s.radius);
        h5::write(f, "kind", s.kind);
        h5::saveAtomically(f, path);
    }
}

ParticleSet loadPacking(const std::string& path, const Parameters& p)
{
    h5::Handle f = h5::openFile(path, false);
    const std::string id = h5::readString(f, "identity"), want = packingIdentity(p);
    if (id != want)
    {
        // name the first key that differs
        std::istringstream a(id), b(want);
        std::string la, lb;
        while (std::getline(a, la) && std::getline(b, lb))
            if (la != lb) break;
        throw ConfigError(p.sourceFile, "preparation.packing", "\"" + path + "\"",
                          "the packing was made with '" + la + "', this configuration has '" + lb + "'");
    }
    std::vector<Vec3> x;
    std::vector<double> r;
    std::vector<std::int8_t> kind;
    h5::read(f, "position", x);
    h5::read(f, "radius", r);
    h5::read(f, "kind", kind);
    // a damaged file: every particle needs a finite position, a positive
    // radius and a known kind (a nan would reach the cell grid)
    if (r.size() != x.size() || kind.size() != x.size())
        throw IoError(path + ": the packing's position, radius and kind arrays differ in length (a damaged file?)");
    for (std::size_t i = 0; i < x.size(); ++i)
        if (!std::isfinite(x[i].x) || !std::isfinite(x[i].y) || !std::isfinite(x[i].z)
            || !(r[i] > 0.0) || !std::isfinite(r[i]) || kind[i] < 0 || kind[i] > 2)
        {
            std::ostringstream os;
            os << path << ": particle " << i << " has position (" << x[i].x << ", " << x[i].y << ", " << x[i].z
               << "), radius " << r[i] << ", kind " << int(kind[i])
               << ": a packing needs finite positions, radii > 0 and kinds 0..2 (a damaged file?)";
            throw IoError(os.str());
        }
    ParticleSet s;
    for (std::size_t i = 0; i < x.size(); ++i) s.add(x[i], r[i], p.density, ParticleKind(kind[i]));
    s.sortInLayers(layerHeight(p)); // (no change for a packing made by this version: made so)
    return s;
}

} // namespace demcore
