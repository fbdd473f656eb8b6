#include "demcore/io/Hdf5.hpp"
#include "demcore/core/Error.hpp"
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace demcore::h5
{

namespace
{
std::string nameOf(hid_t loc)
{
    char buf[512];
    const ssize_t n = H5Iget_name(loc, buf, sizeof(buf));
    return n > 0 ? std::string(buf) : std::string("?");
}

[[noreturn]] void fail(const std::string& what, hid_t loc, const std::string& name)
{
    char file[1024] = "?";
    H5Fget_name(loc, file, sizeof(file));
    throw IoError(std::string("HDF5: cannot ") + what + " '" + nameOf(loc) + "/" + name + "' in " + file);
}

template<class T>
void writeRaw(hid_t loc, const std::string& name, hid_t type, const T* data, hsize_t n, hsize_t m)
{
    Quiet s; // a failure is one IoError, not the library's stack of diagnostics
    const std::vector<hsize_t> dims = m == 1 ? std::vector<hsize_t>{n} : std::vector<hsize_t>{n, m};
    if (!writeDataset(loc, name, type, type, n > 0 ? data : nullptr, dims, false))
        fail(exists(loc, name) ? "write" : "create dataset", loc, name);
}

template<class T>
void readRaw(hid_t loc, const std::string& name, hid_t type, std::vector<T>& out, hsize_t m)
{
    Quiet s;
    Handle ds(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose);
    if (ds.id() < 0) fail("open dataset", loc, name);
    Handle space(H5Dget_space(ds), H5Sclose);
    hsize_t dims[2] = {0, 1};
    const int rank = H5Sget_simple_extent_ndims(space);
    H5Sget_simple_extent_dims(space, dims, nullptr);
    if ((m == 1 && rank != 1) || (m > 1 && (rank != 2 || dims[1] != m))) fail("read (wrong shape)", loc, name);
    // a damaged header can claim any size: the values must fit the bytes
    // stored (demCore writes contiguous datasets), else no allocation
    if (dims[0] > 0 && !storageHolds(ds, double(dims[0])*double(m)))
        fail("read (the shape claims more values than the bytes stored: a corrupt file?)", loc, name);
    out.resize(dims[0]*m);
    if (dims[0] > 0 && H5Dread(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0) fail("read", loc, name);
}
} // namespace

Handle adopt(hid_t id)
{
    if (id < 0) return Handle();
    switch (H5Iget_type(id))
    {
        case H5I_FILE: return Handle(id, H5Fclose);
        case H5I_GROUP: return Handle(id, H5Gclose);
        case H5I_DATASET: return Handle(id, H5Dclose);
        case H5I_DATASPACE: return Handle(id, H5Sclose);
        case H5I_DATATYPE: return Handle(id, H5Tclose);
        case H5I_ATTR: return Handle(id, H5Aclose);
        case H5I_GENPROP_LST: return Handle(id, H5Pclose);
        default: return Handle(id, nullptr);
    }
}

Quiet::Quiet()
{
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

Quiet::~Quiet()
{
    H5Eset_auto2(H5E_DEFAULT, func_, data_);
}

bool storageHolds(hid_t ds, double nValues)
{
    Quiet q;
    const Handle type = adopt(H5Dget_type(ds));
    const std::size_t size = type.id() >= 0 ? H5Tget_size(type) : 0;
    const Handle plist = adopt(H5Dget_create_plist(ds));
    const H5D_layout_t layout = plist.id() >= 0 ? H5Pget_layout(plist) : H5D_LAYOUT_ERROR;
    const double need = nValues*double(size);
    if (size == 0) return false;
    if (layout == H5D_CHUNKED)
    {
        hsize_t fileSize = 0;
        const Handle file = adopt(H5Iget_file_id(ds));
        if (file.id() >= 0) H5Fget_filesize(file, &fileSize);
        return need <= 1000.0*double(fileSize);
    }
    return nValues == 0 || need <= double(H5Dget_storage_size(ds));
}

bool writeDataset(hid_t loc, const std::string& name, hid_t fileType, hid_t memType,
                  const void* data, const std::vector<hsize_t>& dims, bool intermediateGroups)
{
    Quiet q;
    const Handle space = adopt(H5Screate_simple(int(dims.size()), dims.data(), nullptr));
    const Handle lcpl = adopt(intermediateGroups ? H5Pcreate(H5P_LINK_CREATE) : H5P_DEFAULT);
    if (intermediateGroups) H5Pset_create_intermediate_group(lcpl, 1);
    const Handle ds = adopt(H5Dcreate2(loc, name.c_str(), fileType, space,
                                       intermediateGroups ? lcpl.id() : H5P_DEFAULT,
                                       H5P_DEFAULT, H5P_DEFAULT));
    if (ds.id() < 0) return false;
    return !data || H5Dwrite(ds, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0;
}

Handle createFile(const std::string& path)
{
    Quiet s;
    Handle f(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    if (f.id() < 0) throw IoError("HDF5: cannot create " + path);
    return f;
}

Handle createMemoryFile(const std::string& name)
{
    Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    if (fapl.id() < 0 || H5Pset_fapl_core(fapl, 1 << 20, 0) < 0)
        throw IoError("HDF5: cannot set up an in-memory file for " + name);
    Handle f(H5Fcreate(name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), H5Fclose);
    if (f.id() < 0) throw IoError("HDF5: cannot create an in-memory file for " + name);
    return f;
}

void saveAtomically(hid_t f, const std::string& path)
{
    Quiet quiet;
    if (H5Fflush(f, H5F_SCOPE_GLOBAL) < 0) throw IoError("HDF5: cannot flush the in-memory image of " + path);
    const ssize_t n = H5Fget_file_image(f, nullptr, 0);
    if (n <= 0) throw IoError("HDF5: cannot get the in-memory image of " + path);
    std::vector<char> image(static_cast<std::size_t>(n));
    if (H5Fget_file_image(f, image.data(), image.size()) != n)
        throw IoError("HDF5: cannot get the in-memory image of " + path);
    const std::string tmp = path + ".tmp";
    auto failWith = [&](const char* what, int err, int fd)
    {
        if (fd >= 0) ::close(fd);
        std::remove(tmp.c_str());
        throw IoError("cannot " + std::string(what) + " " + tmp + " (" + std::to_string(image.size())
                      + " bytes): " + std::strerror(err));
    };
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) failWith("create", errno, -1);
    std::size_t done = 0;
    while (done < image.size())
    {
        const ssize_t w = ::write(fd, image.data() + done, image.size() - done);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) failWith("write", w < 0 ? errno : ENOSPC, fd);
        done += std::size_t(w);
    }
    if (::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) failWith("write (fsync)", errno, fd);
    if (::close(fd) != 0) failWith("write (close)", errno, -1);
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
    {
        const int err = errno;
        std::remove(tmp.c_str());
        throw IoError("cannot rename " + tmp + " to " + path + ": " + std::strerror(err));
    }
}

Handle openFile(const std::string& path, bool write)
{
    Quiet s;
    Handle f(H5Fopen(path.c_str(), write ? H5F_ACC_RDWR : H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    if (f.id() < 0) throw IoError("HDF5: cannot open " + path);
    return f;
}

Handle createGroup(hid_t loc, const std::string& name)
{
    Quiet s;
    Handle g(H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    if (g.id() < 0) fail("create group", loc, name);
    return g;
}

Handle openGroup(hid_t loc, const std::string& name)
{
    Quiet s;
    Handle g(H5Gopen2(loc, name.c_str(), H5P_DEFAULT), H5Gclose);
    if (g.id() < 0) fail("open group", loc, name);
    return g;
}

bool exists(hid_t loc, const std::string& name)
{
    Quiet s;
    return H5Lexists(loc, name.c_str(), H5P_DEFAULT) > 0;
}

void remove(hid_t loc, const std::string& name)
{
    Quiet s;
    if (H5Ldelete(loc, name.c_str(), H5P_DEFAULT) < 0) fail("delete", loc, name);
}

std::vector<std::string> children(hid_t loc)
{
    std::vector<std::string> out;
    H5Literate(loc, H5_INDEX_NAME, H5_ITER_INC, nullptr,
               [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
                   static_cast<std::vector<std::string>*>(data)->push_back(name);
                   return 0;
               }, &out);
    return out;
}

void write(hid_t l, const std::string& n, const std::vector<double>& v) { writeRaw(l, n, H5T_NATIVE_DOUBLE, v.data(), v.size(), 1); }
void write(hid_t l, const std::string& n, const std::vector<std::int64_t>& v) { writeRaw(l, n, H5T_NATIVE_INT64, v.data(), v.size(), 1); }
void write(hid_t l, const std::string& n, const std::vector<std::int32_t>& v) { writeRaw(l, n, H5T_NATIVE_INT32, v.data(), v.size(), 1); }
void write(hid_t l, const std::string& n, const std::vector<std::int8_t>& v) { writeRaw(l, n, H5T_NATIVE_INT8, v.data(), v.size(), 1); }
void write(hid_t l, const std::string& n, const std::vector<Vec3>& v)
{
    static_assert(sizeof(Vec3) == 3*sizeof(double), "Vec3 must be three packed doubles");
    writeRaw(l, n, H5T_NATIVE_DOUBLE, reinterpret_cast<const double*>(v.data()), v.size(), 3);
}
void write(hid_t l, const std::string& n, const std::vector<std::string>& v)
{
    std::vector<const char*> p;
    for (const auto& s : v) p.push_back(s.c_str());
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type, H5T_VARIABLE);
    H5Tset_cset(type, H5T_CSET_UTF8);
    writeRaw(l, n, type.id(), p.data(), p.size(), 1);
}

void read(hid_t l, const std::string& n, std::vector<double>& v) { readRaw(l, n, H5T_NATIVE_DOUBLE, v, 1); }
void read(hid_t l, const std::string& n, std::vector<std::int64_t>& v) { readRaw(l, n, H5T_NATIVE_INT64, v, 1); }
void read(hid_t l, const std::string& n, std::vector<std::int32_t>& v) { readRaw(l, n, H5T_NATIVE_INT32, v, 1); }
void read(hid_t l, const std::string& n, std::vector<std::int8_t>& v) { readRaw(l, n, H5T_NATIVE_INT8, v, 1); }
void read(hid_t l, const std::string& n, std::vector<Vec3>& v)
{
    std::vector<double> raw;
    readRaw(l, n, H5T_NATIVE_DOUBLE, raw, 3);
    v.resize(raw.size()/3);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = {raw[3*i], raw[3*i + 1], raw[3*i + 2]};
}

void attribute(hid_t loc, const std::string& name, double v)
{
    Quiet s;
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Handle a(H5Acreate2(loc, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    if (a.id() < 0 || H5Awrite(a, H5T_NATIVE_DOUBLE, &v) < 0) fail("write attribute", loc, name);
}

void attribute(hid_t loc, const std::string& name, std::int64_t v)
{
    Quiet s;
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Handle a(H5Acreate2(loc, name.c_str(), H5T_NATIVE_INT64, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    if (a.id() < 0 || H5Awrite(a, H5T_NATIVE_INT64, &v) < 0) fail("write attribute", loc, name);
}

void attribute(hid_t loc, const std::string& name, const std::string& v)
{
    Quiet s;
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type, H5T_VARIABLE);
    H5Tset_cset(type, H5T_CSET_UTF8);
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Handle a(H5Acreate2(loc, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    const char* p = v.c_str();
    if (a.id() < 0 || H5Awrite(a, type, &p) < 0) fail("write attribute", loc, name);
}

double readDouble(hid_t loc, const std::string& name)
{
    Quiet s;
    Handle a(H5Aopen(loc, name.c_str(), H5P_DEFAULT), H5Aclose);
    double v = 0.0;
    if (a.id() < 0 || H5Aread(a, H5T_NATIVE_DOUBLE, &v) < 0) fail("read attribute", loc, name);
    return v;
}

std::int64_t readInt(hid_t loc, const std::string& name)
{
    Quiet s;
    Handle a(H5Aopen(loc, name.c_str(), H5P_DEFAULT), H5Aclose);
    std::int64_t v = 0;
    if (a.id() < 0 || H5Aread(a, H5T_NATIVE_INT64, &v) < 0) fail("read attribute", loc, name);
    return v;
}

std::string readString(hid_t loc, const std::string& name)
{
    Quiet s;
    Handle a(H5Aopen(loc, name.c_str(), H5P_DEFAULT), H5Aclose);
    if (a.id() < 0) fail("read attribute", loc, name);
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type, H5T_VARIABLE);
    H5Tset_cset(type, H5T_CSET_UTF8);
    char* p = nullptr;
    if (H5Aread(a, type, &p) < 0) fail("read attribute", loc, name);
    std::string out = p ? p : "";
    H5free_memory(p);
    return out;
}

} // namespace demcore::h5
