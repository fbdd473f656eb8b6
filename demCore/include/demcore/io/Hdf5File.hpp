// Hdf5File: a whole HDF5 file addressed by paths ("/fields/p"), the part of
// demCore's one HDF5 layer (Hdf5.hpp: handles, error silencing, storage
// checks, the dataset writer) that the calibration commands use to read
// snapshots and to write cg.h5 / fit.h5: groups, attributes (numbers, number
// arrays, strings fixed or variable length), datasets of double / int8 /
// int32 / int64 of any shape with shape and storage checks. Every error
// throws std::runtime_error naming the file and the object; HDF5's own
// diagnostics are silenced (h5::Quiet).
#pragma once

#include "demcore/io/Hdf5.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace demcore
{

//- A dataset read into memory: values and shape
template<class T>
struct H5Array
{
    std::vector<T> values;
    std::vector<hsize_t> shape;
};

class H5File
{
    std::string path_;
    h5::Handle file_;

    H5File(const std::string& path, hid_t id);

public:
    static H5File openRead(const std::string& path);
    static H5File create(const std::string& path);  //!< truncates

    const std::string& path() const { return path_; }
    hid_t id() const { return file_.id(); }

    // -- queries
    bool exists(const std::string& object) const;
    std::vector<std::string> members(const std::string& group) const;
    bool hasAttribute(const std::string& object, const std::string& name) const;

    //- A numeric attribute; an array attribute gives all its values
    std::vector<double> readAttributeNumbers
    (
        const std::string& object,
        const std::string& name
    ) const;
    double readAttributeDouble
    (
        const std::string& object,
        const std::string& name
    ) const;
    std::string readAttributeString
    (
        const std::string& object,
        const std::string& name
    ) const;
    //- True for a string attribute
    bool attributeIsString
    (
        const std::string& object,
        const std::string& name
    ) const;

    H5Array<double> readDouble(const std::string& dataset) const;
    H5Array<std::int64_t> readInt64(const std::string& dataset) const;
    H5Array<std::int32_t> readInt32(const std::string& dataset) const;
    H5Array<std::int8_t> readInt8(const std::string& dataset) const;
    std::vector<std::string> readStrings(const std::string& dataset) const;

    // -- writing
    void createGroup(const std::string& group);
    void writeDouble
    (
        const std::string& dataset,
        const std::vector<double>& v,
        const std::vector<hsize_t>& shape
    );
    //- Doubles stored as 32-bit floats (read back with readDouble)
    void writeDoubleAsFloat
    (
        const std::string& dataset,
        const std::vector<double>& v,
        const std::vector<hsize_t>& shape
    );
    void writeInt8
    (
        const std::string& dataset,
        const std::vector<std::int8_t>& v,
        const std::vector<hsize_t>& shape
    );
    void writeStrings
    (
        const std::string& dataset,
        const std::vector<std::string>& v
    );
    void writeAttribute
    (
        const std::string& object,
        const std::string& name,
        double value
    );
    void writeAttribute
    (
        const std::string& object,
        const std::string& name,
        std::int64_t value
    );
    void writeAttribute
    (
        const std::string& object,
        const std::string& name,
        const std::string& value
    );
    void writeAttribute
    (
        const std::string& object,
        const std::string& name,
        const std::vector<double>& values
    );

private:
    template<class T>
    H5Array<T> readNumeric(const std::string& dataset, hid_t memType) const;
    //- Fail unless n values of dataset d fit the bytes stored for it
    void checkStorage(hid_t d, const std::string& dataset, hsize_t n) const;
    template<class T>
    void writeNumeric
    (
        const std::string& dataset,
        const std::vector<T>& v,
        const std::vector<hsize_t>& shape,
        hid_t fileType,
        hid_t memType
    );
    //- The attribute NAME of OBJECT; fails naming both when absent
    h5::Handle openAttribute(const std::string& object, const std::string& name) const;
    [[noreturn]] void fail(const std::string& what) const;
};

} // namespace demcore
