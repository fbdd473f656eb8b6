// Test helper: writes small synthetic snapshot files with the raw HDF5 C API,
// following demCore/docs/snapshot-layout.md (version 1) independently of the
// calibration code's own HDF5 layer, so the reader is tested against the
// documented layout, not against itself.
#pragma once

#include <hdf5.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace synthetic
{

constexpr double pi = 3.14159265358979323846;
using Vec = std::array<double, 3>;

struct Contact
{
    int i;
    int j;          // >= 0 particle, -1 - w wall
    Vec force;      // on i from j
    Vec branch;     // x_i - x_j (or x_i - contact point)
    Vec point;
    int bridge = 0;
};

struct Frame
{
    double time = 0;
    std::int64_t step = 0;
    std::vector<Vec> position, velocity;
    std::vector<Contact> contacts;
};

struct Run
{
    std::vector<double> radius, mass;
    std::vector<std::int8_t> kind;
    std::vector<Frame> frames;
    std::map<std::string, double> parameters;
    std::vector<std::string> walls{"bottom"};
    void addParticle(double R, double density, int k = 0)
    {
        radius.push_back(R);
        mass.push_back(density*4.0/3.0*pi*R*R*R);
        kind.push_back(static_cast<std::int8_t>(k));
    }
};

namespace detail
{

inline void attrDouble(hid_t loc, const char* name, double v)
{
    hid_t s = H5Screate(H5S_SCALAR);
    hid_t a = H5Acreate2(loc, name, H5T_IEEE_F64LE, s, H5P_DEFAULT,
                         H5P_DEFAULT);
    H5Awrite(a, H5T_NATIVE_DOUBLE, &v);
    H5Aclose(a);
    H5Sclose(s);
}

inline void attrInt(hid_t loc, const char* name, std::int64_t v)
{
    hid_t s = H5Screate(H5S_SCALAR);
    hid_t a = H5Acreate2(loc, name, H5T_STD_I64LE, s, H5P_DEFAULT,
                         H5P_DEFAULT);
    H5Awrite(a, H5T_NATIVE_INT64, &v);
    H5Aclose(a);
    H5Sclose(s);
}

// fixed-length string attribute, ASCII or UTF-8 (the reader must handle
// fixed and variable length, both character sets; the engine writes
// variable-length UTF-8)
inline void attrString(hid_t loc, const char* name, const std::string& v,
                       bool utf8 = false)
{
    hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, v.size() + 1);
    if (utf8) H5Tset_cset(t, H5T_CSET_UTF8);
    hid_t s = H5Screate(H5S_SCALAR);
    hid_t a = H5Acreate2(loc, name, t, s, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, t, v.c_str());
    H5Aclose(a);
    H5Sclose(s);
    H5Tclose(t);
}

template<class T>
void dataset(hid_t loc, const char* name, hid_t ftype, hid_t mtype,
             const std::vector<T>& v, std::vector<hsize_t> shape)
{
    hid_t s = H5Screate_simple(static_cast<int>(shape.size()), shape.data(),
                               nullptr);
    hid_t d = H5Dcreate2(loc, name, ftype, s, H5P_DEFAULT, H5P_DEFAULT,
                         H5P_DEFAULT);
    if (!v.empty())
    {
        H5Dwrite(d, mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    }
    H5Dclose(d);
    H5Sclose(s);
}

inline std::vector<double> flat(const std::vector<Vec>& v)
{
    std::vector<double> f;
    for (const Vec& x : v)
    {
        f.insert(f.end(), x.begin(), x.end());
    }
    return f;
}

} // namespace detail

inline void write(const Run& run, const std::string& path)
{
    using namespace detail;
    hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (f < 0)
    {
        throw std::runtime_error("cannot create " + path);
    }
    attrString(f, "layout", "demCore-snapshots", true);
    attrInt(f, "layoutVersion", 1);
    attrString(f, "creator", "synthetic test");
    attrString(f, "creatorVersion", "test-0");

    hid_t g = H5Gcreate2(f, "parameters", H5P_DEFAULT, H5P_DEFAULT,
                         H5P_DEFAULT);
    for (const auto& kv : run.parameters)
    {
        attrDouble(g, kv.first.c_str(), kv.second);
    }
    attrString(g, "config", "# synthetic");
    H5Gclose(g);

    const hsize_t n = run.radius.size();
    g = H5Gcreate2(f, "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    std::vector<std::int64_t> id(n);
    for (hsize_t i = 0; i < n; ++i) id[i] = static_cast<std::int64_t>(i);
    dataset(g, "id", H5T_STD_I64LE, H5T_NATIVE_INT64, id, {n});
    dataset(g, "radius", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, run.radius, {n});
    dataset(g, "mass", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, run.mass, {n});
    dataset(g, "kind", H5T_STD_I8LE, H5T_NATIVE_INT8, run.kind, {n});
    H5Gclose(g);

    g = H5Gcreate2(f, "walls", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    {
        hid_t t = H5Tcopy(H5T_C_S1);
        H5Tset_size(t, H5T_VARIABLE);
        H5Tset_cset(t, H5T_CSET_UTF8);
        std::vector<const char*> names;
        for (const std::string& w : run.walls) names.push_back(w.c_str());
        const hsize_t nw = names.size();
        hid_t s = H5Screate_simple(1, &nw, nullptr);
        hid_t d = H5Dcreate2(g, "name", t, s, H5P_DEFAULT, H5P_DEFAULT,
                             H5P_DEFAULT);
        H5Dwrite(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, names.data());
        H5Dclose(d);
        H5Sclose(s);
        H5Tclose(t);
    }
    H5Gclose(g);

    hid_t snaps = H5Gcreate2(f, "snapshots", H5P_DEFAULT, H5P_DEFAULT,
                             H5P_DEFAULT);
    for (std::size_t k = 0; k < run.frames.size(); ++k)
    {
        const Frame& fr = run.frames[k];
        char name[32];
        std::snprintf(name, sizeof(name), "%08zu", k);
        hid_t s = H5Gcreate2(snaps, name, H5P_DEFAULT, H5P_DEFAULT,
                             H5P_DEFAULT);
        attrDouble(s, "time", fr.time);
        attrInt(s, "step", fr.step);
        dataset(s, "position", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                flat(fr.position), {n, 3});
        dataset(s, "velocity", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                flat(fr.velocity), {n, 3});
        dataset(s, "angularVelocity", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                std::vector<double>(3*n, 0.0), {n, 3});
        const hsize_t nc = fr.contacts.size();
        std::vector<std::int32_t> ci, cj;
        std::vector<Vec> cf, cb, cp;
        std::vector<std::int8_t> br;
        for (const Contact& c : fr.contacts)
        {
            ci.push_back(c.i);
            cj.push_back(c.j);
            cf.push_back(c.force);
            cb.push_back(c.branch);
            cp.push_back(c.point);
            br.push_back(static_cast<std::int8_t>(c.bridge));
        }
        dataset(s, "contact_i", H5T_STD_I32LE, H5T_NATIVE_INT32, ci, {nc});
        dataset(s, "contact_j", H5T_STD_I32LE, H5T_NATIVE_INT32, cj, {nc});
        dataset(s, "contact_force", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                flat(cf), {nc, 3});
        dataset(s, "contact_branch", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                flat(cb), {nc, 3});
        dataset(s, "contact_point", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                flat(cp), {nc, 3});
        dataset(s, "contact_bridge", H5T_STD_I8LE, H5T_NATIVE_INT8, br, {nc});
        H5Gclose(s);
    }
    H5Gclose(snaps);
    H5Fclose(f);
}

//- A temporary file name in the test's working directory
inline std::string tempName(const std::string& stem)
{
    return "synthetic_" + stem + ".h5";
}

} // namespace synthetic
