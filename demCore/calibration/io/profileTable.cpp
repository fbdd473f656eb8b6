#include "io/profileTable.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace demcore
{
namespace calibration
{

ProfileTable readProfileTable(const std::string& path)
{
    std::ifstream is(path);
    if (!is)
    {
        throw std::runtime_error("cannot open table '" + path + "'");
    }
    // CRLF line ends (a table saved on Windows) are accepted: the '\r' of
    // every line is dropped; a cell must be a finite number (named if not)
    auto chomp = [](std::string& l)
    {
        if (!l.empty() && l.back() == '\r') l.pop_back();
    };
    std::string header;
    std::getline(is, header);
    chomp(header);
    std::vector<std::string> names;
    {
        std::stringstream ss(header);
        std::string name;
        while (std::getline(ss, name, ',')) names.push_back(name);
    }
    auto column = [&](const char* name)
    {
        for (std::size_t i = 0; i < names.size(); ++i)
        {
            if (names[i] == name) return i;
        }
        throw std::runtime_error
        (
            "table '" + path + "': no column '" + name + "' in the header '"
          + header + "' (need r, z, omega)"
        );
    };
    const std::size_t ir = column("r"), iz = column("z"), iw = column("omega");

    ProfileTable out;
    std::string line;
    std::size_t lineNo = 1;
    while (std::getline(is, line))
    {
        ++lineNo;
        chomp(line);
        if (line.empty()) continue;
        std::vector<double> v;
        std::stringstream ss(line);
        std::string cell;
        while (std::getline(ss, cell, ','))
        {
            const std::size_t col = v.size();
            const std::string colName = col < names.size() ? names[col] : "#" + std::to_string(col + 1);
            char* end = nullptr;
            const double x = std::strtod(cell.c_str(), &end);
            while (end && (*end == ' ' || *end == '\t')) ++end;
            if (cell.empty() || end == cell.c_str() || *end != '\0' || !std::isfinite(x))
            {
                throw std::runtime_error
                (
                    "table '" + path + "' line " + std::to_string(lineNo) + ", column '"
                  + colName + "': '" + cell + "' is not "
                  + (end != cell.c_str() && *end == '\0' ? "finite" : "a number")
                  + " (every cell must be a finite number)"
                );
            }
            v.push_back(x);
        }
        if (v.size() != names.size())
        {
            throw std::runtime_error
            (
                "table '" + path + "' line " + std::to_string(lineNo) + ": "
              + std::to_string(v.size()) + " values, the header has "
              + std::to_string(names.size())
            );
        }
        out.r.push_back(v[ir]);
        out.z.push_back(v[iz]);
        out.omega.push_back(v[iw]);
    }
    return out;
}


void writeBandfitCsv(const ShearBandAnalysis& a, const std::string& path)
{
    std::ofstream os(path);
    if (!os)
    {
        throw std::runtime_error("cannot write '" + path + "'");
    }
    os.precision(10);
    os << "z,A,B,Rc,W,seA,seB,seRc,seW,nPoints\n";
    for (const ShearBandRow& r : a.rows)
    {
        os << r.z << ',' << r.A << ',' << r.B << ',' << r.Rc << ',' << r.W
           << ',' << r.seA << ',' << r.seB << ',' << r.seRc << ',' << r.seW
           << ',' << r.nPoints << '\n';
    }
    const fs::path p(path);
    const fs::path widthPath = p.parent_path()/(p.stem().string() + "_width.csv");
    std::ofstream ws(widthPath.string());
    ws.precision(10);
    ws << "fillHeight,Wtop,seWtop,beta,seBeta,nPoints,fitted\n"
       << a.fillHeight << ',' << a.Wtop << ',' << a.seWtop << ',' << a.beta
       << ',' << a.seBeta << ',' << a.nWidthPoints << ','
       << (a.widthFitted ? 1 : 0) << '\n';
}

} // namespace calibration
} // namespace demcore
