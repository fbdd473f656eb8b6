#include "demcore/io/VtkWriter.hpp"
#include "demcore/core/Error.hpp"
#include <fstream>

namespace demcore
{

void writeVtk(const std::string& path, const System& sys)
{
    const ParticleSet& s = sys.particles();
    std::ofstream o(path);
    if (!o) throw IoError("cannot write " + path);
    o.precision(9);
    o << "# vtk DataFile Version 3.0\ndemCore t = " << sys.time() << "\nASCII\nDATASET POLYDATA\n";
    o << "POINTS " << s.size() << " double\n";
    for (const auto& x : s.x) o << x.x << " " << x.y << " " << x.z << "\n";
    o << "VERTICES " << s.size() << " " << 2*s.size() << "\n";
    for (std::size_t i = 0; i < s.size(); ++i) o << "1 " << i << "\n";
    o << "POINT_DATA " << s.size() << "\nSCALARS radius double 1\nLOOKUP_TABLE default\n";
    for (double r : s.radius) o << r << "\n";
    o << "SCALARS kind int 1\nLOOKUP_TABLE default\n";
    for (auto k : s.kind) o << int(k) << "\n";
    o << "VECTORS velocity double\n";
    for (const auto& v : s.v) o << v.x << " " << v.y << " " << v.z << "\n";
    o << "VECTORS angularVelocity double\n";
    for (const auto& w : s.w) o << w.x << " " << w.y << " " << w.z << "\n";
}

} // namespace demcore
