#include "io/cgOutput.hpp"
#include "demcore/io/Hdf5File.hpp"

#include <filesystem>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <stdexcept>

#ifndef DEMCORE_CALIBRATION_VERSION
#define DEMCORE_CALIBRATION_VERSION "0.1.0"
#endif

namespace demcore
{
namespace calibration
{

const char* calibrationVersion()
{
    return DEMCORE_CALIBRATION_VERSION;
}

namespace
{

const char* const cylNames[3] = {"r", "phi", "z"};

struct ScalarField
{
    const char* group;
    const char* name;
    std::vector<double> CgResult::* member;
};

const ScalarField scalarFields[] =
{
    {"fields", "numberDensity", &CgResult::numberDensity},
    {"fields", "density", &CgResult::density},
    {"fields", "solidFraction", &CgResult::solidFraction},
    {"fields", "angularVelocity", &CgResult::angularVelocity},
    {"fields", "dOmegaDr", &CgResult::dOmegaDr},
    {"fields", "dOmegaDz", &CgResult::dOmegaDz},
    {"derived", "gammaDot", &CgResult::gammaDot},
    {"derived", "p", &CgResult::p},
    {"derived", "tau", &CgResult::tau},
    {"derived", "mu", &CgResult::mu},
    {"derived", "I", &CgResult::I},
    {"derived", "pStar", &CgResult::pStar},
    {"derived", "pgStar", &CgResult::pgStar},
    {"derived", "Bo", &CgResult::Bo},
    {"derived", "etaStar", &CgResult::etaStar},
};

// The shear-plane stress (added after layout version 1's first files: a
// file without it is read with it computed from /fields/stress)
const ScalarField shearPlaneFields[] =
{
    {"derived", "tauShearPlanes", &CgResult::tauShearPlanes},
    {"derived", "muShearPlanes", &CgResult::muShearPlanes},
};

std::string datasetName(const ScalarField& s)
{
    return std::string("/") + s.group + "/" + s.name;
}

struct FlagField
{
    const char* name;
    std::vector<std::int8_t> CgResult::* member;
};

const FlagField flagFields[] =
{
    {"included", &CgResult::included},
    {"bandCentre", &CgResult::bandCentre},
    {"criticalState", &CgResult::criticalState},
};

struct TensorField
{
    const char* name;
    std::vector<Eigen::Matrix3d> CgResult::* member;
};

const TensorField tensorFields[] =
{
    {"stressKinetic", &CgResult::stressKinetic},
    {"stressContact", &CgResult::stressContact},
    {"stress", &CgResult::stress},
};

// scalar attributes of the root: name, member
struct Attr
{
    const char* name;
    double CgResult::* member;
};

const Attr rootAttrs[] =
{
    {"tFirst", &CgResult::tFirst},
    {"tLast", &CgResult::tLast},
    {"kernelWidth", &CgResult::width},
    {"kernelCutoff", &CgResult::cutoff},
    {"wedgeAngle", &CgResult::wedgeAngle},
    {"surfaceTension", &CgResult::surfaceTension},
    {"contactAngle", &CgResult::contactAngle},
    {"rotationRate", &CgResult::rotationRate},
    {"fillHeight", &CgResult::fillHeight},
    {"pMean", &CgResult::pMean},
    {"globalBondNumber", &CgResult::globalBondNumber},
};

struct SettingAttr
{
    const char* name;
    double CgSettings::* member;
};

const SettingAttr settingAttrs[] =
{
    {"excludeRBelow", &CgSettings::excludeRBelow},
    {"excludeRAbove", &CgSettings::excludeRAbove},
    {"excludeZBelow", &CgSettings::excludeZBelow},
    {"excludeZAbove", &CgSettings::excludeZAbove},
    {"centreFraction", &CgSettings::centreFraction},
    {"criticalFraction", &CgSettings::criticalFraction},
    {"bedSolidFraction", &CgSettings::bedSolidFraction},
    {"emptySolidFraction", &CgSettings::emptySolidFraction},
};

} // namespace


void writeCgH5(const CgResult& res, const std::string& path)
{
    H5File f = H5File::create(path);
    f.writeAttribute("/", "layout", std::string("demCore-cg"));
    f.writeAttribute("/", "layoutVersion", std::int64_t(1));
    f.writeAttribute("/", "creator", std::string("demCore cg"));
    f.writeAttribute("/", "creatorVersion",
                     std::string(calibrationVersion()));
    f.writeAttribute("/", "source", res.source);
    f.writeAttribute("/", "sourceCreatorVersion", res.creatorVersion);
    f.writeAttribute("/", "sourceConfig", res.config);
    f.writeAttribute("/", "nSnapshots", std::int64_t(res.nSnapshots));
    f.writeAttribute("/", "kernel", kernelTypeName(res.kernel));
    f.writeAttribute("/", "includeFixed", std::int64_t(res.includeFixed));
    for (const Attr& a : rootAttrs)
    {
        f.writeAttribute("/", a.name, res.*(a.member));
    }
    f.createGroup("/material");
    f.writeAttribute("/material", "d", res.material.d);
    f.writeAttribute("/material", "rho", res.material.rho);
    f.writeAttribute("/material", "k", res.material.k);
    f.writeAttribute("/material", "g", res.material.g);
    f.writeAttribute("/material", "capillaryForceMax",
                     res.material.capillaryForceMax);
    f.createGroup("/analysis");
    for (const SettingAttr& a : settingAttrs)
    {
        f.writeAttribute("/analysis", a.name, res.settings.*(a.member));
    }
    f.writeAttribute("/analysis", "shearStress",
                     shearStressName(res.settings.shearStress));

    const hsize_t nz = res.nz, nr = res.nr;
    f.writeDouble("/grid/r", res.r, {nr});
    f.writeDouble("/grid/z", res.z, {nz});
    for (const ScalarField& s : scalarFields)
    {
        f.writeDouble(datasetName(s), res.*(s.member), {nz, nr});
    }
    for (const ScalarField& s : shearPlaneFields)
    {
        f.writeDouble(datasetName(s), res.*(s.member), {nz, nr});
    }
    std::vector<double> u(3*res.velocity.size());
    for (std::size_t i = 0; i < res.velocity.size(); ++i)
    {
        for (int a = 0; a < 3; ++a)
        {
            u[3*i + a] = res.velocity[i](a);
        }
    }
    f.writeDouble("/fields/velocity", u, {nz, nr, 3});
    for (const TensorField& t : tensorFields)
    {
        const std::vector<Eigen::Matrix3d>& v = res.*(t.member);
        std::vector<double> flat(9*v.size());
        for (std::size_t i = 0; i < v.size(); ++i)
        {
            for (int a = 0; a < 3; ++a)
            {
                for (int b = 0; b < 3; ++b)
                {
                    flat[9*i + 3*a + b] = v[i](a, b);
                }
            }
        }
        f.writeDouble(std::string("/fields/") + t.name, flat, {nz, nr, 3, 3});
    }
    for (const FlagField& fl : flagFields)
    {
        f.writeInt8(std::string("/derived/") + fl.name, res.*(fl.member),
                    {nz, nr});
    }
    f.writeDouble("/derived/gammaDotMax", res.gammaDotMax, {nz});
    const CgTimeSlices& ts = res.slices;
    if (!ts.empty())
    {
        const hsize_t ns = ts.nSlices;
        f.createGroup("/slices");
        f.writeAttribute("/slices", "nComponents",
                         std::int64_t(CgTimeSlices::nComponents));
        f.writeDouble("/slices/nSnapshots", ts.nSnapshots, {ns});
        f.writeDouble("/slices/tFirst", ts.tFirst, {ns});
        f.writeDouble("/slices/tLast", ts.tLast, {ns});
        f.writeDoubleAsFloat("/slices/sums", ts.sums,
                             {ns, CgTimeSlices::nComponents, nz, nr});
    }
}


void writeCgCsv(const CgResult& res, const std::string& path)
{
    std::ofstream os(path);
    if (!os)
    {
        throw std::runtime_error("cannot write CSV file '" + path + "'");
    }
    os << "r,z";
    for (const ScalarField& s : scalarFields)
    {
        os << "," << s.name;
    }
    for (int a = 0; a < 3; ++a)
    {
        os << ",u_" << cylNames[a];
    }
    for (int a = 0; a < 3; ++a)
    {
        for (int b = 0; b < 3; ++b)
        {
            os << ",sigma_" << cylNames[a] << cylNames[b];
        }
    }
    for (const FlagField& fl : flagFields)
    {
        os << "," << fl.name;
    }
    for (const ScalarField& s : shearPlaneFields)
    {
        os << "," << s.name;
    }
    os << "\n" << std::setprecision(10);
    for (std::size_t iz = 0; iz < res.nz; ++iz)
    {
        for (std::size_t ir = 0; ir < res.nr; ++ir)
        {
            const std::size_t ci = res.index(iz, ir);
            os << res.r[ir] << "," << res.z[iz];
            for (const ScalarField& s : scalarFields)
            {
                os << "," << (res.*(s.member))[ci];
            }
            for (int a = 0; a < 3; ++a)
            {
                os << "," << res.velocity[ci](a);
            }
            for (int a = 0; a < 3; ++a)
            {
                for (int b = 0; b < 3; ++b)
                {
                    os << "," << res.stress[ci](a, b);
                }
            }
            for (const FlagField& fl : flagFields)
            {
                os << "," << int((res.*(fl.member))[ci]);
            }
            for (const ScalarField& s : shearPlaneFields)
            {
                os << "," << (res.*(s.member))[ci];
            }
            os << "\n";
        }
    }
}


CgResult readCgH5(const std::string& path)
{
    const H5File f = H5File::openRead(path);
    if (!f.hasAttribute("/", "layout")
     || f.readAttributeString("/", "layout") != "demCore-cg")
    {
        throw std::runtime_error
        (
            "file '" + path + "' is not a demCore cg.h5 (root attribute "
            "layout != 'demCore-cg')"
        );
    }
    CgResult res;
    res.source = f.readAttributeString("/", "source");
    res.creatorVersion = f.readAttributeString("/", "sourceCreatorVersion");
    res.config = f.readAttributeString("/", "sourceConfig");
    res.nSnapshots = static_cast<std::size_t>
    (
        f.readAttributeDouble("/", "nSnapshots")
    );
    res.kernel = kernelTypeFromName(f.readAttributeString("/", "kernel"));
    res.includeFixed = f.readAttributeDouble("/", "includeFixed") != 0;
    for (const Attr& a : rootAttrs)
    {
        res.*(a.member) = f.readAttributeDouble("/", a.name);
    }
    res.material.d = f.readAttributeDouble("/material", "d");
    res.material.rho = f.readAttributeDouble("/material", "rho");
    res.material.k = f.readAttributeDouble("/material", "k");
    res.material.g = f.readAttributeDouble("/material", "g");
    res.material.capillaryForceMax =
        f.readAttributeDouble("/material", "capillaryForceMax");
    for (const SettingAttr& a : settingAttrs)
    {
        res.settings.*(a.member) = f.readAttributeDouble("/analysis", a.name);
    }
    // a file written before the setting existed used sqrt(s:s/2)
    res.settings.shearStress = f.hasAttribute("/analysis", "shearStress")
        ? shearStressFromName
          (
              f.readAttributeString("/analysis", "shearStress"),
              "file '" + path + "': /analysis attribute shearStress"
          )
        : ShearStress::deviatoric;
    res.r = f.readDouble("/grid/r").values;
    res.z = f.readDouble("/grid/z").values;
    res.nr = res.r.size();
    res.nz = res.z.size();
    const std::size_t cells = res.nr*res.nz;
    auto check = [&](std::size_t n, const std::string& name)
    {
        if (n != cells)
        {
            throw std::runtime_error
            (
                "file '" + path + "': dataset '" + name + "' has "
              + std::to_string(n) + " values, expected nz*nr = "
              + std::to_string(cells)
            );
        }
    };
    for (const ScalarField& s : scalarFields)
    {
        const std::string name = datasetName(s);
        res.*(s.member) = f.readDouble(name).values;
        check((res.*(s.member)).size(), name);
    }
    bool shearPlanesStored = true;
    for (const ScalarField& s : shearPlaneFields)
    {
        const std::string name = datasetName(s);
        shearPlanesStored = shearPlanesStored && f.exists(name);
        if (shearPlanesStored)
        {
            res.*(s.member) = f.readDouble(name).values;
            check((res.*(s.member)).size(), name);
        }
    }
    const std::vector<double> u = f.readDouble("/fields/velocity").values;
    check(u.size()/3, "/fields/velocity");
    res.velocity.resize(cells);
    for (std::size_t i = 0; i < cells; ++i)
    {
        res.velocity[i] = Eigen::Vector3d(u[3*i], u[3*i + 1], u[3*i + 2]);
    }
    for (const TensorField& t : tensorFields)
    {
        const std::string name = std::string("/fields/") + t.name;
        const std::vector<double> flat = f.readDouble(name).values;
        check(flat.size()/9, name);
        std::vector<Eigen::Matrix3d>& v = res.*(t.member);
        v.resize(cells);
        for (std::size_t i = 0; i < cells; ++i)
        {
            for (int a = 0; a < 3; ++a)
            {
                for (int b = 0; b < 3; ++b)
                {
                    v[i](a, b) = flat[9*i + 3*a + b];
                }
            }
        }
    }
    for (const FlagField& fl : flagFields)
    {
        const std::string name = std::string("/derived/") + fl.name;
        res.*(fl.member) = f.readInt8(name).values;
        check((res.*(fl.member)).size(), name);
    }
    if (!shearPlanesStored)
    {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        res.tauShearPlanes.assign(cells, nan);
        res.muShearPlanes.assign(cells, nan);
        for (std::size_t i = 0; i < cells; ++i)
        {
            if (std::isfinite(res.tau[i]))
            {
                res.tauShearPlanes[i] = shearPlaneStress(res.stress[i]);
                if (res.p[i] > 0)
                {
                    res.muShearPlanes[i] = res.tauShearPlanes[i]/res.p[i];
                }
            }
        }
    }
    res.gammaDotMax = f.readDouble("/derived/gammaDotMax").values;
    if (f.exists("/slices"))
    {
        CgTimeSlices& ts = res.slices;
        ts.nSnapshots = f.readDouble("/slices/nSnapshots").values;
        ts.tFirst = f.readDouble("/slices/tFirst").values;
        ts.tLast = f.readDouble("/slices/tLast").values;
        ts.sums = f.readDouble("/slices/sums").values;
        ts.nSlices = ts.nSnapshots.size();
        ts.cells = cells;
        if (ts.tFirst.size() != ts.nSlices || ts.tLast.size() != ts.nSlices
         || ts.sums.size() != ts.nSlices*CgTimeSlices::nComponents*cells)
        {
            throw std::runtime_error
            (
                "file '" + path + "': /slices: " + std::to_string(ts.sums.size())
              + " sums for " + std::to_string(ts.nSlices) + " slices of "
              + std::to_string(CgTimeSlices::nComponents) + " x "
              + std::to_string(cells) + " values"
            );
        }
    }
    res.nIncluded = res.nCentre = res.nCritical = 0;
    for (std::size_t i = 0; i < cells; ++i)
    {
        res.nIncluded += res.included[i] != 0;
        res.nCentre += res.bandCentre[i] != 0;
        res.nCritical += res.criticalState[i] != 0;
    }
    return res;
}

CgResult coarseGrainRun
(
    const std::string& snapshots,
    const CgSettings& settings,
    const std::string& outH5,
    bool csv,
    double wedgeDeg
)
{
    const SnapshotFile file(snapshots);
    checkCoarseGrainingApplies(file, wedgeDeg);
    CgResult res = coarseGrain(file, settings);
    writeCgH5(res, outH5);
    if (csv)
    {
        std::filesystem::path table(outH5);
        table.replace_extension(".csv");
        writeCgCsv(res, table.string());
    }
    res.decorrelation = decorrelationTime(res);
    return res;
}

} // namespace calibration
} // namespace demcore
