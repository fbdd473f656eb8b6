#include "io/paraviewOutput.hpp"
#include "io/cgOutput.hpp"
#include "demcore/io/Hdf5File.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace fs = std::filesystem;

namespace demcore
{
namespace calibration
{

namespace
{

constexpr double pi = 3.14159265358979323846;

// Base64 (RFC 4648) of raw bytes
std::string base64(const std::vector<unsigned char>& in)
{
    static const char table[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve(4*((in.size() + 2)/3));
    for (std::size_t i = 0; i < in.size(); i += 3)
    {
        const std::uint32_t b0 = in[i];
        const std::uint32_t b1 = i + 1 < in.size() ? in[i + 1] : 0;
        const std::uint32_t b2 = i + 2 < in.size() ? in[i + 2] : 0;
        const std::uint32_t w = (b0 << 16) | (b1 << 8) | b2;
        out += table[(w >> 18) & 63];
        out += table[(w >> 12) & 63];
        out += i + 1 < in.size() ? table[(w >> 6) & 63] : '=';
        out += i + 2 < in.size() ? table[w & 63] : '=';
    }
    return out;
}

template<class T> const char* vtkType();
template<> const char* vtkType<double>() { return "Float64"; }
template<> const char* vtkType<std::int64_t>() { return "Int64"; }
template<> const char* vtkType<std::int32_t>() { return "Int32"; }
template<> const char* vtkType<std::int8_t>() { return "Int8"; }

// <DataArray> in VTK's binary format: base64 of (UInt64 byte count, data)
template<class T>
void dataArray
(
    std::ostream& os,
    const std::string& name,
    int nComponents,
    const std::vector<T>& values
)
{
    const std::uint64_t nBytes = values.size()*sizeof(T);
    std::vector<unsigned char> raw(sizeof(nBytes) + nBytes);
    std::memcpy(raw.data(), &nBytes, sizeof(nBytes));
    if (nBytes) std::memcpy(raw.data() + sizeof(nBytes), values.data(), nBytes);
    os << "        <DataArray type=\"" << vtkType<T>() << "\"";
    if (!name.empty()) os << " Name=\"" << name << "\"";
    if (nComponents > 1) os << " NumberOfComponents=\"" << nComponents << "\"";
    // (VTK reads a FieldData array only with its NumberOfTuples)
    os << " NumberOfTuples=\"" << values.size()/nComponents << "\"";
    os << " format=\"binary\">\n          " << base64(raw)
       << "\n        </DataArray>\n";
}

std::vector<double> flat(const std::vector<Eigen::Vector3d>& v)
{
    std::vector<double> out;
    out.reserve(3*v.size());
    for (const Eigen::Vector3d& x : v)
    {
        out.push_back(x.x());
        out.push_back(x.y());
        out.push_back(x.z());
    }
    return out;
}

void header(std::ostream& os, const char* type)
{
    os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"" << type
       << "\" version=\"1.0\" byte_order=\"LittleEndian\""
          " header_type=\"UInt64\">\n";
}

void timeValue(std::ostream& os, const char* name, double t)
{
    dataArray(os, name, 1, std::vector<double>{t});
}

// Write text to path (whole or nothing: a temporary then a rename)
void writeFile(const fs::path& path, const std::string& text)
{
    const fs::path tmp = path.string() + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary);
        out << text;
        out.close();
        if (!out)
        {
            std::error_code ec;
            fs::remove(tmp, ec);
            throw std::runtime_error("cannot write '" + path.string() + "'");
        }
    }
    fs::rename(tmp, path);
}

// PolyData with points and either vertices (one per point) or lines (one per
// pair of points); point and cell data come from the callbacks
template<class PointData, class CellData>
std::string polyData
(
    const std::vector<double>& points,
    bool lines,
    double time,
    PointData pointData,
    CellData cellData
)
{
    const std::size_t nPoints = points.size()/3;
    const std::size_t nCells = lines ? nPoints/2 : nPoints;
    std::vector<std::int64_t> connectivity(nPoints), offsets(nCells);
    for (std::size_t i = 0; i < nPoints; ++i) connectivity[i] = i;
    for (std::size_t c = 0; c < nCells; ++c) offsets[c] = (lines ? 2 : 1)*(c + 1);

    std::ostringstream os;
    header(os, "PolyData");
    os << "  <PolyData>\n    <FieldData>\n";
    timeValue(os, "TimeValue", time);
    os << "    </FieldData>\n    <Piece NumberOfPoints=\"" << nPoints
       << "\" NumberOfVerts=\"" << (lines ? 0 : nCells)
       << "\" NumberOfLines=\"" << (lines ? nCells : 0)
       << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
       << "      <PointData>\n";
    pointData(os);
    os << "      </PointData>\n      <CellData>\n";
    cellData(os);
    os << "      </CellData>\n      <Points>\n";
    dataArray(os, "Points", 3, points);
    os << "      </Points>\n      <" << (lines ? "Lines" : "Verts") << ">\n";
    dataArray(os, "connectivity", 1, connectivity);
    dataArray(os, "offsets", 1, offsets);
    os << "      </" << (lines ? "Lines" : "Verts")
       << ">\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
    return os.str();
}

// The smooth walls of the run's geometry as quads (polygons)
std::string wallsPolyData(const SnapshotFile& file, double zTop)
{
    const std::vector<std::string>& names = file.walls();
    auto wallIndex = [&](const std::string& n) -> std::int32_t
    {
        const auto it = std::find(names.begin(), names.end(), n);
        return it == names.end() ? -1
             : static_cast<std::int32_t>(it - names.begin());
    };
    double omega = 0;
    file.parameter({"geometry.rotationRate"}, omega);

    std::vector<double> pts;
    std::vector<std::int32_t> wall;
    std::vector<std::int8_t> moving;
    auto quad = [&](const Eigen::Vector3d (&q)[4], std::int32_t w, bool m)
    {
        for (const Eigen::Vector3d& x : q)
        {
            pts.insert(pts.end(), {x.x(), x.y(), x.z()});
        }
        wall.push_back(w);
        moving.push_back(m ? 1 : 0);
    };
    const std::string geometry = file.stringParameter("geometry.type");
    if (geometry == "splitBottom")
    {
        double Ri = 0, Ro = 0, Rs = 0, wedgeDeg = 0;
        if
        (
            !file.parameter({"geometry.innerRadius"}, Ri)
         || !file.parameter({"geometry.outerRadius"}, Ro)
         || !file.parameter({"geometry.splitRadius"}, Rs)
         || !file.parameter({"geometry.wedgeAngle"}, wedgeDeg)
        )
        {
            throw std::runtime_error("snapshot file '" + file.path()
                                     + "': no geometry.innerRadius,"
                                     " outerRadius, splitRadius, wedgeAngle"
                                     " in /parameters (the walls)");
        }
        const double alpha = wedgeDeg*pi/180;
        const int nArc = std::max(2, static_cast<int>(std::ceil(wedgeDeg/2)));
        auto at = [](double r, double phi, double z)
        {
            return Eigen::Vector3d(r*std::cos(phi), r*std::sin(phi), z);
        };
        for (int k = 0; k < nArc; ++k)
        {
            const double a = alpha*k/nArc, b = alpha*(k + 1)/nArc;
            if (Ri > 0 && wallIndex("innerCylinder") >= 0)
            {
                quad({at(Ri, a, 0), at(Ri, b, 0), at(Ri, b, zTop),
                      at(Ri, a, zTop)}, wallIndex("innerCylinder"), false);
            }
            if (wallIndex("outerCylinder") >= 0)
            {
                quad({at(Ro, a, 0), at(Ro, a, zTop), at(Ro, b, zTop),
                      at(Ro, b, 0)}, wallIndex("outerCylinder"), omega != 0);
            }
            if (wallIndex("bottom") >= 0)
            {
                // the split: the inner disc stays, the outer ring rotates
                quad({at(Ri, a, 0), at(Rs, a, 0), at(Rs, b, 0), at(Ri, b, 0)},
                     wallIndex("bottom"), false);
                quad({at(Rs, a, 0), at(Ro, a, 0), at(Ro, b, 0), at(Rs, b, 0)},
                     wallIndex("bottom"), omega != 0);
            }
        }
    }
    else if (wallIndex("bottom") >= 0)
    {
        double Lx = 0, Ly = 0;
        file.parameter({"geometry.boxLengthX"}, Lx);
        file.parameter({"geometry.boxLengthY"}, Ly);
        quad({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(Lx, 0, 0),
              Eigen::Vector3d(Lx, Ly, 0), Eigen::Vector3d(0, Ly, 0)},
             wallIndex("bottom"), false);
    }

    const std::size_t nPolys = wall.size();
    std::vector<std::int64_t> connectivity(4*nPolys), offsets(nPolys);
    for (std::size_t i = 0; i < 4*nPolys; ++i) connectivity[i] = i;
    for (std::size_t c = 0; c < nPolys; ++c) offsets[c] = 4*(c + 1);
    std::ostringstream os;
    header(os, "PolyData");
    os << "  <PolyData>\n    <Piece NumberOfPoints=\"" << 4*nPolys
       << "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\""
          " NumberOfPolys=\"" << nPolys << "\">\n      <CellData>\n";
    dataArray(os, "wall", 1, wall);
    dataArray(os, "moving", 1, moving);
    os << "      </CellData>\n      <Points>\n";
    dataArray(os, "Points", 3, pts);
    os << "      </Points>\n      <Polys>\n";
    dataArray(os, "connectivity", 1, connectivity);
    dataArray(os, "offsets", 1, offsets);
    os << "      </Polys>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
    return os.str();
}

std::string snapshotNumber(std::size_t k)
{
    std::ostringstream os;
    os << std::setw(8) << std::setfill('0') << k;
    return os.str();
}

} // namespace


std::size_t writeParaviewSeries
(
    const SnapshotFile& file,
    const fs::path& dir,
    const ParaviewOptions& options
)
{
    if (options.every < 1)
    {
        throw std::invalid_argument("--every " + std::to_string(options.every)
                                    + " is not allowed: every n-th snapshot"
                                    " needs n >= 1");
    }
    const std::vector<SnapshotEntry>& entries = file.entries();
    if (entries.empty())
    {
        throw std::runtime_error("snapshot file '" + file.path()
                                 + "' holds no snapshot");
    }
    fs::create_directories(dir);
    const ParticleTable& table = file.particles();

    std::ostringstream pvd;
    pvd << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\""
           " version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
    pvd << std::setprecision(17);
    std::size_t written = 0;
    bool wallsDone = false;
    for (std::size_t k = 0; k < entries.size(); k += options.every)
    {
        const Snapshot s = file.read(entries[k]);
        const std::string number = snapshotNumber(k);
        const std::string particles = "particles_" + number + ".vtp";
        writeFile(dir/particles, polyData
        (
            flat(s.position), false, s.time,
            [&](std::ostream& os)
            {
                dataArray(os, "radius", 1, table.radius);
                dataArray(os, "velocity", 3, flat(s.velocity));
                dataArray(os, "angularVelocity", 3, flat(s.angularVelocity));
                dataArray(os, "kind", 1, table.kind);
                dataArray(os, "id", 1, table.id);
            },
            [](std::ostream&) {}
        ));
        if (!wallsDone)
        {
            // the walls up to the highest particle top of the first
            // snapshot written (or the fill height, if higher)
            double zTop = 0;
            file.parameter({"geometry.fillHeight"}, zTop);
            for (std::size_t i = 0; i < s.position.size(); ++i)
            {
                zTop = std::max(zTop, s.position[i].z() + table.radius[i]);
            }
            writeFile(dir/"walls.vtp", wallsPolyData(file, zTop));
            wallsDone = true;
        }
        pvd << "    <DataSet timestep=\"" << s.time << "\" group=\"\""
               " part=\"0\" file=\"" << particles << "\"/>\n"
            << "    <DataSet timestep=\"" << s.time << "\" group=\"\""
               " part=\"1\" file=\"walls.vtp\"/>\n";
        if (options.contacts)
        {
            std::vector<double> pts;
            std::vector<double> normal;
            pts.reserve(6*s.contactI.size());
            for (std::size_t c = 0; c < s.contactI.size(); ++c)
            {
                const Eigen::Vector3d& xi = s.position.at(s.contactI[c]);
                const Eigen::Vector3d& b = s.contactBranch[c];
                const Eigen::Vector3d xj = xi - b;
                pts.insert(pts.end(), {xi.x(), xi.y(), xi.z(),
                                       xj.x(), xj.y(), xj.z()});
                const double nb = b.norm();
                normal.push_back(nb > 0 ? s.contactForce[c].dot(b)/nb : 0.0);
            }
            const std::string contacts = "contacts_" + number + ".vtp";
            writeFile(dir/contacts, polyData
            (
                pts, true, s.time,
                [](std::ostream&) {},
                [&](std::ostream& os)
                {
                    dataArray(os, "force", 3, flat(s.contactForce));
                    dataArray(os, "normalForce", 1, normal);
                    dataArray(os, "bridge", 1, s.contactBridge);
                    dataArray(os, "j", 1, s.contactJ);
                }
            ));
            pvd << "    <DataSet timestep=\"" << s.time << "\" group=\"\""
                   " part=\"2\" file=\"" << contacts << "\"/>\n";
        }
        ++written;
    }
    pvd << "  </Collection>\n</VTKFile>\n";
    writeFile(dir/"run.pvd", pvd.str());
    return written;
}


void writeCgVts(const CgResult& cg, const fs::path& path)
{
    const std::size_t n = cg.nr*cg.nz;
    std::vector<double> pts;
    pts.reserve(3*n);
    for (std::size_t iz = 0; iz < cg.nz; ++iz)
    {
        for (std::size_t ir = 0; ir < cg.nr; ++ir)
        {
            pts.insert(pts.end(), {cg.r[ir], 0.0, cg.z[iz]});
        }
    }
    std::ostringstream extent;
    extent << "0 " << cg.nr - 1 << " 0 0 0 " << cg.nz - 1;

    std::ostringstream os;
    header(os, "StructuredGrid");
    os << "  <StructuredGrid WholeExtent=\"" << extent.str() << "\">\n"
       << "    <FieldData>\n";
    timeValue(os, "tFirst", cg.tFirst);
    timeValue(os, "tLast", cg.tLast);
    os << "    </FieldData>\n    <Piece Extent=\"" << extent.str() << "\">\n"
       << "      <PointData>\n";
    const std::pair<const char*, const std::vector<double>*> scalars[] =
    {
        {"numberDensity", &cg.numberDensity}, {"density", &cg.density},
        {"solidFraction", &cg.solidFraction},
        {"angularVelocity", &cg.angularVelocity},
        {"gammaDot", &cg.gammaDot}, {"p", &cg.p}, {"tau", &cg.tau},
        {"tauShearPlanes", &cg.tauShearPlanes}, {"mu", &cg.mu},
        {"I", &cg.I}, {"pStar", &cg.pStar}, {"pgStar", &cg.pgStar},
        {"Bo", &cg.Bo}, {"etaStar", &cg.etaStar}
    };
    for (const auto& [name, v] : scalars)
    {
        if (v->size() == n) dataArray(os, name, 1, *v);
    }
    if (cg.velocity.size() == n)
    {
        dataArray(os, "velocityCylindrical", 3, flat(cg.velocity));
    }
    const std::pair<const char*, const std::vector<std::int8_t>*> flags[] =
    {
        {"included", &cg.included}, {"bandCentre", &cg.bandCentre},
        {"criticalState", &cg.criticalState}
    };
    for (const auto& [name, v] : flags)
    {
        if (v->size() == n) dataArray(os, name, 1, *v);
    }
    os << "      </PointData>\n      <Points>\n";
    dataArray(os, "Points", 3, pts);
    os << "      </Points>\n    </Piece>\n  </StructuredGrid>\n</VTKFile>\n";
    writeFile(path, os.str());
}


// ---------------------------------------------------------------------------
// demCore paraview: what the input is, told by its root attribute "layout"
// ---------------------------------------------------------------------------

namespace
{

// The layout attribute of an HDF5 file of ours ("" when absent)
std::string layoutOf(const std::string& path)
{
    const H5File f = H5File::openRead(path);
    return f.hasAttribute("/", "layout") && f.attributeIsString("/", "layout")
         ? f.readAttributeString("/", "layout") : std::string();
}

} // namespace


void writeParaview
(
    const std::string& input,
    const std::string& output,
    const ParaviewOptions& options
)
{
    const fs::path in(input);
    std::vector<fs::path> files;
    if (fs::is_directory(in))
    {
        for (const char* name : {"snapshots.h5", "cg.h5"})
        {
            if (fs::exists(in/name)) files.push_back(in/name);
        }
        if (files.empty())
        {
            throw std::runtime_error("folder '" + input + "' has neither"
                                     " snapshots.h5 nor cg.h5 (not a run"
                                     " folder)");
        }
    }
    else if (fs::exists(in))
    {
        files.push_back(in);
    }
    else
    {
        throw std::runtime_error("'" + input + "' is neither a folder nor a"
                                 " file");
    }
    for (const fs::path& f : files)
    {
        const std::string layout = layoutOf(f.string());
        const fs::path dir = output.empty()
            ? f.parent_path()/"paraview" : fs::path(output);
        if (layout == "demCore-snapshots")
        {
            const SnapshotFile file(f.string());
            const std::size_t n = writeParaviewSeries(file, dir, options);
            std::cout << "demCore paraview: " << f.string() << ": " << n
                      << " snapshots -> " << (dir/"run.pvd").string() << "\n";
        }
        else if (layout == "demCore-cg")
        {
            fs::create_directories(dir);
            const fs::path out = dir/(f.stem().string() + ".vts");
            writeCgVts(readCgH5(f.string()), out);
            std::cout << "demCore paraview: " << f.string() << " -> "
                      << out.string() << "\n";
        }
        else
        {
            throw std::runtime_error("'" + f.string() + "' is neither a"
                                     " snapshot file nor a cg.h5 (root"
                                     " attribute layout = '" + layout
                                     + "'; allowed demCore-snapshots,"
                                     " demCore-cg)");
        }
    }
}

} // namespace calibration
} // namespace demcore
