#include "demcore/io/Hdf5File.hpp"

#include <stdexcept>

namespace demcore
{

H5File::H5File(const std::string& path, hid_t id)
:
    path_(path),
    file_(h5::adopt(id))
{}

H5File H5File::openRead(const std::string& path)
{
    h5::Quiet q;
    const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (id < 0)
    {
        throw std::runtime_error
        (
            "cannot open HDF5 file '" + path + "' for reading"
            " (missing, unreadable or not HDF5)"
        );
    }
    return H5File(path, id);
}

H5File H5File::create(const std::string& path)
{
    h5::Quiet q;
    const hid_t id =
        H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (id < 0)
    {
        throw std::runtime_error("cannot create HDF5 file '" + path + "'");
    }
    return H5File(path, id);
}

void H5File::fail(const std::string& what) const
{
    h5::Quiet q;
    throw std::runtime_error("HDF5 file '" + path_ + "': " + what);
}

bool H5File::exists(const std::string& object) const
{
    h5::Quiet q;
    if (object == "/" || object.empty())
    {
        return true;
    }
    // check every prefix, as H5Lexists requires
    std::size_t pos = 0;
    while (true)
    {
        pos = object.find('/', pos + 1);
        const std::string prefix = object.substr(0, pos);
        if (H5Lexists(id(), prefix.c_str(), H5P_DEFAULT) <= 0)
        {
            return false;
        }
        if (pos == std::string::npos)
        {
            return true;
        }
    }
}

std::vector<std::string> H5File::members(const std::string& group) const
{
    h5::Quiet q;
    h5::Handle g = h5::adopt(H5Gopen2(id(), group.c_str(), H5P_DEFAULT));
    if (g.id() < 0)
    {
        fail("no group '" + group + "'");
    }
    H5G_info_t info;
    H5Gget_info(g.id(), &info);
    std::vector<std::string> names;
    names.reserve(info.nlinks);
    for (hsize_t i = 0; i < info.nlinks; ++i)
    {
        const ssize_t n = H5Lget_name_by_idx
        (
            g.id(), ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0,
            H5P_DEFAULT
        );
        std::string name(static_cast<std::size_t>(n), '\0');
        H5Lget_name_by_idx
        (
            g.id(), ".", H5_INDEX_NAME, H5_ITER_INC, i, &name[0],
            static_cast<std::size_t>(n) + 1, H5P_DEFAULT
        );
        names.push_back(name);
    }
    return names;
}

bool H5File::hasAttribute
(
    const std::string& object,
    const std::string& name
) const
{
    h5::Quiet q;
    if (!exists(object))
    {
        return false;
    }
    return H5Aexists_by_name(id(), object.c_str(), name.c_str(), H5P_DEFAULT)
        > 0;
}

h5::Handle H5File::openAttribute
(
    const std::string& object,
    const std::string& name
) const
{
    h5::Quiet q;
    h5::Handle a = h5::adopt(H5Aopen_by_name
    (
        id(), object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT
    ));
    if (a.id() < 0)
    {
        fail("no attribute '" + name + "' on '" + object + "'");
    }
    return a;
}

bool H5File::attributeIsString
(
    const std::string& object,
    const std::string& name
) const
{
    h5::Quiet q;
    const h5::Handle a = openAttribute(object, name);
    h5::Handle t = h5::adopt(H5Aget_type(a.id()));
    return H5Tget_class(t.id()) == H5T_STRING;
}

std::vector<double> H5File::readAttributeNumbers
(
    const std::string& object,
    const std::string& name
) const
{
    h5::Quiet q;
    const h5::Handle a = openAttribute(object, name);
    h5::Handle t = h5::adopt(H5Aget_type(a.id()));
    const H5T_class_t cls = H5Tget_class(t.id());
    if (cls != H5T_FLOAT && cls != H5T_INTEGER)
    {
        fail
        (
            "attribute '" + name + "' on '" + object + "' is not a number"
        );
    }
    h5::Handle s = h5::adopt(H5Aget_space(a.id()));
    const hssize_t n = H5Sget_simple_extent_npoints(s.id());
    if (n < 0 || n > (1 << 20))
    {
        fail
        (
            "attribute '" + name + "' on '" + object + "' claims "
          + std::to_string(n) + " values (a corrupt file?)"
        );
    }
    std::vector<double> v(static_cast<std::size_t>(n));
    if (H5Aread(a.id(), H5T_NATIVE_DOUBLE, v.data()) < 0)
    {
        fail("cannot read attribute '" + name + "' on '" + object + "'");
    }
    return v;
}

double H5File::readAttributeDouble
(
    const std::string& object,
    const std::string& name
) const
{
    h5::Quiet q;
    const std::vector<double> v = readAttributeNumbers(object, name);
    if (v.size() != 1)
    {
        fail
        (
            "attribute '" + name + "' on '" + object
          + "' has " + std::to_string(v.size()) + " values, expected 1"
        );
    }
    return v[0];
}

std::string H5File::readAttributeString
(
    const std::string& object,
    const std::string& name
) const
{
    h5::Quiet q;
    const h5::Handle a = openAttribute(object, name);
    h5::Handle t = h5::adopt(H5Aget_type(a.id()));
    if (H5Tget_class(t.id()) != H5T_STRING)
    {
        fail("attribute '" + name + "' on '" + object + "' is not a string");
    }
    if (H5Tis_variable_str(t.id()) > 0)
    {
        h5::Handle mt = h5::adopt(H5Tcopy(H5T_C_S1));
        H5Tset_size(mt.id(), H5T_VARIABLE);
        H5Tset_cset(mt.id(), H5Tget_cset(t.id()));   // ASCII or UTF-8
        char* buf = nullptr;
        if (H5Aread(a.id(), mt.id(), &buf) < 0)
        {
            fail("cannot read string attribute '" + name + "'");
        }
        std::string s = buf ? buf : "";
        H5free_memory(buf);
        return s;
    }
    const std::size_t n = H5Tget_size(t.id());
    std::string s(n, '\0');
    h5::Handle mt = h5::adopt(H5Tcopy(H5T_C_S1));
    H5Tset_size(mt.id(), n);
    H5Tset_cset(mt.id(), H5Tget_cset(t.id()));
    if (H5Aread(a.id(), mt.id(), &s[0]) < 0)
    {
        fail("cannot read string attribute '" + name + "'");
    }
    const std::size_t end = s.find('\0');
    if (end != std::string::npos)
    {
        s.resize(end);
    }
    return s;
}

void H5File::checkStorage(hid_t d, const std::string& dataset, hsize_t n) const
{
    // a damaged header (a flipped bit) can claim any shape: the values must
    // fit the bytes stored (h5::storageHolds), else the read would allocate
    // without bound
    if (!h5::storageHolds(d, double(n)))
    {
        h5::Quiet q;
        const h5::Handle t = h5::adopt(H5Dget_type(d));
        const std::size_t size = t.id() >= 0 ? H5Tget_size(t.id()) : 0;
        fail
        (
            "dataset '" + dataset + "' claims " + std::to_string(n)
          + " values of " + std::to_string(size) + " bytes but "
          + std::to_string(H5Dget_storage_size(d)) + " bytes are stored (a "
            "corrupt or truncated file?)"
        );
    }
}

template<class T>
H5Array<T> H5File::readNumeric(const std::string& dataset, hid_t memType) const
{
    h5::Quiet q;
    h5::Handle d = h5::adopt(H5Dopen2(id(), dataset.c_str(), H5P_DEFAULT));
    if (d.id() < 0)
    {
        fail("no dataset '" + dataset + "'");
    }
    h5::Handle s = h5::adopt(H5Dget_space(d.id()));
    const int rank = H5Sget_simple_extent_ndims(s.id());
    H5Array<T> a;
    if (rank < 0 || rank > 32)
    {
        fail("dataset '" + dataset + "' has an unreadable shape (a corrupt file?)");
    }
    a.shape.resize(static_cast<std::size_t>(rank));
    H5Sget_simple_extent_dims(s.id(), a.shape.data(), nullptr);
    hsize_t n = 1;
    for (hsize_t e : a.shape)
    {
        n *= e;
    }
    checkStorage(d.id(), dataset, n);
    a.values.resize(static_cast<std::size_t>(n));
    if (n > 0 && H5Dread(d.id(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                         a.values.data()) < 0)
    {
        fail("cannot read dataset '" + dataset + "' as the requested type");
    }
    return a;
}

H5Array<double> H5File::readDouble(const std::string& dataset) const
{
    h5::Quiet q;
    return readNumeric<double>(dataset, H5T_NATIVE_DOUBLE);
}

H5Array<std::int64_t> H5File::readInt64(const std::string& dataset) const
{
    h5::Quiet q;
    return readNumeric<std::int64_t>(dataset, H5T_NATIVE_INT64);
}

H5Array<std::int32_t> H5File::readInt32(const std::string& dataset) const
{
    h5::Quiet q;
    return readNumeric<std::int32_t>(dataset, H5T_NATIVE_INT32);
}

H5Array<std::int8_t> H5File::readInt8(const std::string& dataset) const
{
    h5::Quiet q;
    return readNumeric<std::int8_t>(dataset, H5T_NATIVE_INT8);
}

std::vector<std::string> H5File::readStrings(const std::string& dataset) const
{
    h5::Quiet q;
    h5::Handle d = h5::adopt(H5Dopen2(id(), dataset.c_str(), H5P_DEFAULT));
    if (d.id() < 0)
    {
        fail("no dataset '" + dataset + "'");
    }
    h5::Handle t = h5::adopt(H5Dget_type(d.id()));
    h5::Handle s = h5::adopt(H5Dget_space(d.id()));
    const hssize_t n = H5Sget_simple_extent_npoints(s.id());
    if (n < 0 || n > (1 << 24))
    {
        fail
        (
            "dataset '" + dataset + "' claims " + std::to_string(n)
          + " strings (a corrupt file?)"
        );
    }
    std::vector<std::string> out;
    if (n <= 0)
    {
        return out;
    }
    if (H5Tis_variable_str(t.id()) > 0)
    {
        std::vector<char*> buf(static_cast<std::size_t>(n), nullptr);
        h5::Handle mt = h5::adopt(H5Tcopy(H5T_C_S1));
        H5Tset_size(mt.id(), H5T_VARIABLE);
        H5Tset_cset(mt.id(), H5Tget_cset(t.id()));
        H5Dread(d.id(), mt.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data());
        for (char* c : buf)
        {
            out.emplace_back(c ? c : "");
        }
        H5Dvlen_reclaim(mt.id(), s.id(), H5P_DEFAULT, buf.data());
        return out;
    }
    const std::size_t len = H5Tget_size(t.id());
    std::vector<char> buf(len*static_cast<std::size_t>(n), '\0');
    h5::Handle mt = h5::adopt(H5Tcopy(H5T_C_S1));
    H5Tset_size(mt.id(), len);
    H5Tset_cset(mt.id(), H5Tget_cset(t.id()));
    H5Dread(d.id(), mt.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data());
    for (hssize_t i = 0; i < n; ++i)
    {
        std::string str(&buf[static_cast<std::size_t>(i)*len], len);
        const std::size_t end = str.find('\0');
        if (end != std::string::npos)
        {
            str.resize(end);
        }
        out.push_back(str);
    }
    return out;
}

void H5File::createGroup(const std::string& group)
{
    h5::Quiet q;
    if (exists(group))
    {
        return;
    }
    h5::Handle lcpl = h5::adopt(H5Pcreate(H5P_LINK_CREATE));
    H5Pset_create_intermediate_group(lcpl.id(), 1);
    h5::Handle g = h5::adopt(H5Gcreate2(id(), group.c_str(), lcpl.id(), H5P_DEFAULT,
                      H5P_DEFAULT));
    if (g.id() < 0)
    {
        fail("cannot create group '" + group + "'");
    }
}

namespace
{

std::size_t count(const std::vector<hsize_t>& shape)
{
    std::size_t n = 1;
    for (hsize_t e : shape)
    {
        n *= static_cast<std::size_t>(e);
    }
    return n;
}

} // namespace

template<class T>
void H5File::writeNumeric
(
    const std::string& dataset,
    const std::vector<T>& v,
    const std::vector<hsize_t>& shape,
    hid_t fileType,
    hid_t memType
)
{
    h5::Quiet q;
    if (count(shape) != v.size())
    {
        fail("dataset '" + dataset + "': shape does not match the data");
    }
    if (!h5::writeDataset(id(), dataset, fileType, memType, v.data(), shape,
                          true))
    {
        fail("cannot write dataset '" + dataset + "'");
    }
}

void H5File::writeDouble
(
    const std::string& dataset,
    const std::vector<double>& v,
    const std::vector<hsize_t>& shape
)
{
    h5::Quiet q;
    writeNumeric(dataset, v, shape, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE);
}

void H5File::writeDoubleAsFloat
(
    const std::string& dataset,
    const std::vector<double>& v,
    const std::vector<hsize_t>& shape
)
{
    h5::Quiet q;
    writeNumeric(dataset, v, shape, H5T_IEEE_F32LE, H5T_NATIVE_DOUBLE);
}

void H5File::writeInt8
(
    const std::string& dataset,
    const std::vector<std::int8_t>& v,
    const std::vector<hsize_t>& shape
)
{
    h5::Quiet q;
    writeNumeric(dataset, v, shape, H5T_STD_I8LE, H5T_NATIVE_INT8);
}

void H5File::writeStrings
(
    const std::string& dataset,
    const std::vector<std::string>& v
)
{
    h5::Quiet q;
    h5::Handle t = h5::adopt(H5Tcopy(H5T_C_S1));
    H5Tset_size(t.id(), H5T_VARIABLE);
    std::vector<const char*> ptr;
    for (const std::string& s : v)
    {
        ptr.push_back(s.c_str());
    }
    if (!h5::writeDataset(id(), dataset, t.id(), t.id(),
                          v.empty() ? nullptr : ptr.data(), {v.size()}, true))
    {
        fail("cannot write dataset '" + dataset + "'");
    }
}

namespace
{

void writeAttr
(
    const H5File& f,
    const std::string& object,
    const std::string& name,
    hid_t fileType,
    hid_t memType,
    const void* data,
    hsize_t n
)
{
    h5::Quiet q;
    h5::Handle o = h5::adopt(H5Oopen(f.id(), object.c_str(), H5P_DEFAULT));
    if (o.id() < 0)
    {
        throw std::runtime_error
        (
            "HDF5 file '" + f.path() + "': no object '" + object + "'"
        );
    }
    if (H5Aexists(o.id(), name.c_str()) > 0)
    {
        H5Adelete(o.id(), name.c_str());
    }
    h5::Handle space = h5::adopt(n == 0 ? H5Screate(H5S_SCALAR)
                      : H5Screate_simple(1, &n, nullptr));
    h5::Handle a = h5::adopt(H5Acreate2(o.id(), name.c_str(), fileType, space.id(),
                      H5P_DEFAULT, H5P_DEFAULT));
    if (a.id() < 0 || H5Awrite(a.id(), memType, data) < 0)
    {
        throw std::runtime_error
        (
            "HDF5 file '" + f.path() + "': cannot write attribute '" + name
          + "' on '" + object + "'"
        );
    }
}

} // namespace

void H5File::writeAttribute
(
    const std::string& object,
    const std::string& name,
    double value
)
{
    h5::Quiet q;
    writeAttr(*this, object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value,
              0);
}

void H5File::writeAttribute
(
    const std::string& object,
    const std::string& name,
    std::int64_t value
)
{
    h5::Quiet q;
    writeAttr(*this, object, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &value, 0);
}

void H5File::writeAttribute
(
    const std::string& object,
    const std::string& name,
    const std::string& value
)
{
    h5::Quiet q;
    h5::Handle t = h5::adopt(H5Tcopy(H5T_C_S1));
    H5Tset_size(t.id(), H5T_VARIABLE);
    const char* p = value.c_str();
    writeAttr(*this, object, name, t.id(), t.id(), &p, 0);
}

void H5File::writeAttribute
(
    const std::string& object,
    const std::string& name,
    const std::vector<double>& values
)
{
    h5::Quiet q;
    writeAttr(*this, object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
              values.data(), values.size());
}

} // namespace demcore
