#include "demcore/io/Config.hpp"
#include "demcore/core/Error.hpp"
#include <toml.hpp>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace demcore
{

namespace
{
constexpr double inf = std::numeric_limits<double>::infinity();
using P = Parameters;

std::string number(double v)
{
    // the shortest of 15..17 digits that reads back as the same double
    std::string s;
    for (int digits = 15; digits <= 17; ++digits)
    {
        std::ostringstream os;
        os.precision(digits);
        os << v;
        s = os.str();
        if (std::stod(s) == v) break;
    }
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
    return s;
}

std::string rangeText(const ConfigKey& k)
{
    if (std::holds_alternative<std::string P::*>(k.member))
        return *k.choices ? std::string("one of ") + k.choices : std::string("any text");
    if (std::holds_alternative<bool P::*>(k.member)) return "true or false";
    std::ostringstream os;
    os << (k.minOpen ? "(" : "[") << k.min << ", " << k.max << (k.maxOpen ? ")" : "]");
    if (*k.unit) os << " " << k.unit;
    return os.str();
}

bool inRange(const ConfigKey& k, double v)
{
    if (!(k.minOpen ? v > k.min : v >= k.min)) return false;
    if (!(k.maxOpen ? v < k.max : v <= k.max)) return false;
    return true;
}
} // namespace

const std::vector<ConfigKey>& configKeys()
{
    static const std::vector<ConfigKey> keys = {
        {"run", "duration", &P::duration, 0, 1e7, true, false, "", "s", "simulated time of the sheared run (after preparation)"},
        {"run", "snapshotInterval", &P::snapshotInterval, 0, inf, true, true, "", "s", "time between HDF5 snapshots"},
        {"run", "snapshotStart", &P::snapshotStart, 0, inf, false, true, "", "s", "first snapshot time (output window start)"},
        {"run", "checkpointInterval", &P::checkpointInterval, 0, inf, true, true, "", "s", "simulated time between checkpoints"},
        {"run", "timeStepFraction", &P::timeStepFraction, 0, 0.1, true, false, "", "", "time step as a fraction of the lightest pair's contact duration (paper: 1/50)"},
        {"run", "timeStep", &P::timeStep, 0, inf, false, true, "", "s", "explicit time step; 0: automatic (timeStepFraction); rejected above min(t_c, t_t)/10"},
        {"run", "skin", &P::skin, 0, 2, true, false, "", "mean diameters", "Verlet list skin"},
        {"run", "threads", &P::threads, 1, 256, false, false, "", "", "OpenMP threads"},
        {"run", "seed", &P::seed, 0, 4.6e18, false, false, "", "", "random seed of the preparation (diameters, insertion)"},
        {"run", "logInterval", &P::logInterval, 0, inf, true, true, "", "wall s", "time between log lines when not on a terminal"},
        {"run", "vtkInterval", &P::vtkInterval, 0, inf, false, true, "", "s", "time between VTK files for ParaView; 0: none"},
        {"geometry", "type", &P::geometry, 0, 0, false, false, "splitBottom|periodicBox|collapse|silo|chute", "", "the split-bottom ring shear cell (wedge), a periodic box, the column-collapse slab, the slot silo, or the inclined chute (a box periodic in x and y on a rough bed, gravity tilted)"},
        {"geometry", "innerRadius", &P::innerRadius, 0, inf, false, true, "", "m", "R_i, fixed inner cylinder"},
        {"geometry", "outerRadius", &P::outerRadius, 0, inf, true, true, "", "m", "R_o, rotating outer cylinder"},
        {"geometry", "splitRadius", &P::splitRadius, 0, inf, true, true, "", "m", "R_s, the bottom rotates where r > R_s"},
        {"geometry", "wedgeAngle", &P::wedgeAngle, 0, 360, true, false, "", "deg", "simulated wedge (rotational periodicity); must divide 360"},
        {"geometry", "rotationRate", &P::rotationRate, -100, 100, false, false, "", "rev/s", "Omega of the outer cylinder and outer bottom ring"},
        {"geometry", "fillHeight", &P::fillHeight, 0, inf, true, true, "", "m", "height of the settled packing above z = 0 (wall layer included; collapse: the column H0, silo: the fill, bed included)"},
        {"geometry", "walls", &P::walls, 0, 0, false, false, "rough|smooth", "", "rough: layers of fixed particles from the settled packing (collapse, silo, chute: a bed of fixed particles on the floor, the silo's not over the slot); smooth: geometric walls with wallFriction"},
        {"geometry", "wallLayerThickness", &P::wallLayerThickness, 0.5, 5, false, false, "", "mean diameters", "particles whose centre is this close to a backing wall are fixed (rough walls)"},
        {"geometry", "wallFriction", &P::wallFriction, 0, 10, false, false, "", "", "sliding friction of the smooth (backing) walls"},
        {"geometry", "boxLengthX", &P::boxLengthX, 0, inf, true, true, "", "m", "periodic box, chute: length (period) in x"},
        {"geometry", "boxLengthY", &P::boxLengthY, 0, inf, true, true, "", "m", "periodic box, chute: length (period) in y"},
        {"geometry", "boxBottomWall", &P::boxBottomWall, 0, 0, false, false, "", "", "periodic box: flat wall at z = 0 (else periodic in z, height fillHeight)"},
        {"geometry", "columnLength", &P::columnLength, 0, inf, true, true, "", "m", "collapse: L0, the column's length behind the gate (x = L0, removed at t = 0)"},
        {"geometry", "slabLength", &P::slabLength, 0, inf, true, true, "", "m", "collapse: length of the slab (end wall at x = slabLength)"},
        {"geometry", "slabDepth", &P::slabDepth, 0, inf, true, true, "", "m", "collapse, silo: depth of the slab, periodic in y"},
        {"geometry", "siloWidth", &P::siloWidth, 0, inf, true, true, "", "m", "silo: W_s, the side walls at x = 0 and x = siloWidth"},
        {"geometry", "outletWidth", &P::outletWidth, 0, inf, true, true, "", "m", "silo: D, the width of the slot in the floor z = 0, centred at x = siloWidth/2 (closed while filling, open from t = 0)"},
        {"geometry", "removalDepth", &P::removalDepth, 0.5, 100, false, false, "", "mean diameters", "silo: a discharged particle this far below the floor is parked far below (frozen)"},
        {"geometry", "inclination", &P::inclination, 0, 45, false, true, "", "deg", "chute: theta, the bed's angle to the horizontal; the run's gravity is g (sin theta, 0, -cos theta), the flow goes to +x (the packing settles under vertical gravity)"},
        {"particles", "meanDiameter", &P::meanDiameter, 0, 1, true, true, "", "m", "mean of the uniform diameter distribution"},
        {"particles", "diameterRatio", &P::diameterRatio, 0, 1, true, false, "", "", "d_min/d_max"},
        {"particles", "density", &P::density, 0, inf, true, true, "", "kg/m^3", "particle density"},
        {"particles", "count", &P::count, 0, 1e9, false, false, "", "", "number of particles; 0: from fillHeight"},
        {"physics", "gravity", &P::gravity, 0, 1000, false, false, "", "m/s^2", "gravity along -z"},
        {"contact", "normalStiffness", &P::normalStiffness, 0, inf, true, true, "", "N/m", "k"},
        {"contact", "normalDissipation", &P::normalDissipation, 0, inf, false, true, "", "kg/s", "gamma_o"},
        {"contact", "friction", &P::friction, 0, 10, false, false, "", "", "mu_p, sliding friction (0: no tangential part)"},
        {"contact", "tangentialStiffness", &P::tangentialStiffness, 0, inf, false, true, "", "N/m", "k_t (paper silent; seed MercuryDPM drivers: = k)"},
        {"contact", "tangentialDissipation", &P::tangentialDissipation, 0, inf, false, true, "", "kg/s", "gamma_t (paper silent; = gamma_o)"},
        {"contact", "rollingFriction", &P::rollingFriction, 0, 10, false, false, "", "", "mu_r; 0: no rolling resistance"},
        {"contact", "rollingStiffness", &P::rollingStiffness, 0, inf, false, true, "", "N/m", "k_r"},
        {"contact", "rollingDissipation", &P::rollingDissipation, 0, inf, false, true, "", "kg/s", "gamma_r"},
        {"contact", "torsionFriction", &P::torsionFriction, 0, 10, false, false, "", "", "mu_o; 0: no torsion resistance"},
        {"contact", "torsionStiffness", &P::torsionStiffness, 0, inf, false, true, "", "N/m", "k_o"},
        {"contact", "torsionDissipation", &P::torsionDissipation, 0, inf, false, true, "", "kg/s", "gamma_o of torsion"},
        {"contact", "adhesion", &P::adhesion, 0, 0, false, false, "none|willett", "", "adhesive part: none, or the Willett liquid bridge"},
        {"liquidBridge", "surfaceTension", &P::surfaceTension, 0, 10, false, false, "", "N/m", "sigma (paper: 0 to 0.5)"},
        {"liquidBridge", "contactAngle", &P::contactAngle, 0, 90, false, true, "", "deg", "theta"},
        {"liquidBridge", "volume", &P::bridgeVolume, 0, 1e-6, true, false, "", "m^3", "V_b, liquid per bridge (paper: 75 nl)"},
        {"preparation", "packing", &P::packing, 0, 0, false, false, "", "", "saved packing (HDF5) to reuse instead of filling and settling; relative to the config file"},
        {"preparation", "packingFraction", &P::packingFraction, 0.3, 0.74, false, false, "", "", "estimate used to insert enough particles (the excess above fillHeight is removed)"},
        {"preparation", "settleEnergyRatio", &P::settleEnergyRatio, 0, 1, true, false, "", "", "settled when E_kin < ratio * N m g d (mean m, d)"},
        {"preparation", "settleMaxTime", &P::settleMaxTime, 0, 1e4, true, false, "", "s", "longest settling time of each settling stage"},
        {"preparation", "settleDissipation", &P::settleDissipation, 0, inf, false, true, "", "kg/s", "normal dissipation while settling (faster rest)"},
    };
    return keys;
}

std::string valueText(const Parameters& p, const ConfigKey& k)
{
    return std::visit([&](auto m) -> std::string {
        using T = std::decay_t<decltype(p.*m)>;
        if constexpr (std::is_same_v<T, double>) return number(p.*m);
        else if constexpr (std::is_same_v<T, std::int64_t>) return std::to_string(p.*m);
        else if constexpr (std::is_same_v<T, bool>) return p.*m ? "true" : "false";
        else return toml::format(toml::value(p.*m));
    }, k.member);
}

Parameters parseConfig(const std::string& text, const std::string& name)
{
    Parameters p;
    p.sourceFile = name;
    toml::value data;
    try
    {
        std::istringstream is(text);
        data = toml::parse(is, name);
    }
    catch (const std::exception& e)
    {
        throw ConfigError(name, "(file)", "(unreadable TOML)", e.what());
    }
    if (!data.is_table()) throw ConfigError(name, "(file)", "(not a table)", "a TOML file of tables");
    const auto& keys = configKeys();
    for (const auto& [section, table] : data.as_table())
    {
        bool knownSection = false;
        std::string sections;
        for (const auto& k : keys)
        {
            if (section == k.section) knownSection = true;
            if (sections.find(k.section) == std::string::npos) sections += std::string(sections.empty() ? "" : ", ") + k.section;
        }
        if (!knownSection) throw ConfigError(name, section, "(section)", "unknown section; allowed: " + sections);
        if (!table.is_table()) throw ConfigError(name, section, toml::format(table), "must be a table [" + section + "]");
        for (const auto& [key, value] : table.as_table())
        {
            const ConfigKey* spec = nullptr;
            std::string allowedKeys;
            for (const auto& k : keys)
                if (section == k.section)
                {
                    if (key == k.key) spec = &k;
                    allowedKeys += std::string(allowedKeys.empty() ? "" : ", ") + k.key;
                }
            const std::string full = section + "." + key;
            if (!spec) throw ConfigError(name, full, toml::format(value), "unknown key; allowed in [" + section + "]: " + allowedKeys);
            const std::string shown = toml::format(value);
            std::visit([&](auto m) {
                using T = std::decay_t<decltype(p.*m)>;
                if constexpr (std::is_same_v<T, double>)
                {
                    double v;
                    if (value.is_floating()) v = value.as_floating();
                    else if (value.is_integer()) v = double(value.as_integer());
                    else throw ConfigError(name, full, shown, "must be a number in " + rangeText(*spec));
                    if (!std::isfinite(v) || !inRange(*spec, v)) throw ConfigError(name, full, shown, "must be in " + rangeText(*spec));
                    p.*m = v;
                }
                else if constexpr (std::is_same_v<T, std::int64_t>)
                {
                    if (!value.is_integer()) throw ConfigError(name, full, shown, "must be an integer in " + rangeText(*spec));
                    const auto v = value.as_integer();
                    if (!inRange(*spec, double(v))) throw ConfigError(name, full, shown, "must be in " + rangeText(*spec));
                    p.*m = v;
                }
                else if constexpr (std::is_same_v<T, bool>)
                {
                    if (!value.is_boolean()) throw ConfigError(name, full, shown, "must be true or false");
                    p.*m = value.as_boolean();
                }
                else
                {
                    if (!value.is_string()) throw ConfigError(name, full, shown, "must be a string, " + rangeText(*spec));
                    const std::string v = value.as_string();
                    if (*spec->choices)
                    {
                        bool ok = false;
                        std::stringstream ss(spec->choices);
                        std::string c;
                        while (std::getline(ss, c, '|')) ok = ok || c == v;
                        if (!ok) throw ConfigError(name, full, shown, rangeText(*spec));
                    }
                    p.*m = v;
                }
            }, spec->member);
        }
    }
    validate(p);
    return p;
}

Parameters loadConfig(const std::string& path)
{
    if (path.empty()) { Parameters p; validate(p); return p; }
    std::ifstream in(path);
    if (!in) throw ConfigError(path, "(file)", "(missing)", "the configuration file must exist and be readable");
    std::stringstream ss;
    ss << in.rdbuf();
    return parseConfig(ss.str(), path);
}

void validate(const Parameters& p)
{
    const std::string& f = p.sourceFile;
    auto fail = [&](const std::string& key, double v, const std::string& allowed)
    {
        throw ConfigError(f, key, number(v), allowed);
    };
    // the collapse slab's and the silo's: the y period and the fill
    auto slabAndFill = [&](const std::string& fill)
    {
        const double dmax = p.maxDiameter();
        if (!(p.slabDepth > 3.0*dmax))
            fail("geometry.slabDepth", p.slabDepth, "must exceed 3 d_max = " + number(3.0*dmax)
                 + " m (the y period must hold two neighbour ranges)");
        if (!(p.fillHeight > 3.0*p.meanDiameter))
            fail("geometry.fillHeight", p.fillHeight, "must exceed 3 mean diameters = "
                 + number(3.0*p.meanDiameter) + " m (the bed and a " + fill + " above it)");
    };
    if (p.geometry == "splitBottom")
    {
        if (!(p.innerRadius < p.splitRadius))
            fail("geometry.innerRadius", p.innerRadius, "must be < geometry.splitRadius = " + number(p.splitRadius));
        if (!(p.splitRadius < p.outerRadius))
            fail("geometry.splitRadius", p.splitRadius, "must be < geometry.outerRadius = " + number(p.outerRadius));
        const double n = 360.0/p.wedgeAngle;
        if (std::fabs(n - std::round(n)) > 1e-9)
            fail("geometry.wedgeAngle", p.wedgeAngle, "must divide 360 degrees (e.g. 5, 10, 15, 30, 45, 90, 360)");
        if (p.wedgeAngle > 180.0 && p.wedgeAngle < 360.0)
            fail("geometry.wedgeAngle", p.wedgeAngle, "must be <= 180 degrees or exactly 360 (full ring)");
        if (p.walls == "rough" && !(p.fillHeight > 3.0*p.wallLayerThickness*p.meanDiameter))
            fail("geometry.fillHeight", p.fillHeight, "must exceed three wall layers, > " + number(3.0*p.wallLayerThickness*p.meanDiameter) + " m");
        if (!(p.outerRadius - p.innerRadius > 4.0*p.maxDiameter()))
            fail("geometry.outerRadius", p.outerRadius, "must exceed geometry.innerRadius by 4 d_max = " + number(4.0*p.maxDiameter()) + " m");
    }
    else if (p.geometry == "collapse")
    {
        const double dmax = p.maxDiameter();
        if (!(p.columnLength > 4.0*dmax))
            fail("geometry.columnLength", p.columnLength, "must exceed 4 d_max = " + number(4.0*dmax) + " m");
        if (!(p.slabLength > p.columnLength + 4.0*dmax))
            fail("geometry.slabLength", p.slabLength, "must exceed geometry.columnLength + 4 d_max = "
                 + number(p.columnLength + 4.0*dmax) + " m (room for the flow)");
        slabAndFill("column");
    }
    else if (p.geometry == "silo")
    {
        // (the slot silo, issue 14: the outlet at least 2 d_max wide, and a
        // floor of at least d_max on each side of it)
        const double dmax = p.maxDiameter();
        if (!(p.siloWidth > 8.0*dmax))
            fail("geometry.siloWidth", p.siloWidth, "must exceed 8 d_max = " + number(8.0*dmax) + " m");
        if (!(p.outletWidth >= 2.0*dmax))
            fail("geometry.outletWidth", p.outletWidth, "must be >= 2 d_max = " + number(2.0*dmax)
                 + " m (a narrower slot passes single grains or none)");
        if (!(p.outletWidth <= p.siloWidth - 2.0*dmax))
            fail("geometry.outletWidth", p.outletWidth, "must be <= geometry.siloWidth - 2 d_max = "
                 + number(p.siloWidth - 2.0*dmax) + " m (a floor of d_max on each side of the slot)");
        slabAndFill("fill");
    }
    else
    {
        if (p.geometry == "chute" && !(p.fillHeight > 3.0*p.meanDiameter))
            fail("geometry.fillHeight", p.fillHeight, "must exceed 3 mean diameters = "
                 + number(3.0*p.meanDiameter) + " m (the bed and a layer flowing on it)");
        if (!(p.boxLengthX > 4.0*p.maxDiameter())) fail("geometry.boxLengthX", p.boxLengthX, "must exceed 4 d_max = " + number(4.0*p.maxDiameter()) + " m");
        if (!(p.boxLengthY > 4.0*p.maxDiameter())) fail("geometry.boxLengthY", p.boxLengthY, "must exceed 4 d_max = " + number(4.0*p.maxDiameter()) + " m");
    }
    if (p.geometry != "chute" && p.inclination != 0.0)
        fail("geometry.inclination", p.inclination, "must be 0 unless geometry.type = \"chute\" (now \""
             + p.geometry + "\": its gravity is vertical)");
    if (p.snapshotStart > p.duration)
        fail("run.snapshotStart", p.snapshotStart, "must be <= run.duration = " + number(p.duration)
             + " s (else the run writes no snapshot)");
    if (p.adhesion == "none" && p.surfaceTension != 0.0)
        fail("liquidBridge.surfaceTension", p.surfaceTension, "must be 0 when contact.adhesion = \"none\" "
             "(the run would be dry); set contact.adhesion = \"willett\" for liquid bridges");
    if (p.adhesion == "willett" && p.surfaceTension == 0.0)
        fail("liquidBridge.surfaceTension", p.surfaceTension, "must be > 0 when contact.adhesion = \"willett\" (else use \"none\")");
    if ((p.rollingFriction > 0.0 || p.torsionFriction > 0.0) && p.friction == 0.0)
        fail("contact.friction", p.friction, "must be > 0 when rolling or torsion resistance is on");
}

std::string toToml(const Parameters& p)
{
    std::ostringstream os;
    os << "# demCore resolved configuration (every key; defaults = the paper's values)\n";
    std::string section;
    for (const auto& k : configKeys())
    {
        if (section != k.section)
        {
            section = k.section;
            os << "\n[" << section << "]\n";
        }
        os << k.key << " = " << valueText(p, k) << "\n";
    }
    return os.str();
}

std::string numberText(double v) { return number(v); }

std::string configReference()
{
    std::ostringstream os;
    const Parameters d;
    os << "| key | default | allowed | meaning |\n|---|---|---|---|\n";
    for (const auto& k : configKeys())
        os << "| `" << k.section << "." << k.key << "` | `" << valueText(d, k) << "` | " << rangeText(k)
           << " | " << k.meaning << " |\n";
    return os.str();
}

} // namespace demcore
